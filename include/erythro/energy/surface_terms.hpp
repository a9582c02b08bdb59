#pragma once
// 3D energy terms of the CGPM surface (thesis Sec. 3.2.3, App. B). Positions flat
// [x0 y0 z0 x1 ...] in um; connectivity from a SurfaceTopology (outward-oriented triangles).
#include <memory>
#include <span>
#include <vector>

#include "erythro/energy/batch_plan.hpp"
#include "erythro/energy/element_schedule.hpp"
#include "erythro/energy/energy_term.hpp"
#include "erythro/mesh/surface_topology.hpp"

namespace erythro {

// E_L = sum_edges k_e/2 (l_e - l0_e)^2 (Eq. 3.10). k: size N_edges, pN/um; l0: um.
class SurfaceStretch final : public EnergyTerm {
 public:
  SurfaceStretch(std::shared_ptr<const SurfaceTopology> topo, std::vector<double> k, std::vector<double> l0);
  std::string_view name() const override { return "stretch"; }
  std::string_view symbol() const override { return "E_L"; }
  double evaluate(std::span<const double> x, std::span<double> grad) const override;
  bool add_hessian(std::span<const double> x, BlockHessian& h) const override;
  bool energy_per_particle(std::span<const double> x, std::span<double> e) const override;
  double characteristic_force() const override;

  // For a fused pass (surface_passes.hpp): the topology and, per edge, k (pN/um) and l0 (um).
  const std::shared_ptr<const SurfaceTopology>& topology() const { return topo_; }
  std::span<const double> stiffness() const { return k_; }
  std::span<const double> rest_length() const { return l0_; }

 private:
  // The loop of evaluate() over interactions [begin, end), calling on_interaction(i, energy_i)
  // for each.
  template <class OnInteraction>
  double sum(std::span<const double> x, std::span<double> grad, std::size_t begin, std::size_t end,
             OnInteraction&& on_interaction) const;

  std::shared_ptr<const SurfaceTopology> topo_;
  std::vector<double> k_, l0_;
  detail::ElementSchedule schedule_;  // the edges' (evaluate)
};

// E_A = sum_triangles k_t/2 (A_t - A0_t)^2 (Eq. 3.11), local only (no global area term, as in
// the thesis). k: size N_triangles, pN/um^3 (from J/m^4); A0: um^2.
class SurfaceLocalArea final : public EnergyTerm {
 public:
  SurfaceLocalArea(std::shared_ptr<const SurfaceTopology> topo, std::vector<double> k, std::vector<double> a0);
  std::string_view name() const override { return "local_area"; }
  std::string_view symbol() const override { return "E_A"; }
  double evaluate(std::span<const double> x, std::span<double> grad) const override;
  bool add_hessian(std::span<const double> x, BlockHessian& h) const override;
  double characteristic_force() const override;

  // Total area (um^2) of the triangles of topo at positions x (size 3N, um).
  static double surface_area(std::span<const double> x, const SurfaceTopology& topo);

  // For a fused pass (surface_passes.hpp): the topology and, per triangle, k (pN/um^3) and A0
  // (um^2).
  const std::shared_ptr<const SurfaceTopology>& topology() const { return topo_; }
  std::span<const double> stiffness() const { return k_; }
  std::span<const double> reference_area() const { return a0_; }

 private:
  std::shared_ptr<const SurfaceTopology> topo_;
  std::vector<double> k_, a0_;
  detail::ElementSchedule schedule_;  // the triangles' (evaluate)
  detail::BatchPlan plan_;           // the triangles' batches (evaluate)
};

// E_B = sum_edges k_e/2 tan^2((alpha_e - alpha0_e)/2) (Eq. 3.12). alpha_e is the internal
// dihedral angle across the edge: pi - beta where convex, pi + beta where concave, beta the angle
// between the outward normals of the two triangles (App. B, B.21); alpha in (0, 2 pi).
// k: size N_edges, pN*um; alpha0: radians; l0_mean: um (force scale only).
class SurfaceBending final : public EnergyTerm {
 public:
  SurfaceBending(std::shared_ptr<const SurfaceTopology> topo, std::vector<double> k,
                 std::vector<double> alpha0_rad, double l0_mean_um);
  std::string_view name() const override { return "bending"; }
  std::string_view symbol() const override { return "E_B"; }
  double evaluate(std::span<const double> x, std::span<double> grad) const override;
  bool add_hessian(std::span<const double> x, BlockHessian& h) const override;
  bool energy_per_particle(std::span<const double> x, std::span<double> e) const override;
  double characteristic_force() const override;

  // Internal angle (radians) across hinge h of positions x.
  static double internal_angle(std::span<const double> x, const Hinge& h);

  // For a fused pass (surface_passes.hpp): the topology and, per edge, k (pN um) and
  // T0 = tan((pi - alpha0)/2).
  const std::shared_ptr<const SurfaceTopology>& topology() const { return topo_; }
  std::span<const double> stiffness() const { return k_; }
  std::span<const double> tan_half_supplement() const { return cot_half_alpha0_; }

 private:
  // The loop of evaluate() over interactions [begin, end), calling on_interaction(i, energy_i)
  // for each.
  template <class OnInteraction>
  double sum(std::span<const double> x, std::span<double> grad, std::size_t begin, std::size_t end,
             OnInteraction&& on_interaction) const;

  std::shared_ptr<const SurfaceTopology> topo_;
  std::vector<double> k_, alpha0_;
  std::vector<double> cot_half_alpha0_;  // tan((pi - alpha0)/2), precomputed
  double l0_mean_;
  detail::ElementSchedule schedule_;  // the hinges' (evaluate)
};

// E_V = k_V/2 ((V - V_ref)/V_ref)^2 (Eqs. 3.13-3.14), V the enclosed volume by the divergence
// theorem. k_V: pN*um; v_ref: um^3; l0_mean: um (unused, kept for parity with the other terms:
// a global penalty has no per-particle force scale).
class SurfaceVolume final : public EnergyTerm {
 public:
  SurfaceVolume(std::shared_ptr<const SurfaceTopology> topo, double k_v, double v_ref_um3, double l0_mean_um);
  std::string_view name() const override { return "volume"; }
  std::string_view symbol() const override { return "E_V"; }
  double evaluate(std::span<const double> x, std::span<double> grad) const override;
  bool add_hessian(std::span<const double> x, BlockHessian& h) const override;
  double characteristic_force() const override;
  bool is_global() const override { return true; }
  double rank_one_hessian(std::span<const double> x, std::span<double> v) const override;  // v = dV/dx, c = k_V / V_ref^2

  static double enclosed_volume(std::span<const double> x, const SurfaceTopology& topo);

  // The enclosed volume (um^3) as evaluate() sums it (the schedule's order), and, for a fused
  // pass (surface_passes.hpp), the topology, k_V (pN um) and V_ref (um^3).
  double volume(std::span<const double> x) const;
  const std::shared_ptr<const SurfaceTopology>& topology() const { return topo_; }
  double stiffness() const { return k_; }
  double reference_volume() const { return v_ref_; }

 private:
  std::shared_ptr<const SurfaceTopology> topo_;
  double k_, v_ref_;
  detail::ElementSchedule schedule_;  // the triangles' (evaluate)
};

}  // namespace erythro
