#pragma once
// 2D energy terms of the CGPM ring (thesis Sec. 3.2.2, App. A). Particles 0..N-1 in order,
// counter-clockwise, positions flat [x0 y0 x1 y1 ...] in um.
#include <span>
#include <vector>

#include "erythro/energy/energy_term.hpp"

namespace erythro {

// E_l = sum_i k_i/2 (l_i - l0_i)^2 over the links i -> i+1 (Eq. 3.5).
// k: size N, pN/um. l0: size N, um.
class RingStretch final : public EnergyTerm {
 public:
  RingStretch(std::vector<double> k, std::vector<double> l0);
  std::string_view name() const override { return "stretch"; }
  std::string_view symbol() const override { return "E_l"; }
  double evaluate(std::span<const double> x, std::span<double> grad) const override;
  bool add_hessian(std::span<const double> x, BlockHessian& h) const override;
  bool energy_per_particle(std::span<const double> x, std::span<double> e) const override;
  double characteristic_force() const override;

 private:
  // The loop of evaluate(), calling on_interaction(i, energy_i) for every interaction.
  template <class OnInteraction>
  double sum(std::span<const double> x, std::span<double> grad, OnInteraction&& on_interaction) const;

  std::vector<double> k_, l0_;
};

// E_b = sum_i k_i/2 tan^2((alpha_i - alpha0_i)/2) (Eq. 3.6), alpha_i the angle at particle i
// measured inside the cell: alpha = pi - phi, phi the signed turning angle from link (i-1 -> i)
// to link (i -> i+1), positive for a left (convex) turn. alpha in (0, 2 pi): convex < pi <
// concave (App. A, A.7-A.10). k: size N, pN*um. alpha0: size N, radians. l0_mean: um (for the
// force scale only).
class RingBending final : public EnergyTerm {
 public:
  RingBending(std::vector<double> k, std::vector<double> alpha0_rad, double l0_mean_um);
  std::string_view name() const override { return "bending"; }
  std::string_view symbol() const override { return "E_b"; }
  double evaluate(std::span<const double> x, std::span<double> grad) const override;
  bool add_hessian(std::span<const double> x, BlockHessian& h) const override;
  bool energy_per_particle(std::span<const double> x, std::span<double> e) const override;
  double characteristic_force() const override;

  // Internal angle (radians) at particle i of positions x.
  static double internal_angle(std::span<const double> x, int i);

 private:
  // The loop of evaluate(), calling on_interaction(i, energy_i) for every interaction.
  template <class OnInteraction>
  double sum(std::span<const double> x, std::span<double> grad, OnInteraction&& on_interaction) const;

  std::vector<double> k_, alpha0_;
  double l0_mean_;
};

// E_a = k_a/2 ((A - A_ref)/A_ref)^2 (Eqs. 3.7-3.8), A the signed polygon area.
// k_a: pN*um. a_ref: um^2. l0_mean: um (unused, kept for parity with the other terms: a global
// penalty has no per-particle force scale).
class RingArea final : public EnergyTerm {
 public:
  RingArea(double k_a, double a_ref_um2, double l0_mean_um);
  std::string_view name() const override { return "area"; }
  std::string_view symbol() const override { return "E_a"; }
  double evaluate(std::span<const double> x, std::span<double> grad) const override;
  bool add_hessian(std::span<const double> x, BlockHessian& h) const override;
  double characteristic_force() const override;
  bool is_global() const override { return true; }
  double rank_one_hessian(std::span<const double> x, std::span<double> v) const override;  // v = dA/dx, c = k_a / A_ref^2

  static double signed_area(std::span<const double> x);

 private:
  double k_, a_ref_;
};

}  // namespace erythro
