#pragma once
// Fused passes over the 3D surface's elements (fused_terms.hpp): the edge pass evaluates the
// stretch springs and the bending hinges of the same edges together; the triangle pass the local
// area and the enclosed-volume penalty of the same triangles. build_energy_model adds them to
// every 3D model; EnergyModel::evaluate() then runs two passes instead of four loops.
#include <array>
#include <span>

#include "erythro/energy/batch_plan.hpp"
#include "erythro/energy/element_schedule.hpp"
#include "erythro/energy/fused_terms.hpp"
#include "erythro/energy/surface_terms.hpp"

namespace erythro {

// SurfaceStretch + SurfaceBending on one topology (edge e is hinge e). Energies: {E_L, E_B}.
class SurfaceEdgePass final : public FusedTerms {
 public:
  // Both terms must outlive the pass and share one topology (erythro::Error otherwise).
  SurfaceEdgePass(const SurfaceStretch& stretch, const SurfaceBending& bending);
  std::span<const EnergyTerm* const> terms() const override { return terms_; }
  void evaluate(std::span<const double> x, std::span<double> grad, std::span<double> energies) const override;

 private:
  const SurfaceStretch& stretch_;
  const SurfaceBending& bending_;
  std::array<const EnergyTerm*, 2> terms_;
  detail::ElementSchedule schedule_;  // the hinges' (4 particles each)
  detail::BatchPlan plan_;           // their batches
};

// SurfaceLocalArea + SurfaceVolume on one topology. Energies: {E_A, E_V}. The volume is summed
// first (as SurfaceVolume does), then one pass over the triangles adds both gradients.
class SurfaceTrianglePass final : public FusedTerms {
 public:
  // Both terms must outlive the pass and share one topology (erythro::Error otherwise).
  SurfaceTrianglePass(const SurfaceLocalArea& area, const SurfaceVolume& volume);
  std::span<const EnergyTerm* const> terms() const override { return terms_; }
  void evaluate(std::span<const double> x, std::span<double> grad, std::span<double> energies) const override;

 private:
  const SurfaceLocalArea& area_;
  const SurfaceVolume& volume_;
  std::array<const EnergyTerm*, 2> terms_;
  detail::ElementSchedule schedule_;  // the triangles'
  detail::BatchPlan plan_;           // their batches
};

}  // namespace erythro
