#pragma once
#include <span>

#include "erythro/energy/energy_term.hpp"

namespace erythro {

// A rigid flat substrate at height z_s (the vertical axis is the last coordinate: 3D z, 2D y):
// E_sub = sum over particles below it of k/2 (z_s - z_i)^2, the same penalty form as Eq. 4.2.
// k in pN/um. Adhered particles sit on the plane and are held by EnergyModel::set_fixed; this term
// keeps the free ones from passing through it.
class SubstrateContact final : public EnergyTerm {
 public:
  SubstrateContact(int dim, int num_particles, double height_um, double k_pN_per_um);
  std::string_view name() const override { return "substrate_contact"; }
  std::string_view symbol() const override { return "E_sub"; }
  double evaluate(std::span<const double> x, std::span<double> grad) const override;
  bool add_hessian(std::span<const double> x, BlockHessian& h) const override;
  double characteristic_force() const override { return 0.0; }

  double height() const { return height_; }
  // Largest depth (um) of any particle below the plane (0 if none).
  double max_penetration(std::span<const double> x) const;

 private:
  int dim_, n_;
  double height_, k_;
};

}  // namespace erythro
