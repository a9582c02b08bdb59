#pragma once
#include <span>
#include <vector>

#include <Eigen/Core>

#include "erythro/energy/energy_term.hpp"

namespace erythro {

// Rigid spherical beads attached to a 3D membrane (optical-tweezer stretching, thesis Sec. 6.2.2).
// Bead b has a centre c_b (um) and radius R_b (um); particle i may be attached to one bead
// (bead_of[i] = b) or to none (-1). With stiffness k (pN/um, thesis k_con):
//   attached, Surface mode: E_i = k/2 (|p_i - c_b| - R_b)^2, the distance to the bead surface
//     (Eq. 4.2 with d_i that distance, on either side: the particle is held on the surface but may
//     slide over it) - how the rest-with-beads state is found;
//   attached, Offset mode:  E_i = k/2 |p_i - c_b - o_i|^2, the offset from the particle's place
//     relative to its bead when the offsets were taken (attach_at_offsets: o_i = the bead-surface
//     point nearest to p_i, relative to c_b), so the contact patch keeps its shape while the beads
//     are pulled apart (Sec. 6.2.2: with the surface distance the patch contracted under stretch).
//     Taken at a Surface-mode equilibrium, the energy and forces are unchanged at that instant (the
//     same k d_i along the same normals), so the state stays in equilibrium;
//   every particle not attached to bead b: E_i = k/2 max(0, R_b - |p_i - c_b|)^2, so the rigid
//     bead cannot be passed through.
// The energy depends on p_i - c_b only: the force the membrane exerts on bead b is
// -dE/dc_b = sum_i dE/dp_i over bead b's contributions (force_on_bead).
class BeadAttachment final : public EnergyTerm {
 public:
  enum class Mode { Surface, Offset };

  // bead_of: size N, entries -1 or a bead index < radii_um.size(). Throws InputError for a
  // non-positive radius or stiffness, or a bead index out of range.
  BeadAttachment(int num_particles, std::vector<double> radii_um, std::vector<int> bead_of, double k_pN_per_um);
  std::string_view name() const override { return "bead_contact"; }
  std::string_view symbol() const override { return "E_con"; }
  double evaluate(std::span<const double> x, std::span<double> grad) const override;
  bool add_hessian(std::span<const double> x, BlockHessian& h) const override;
  // A penalty: stiff by design, it does not set the force scale (0).
  double characteristic_force() const override { return 0.0; }

  int num_beads() const { return static_cast<int>(radii_.size()); }
  double radius(int b) const { return radii_[static_cast<std::size_t>(b)]; }
  double stiffness() const { return k_; }
  const std::vector<int>& bead_of() const { return bead_of_; }
  void set_centre(int b, const Eigen::Vector3d& c) { centres_[static_cast<std::size_t>(b)] = c; }
  const Eigen::Vector3d& centre(int b) const { return centres_[static_cast<std::size_t>(b)]; }

  Mode mode() const { return mode_; }
  // Switches to Offset mode with o_i = R_b (p_i - c_b) / |p_i - c_b| from x (size 3N) and the
  // current centres.
  void attach_at_offsets(std::span<const double> x);
  // Back to Surface mode (the offsets are dropped).
  void attach_to_surface() { mode_ = Mode::Surface; }

  // Force the membrane exerts on bead b (pN): -dE/dc_b.
  Eigen::Vector3d force_on_bead(std::span<const double> x, int b) const;
  // Attachment offset of every attached particle (um; Surface mode: |distance to the surface|,
  // Offset mode: |p_i - c_b - o_i|), 0 for the others; out size N.
  void attachment_offsets(std::span<const double> x, std::span<double> out) const;
  // Deepest penetration of a particle not attached to a bead into that bead (um, >= 0).
  double max_penetration(std::span<const double> x) const;

 private:
  // Energy of particle i with respect to bead b, and its gradient dE/dp_i into g (if non-null).
  double particle_energy(const double* p, int i, int b, double* g) const;

  int n_;
  std::vector<double> radii_;
  std::vector<int> bead_of_;
  double k_;
  std::vector<Eigen::Vector3d> centres_;
  Mode mode_ = Mode::Surface;
  std::vector<double> offsets_;  // 3N, Offset mode
};

}  // namespace erythro
