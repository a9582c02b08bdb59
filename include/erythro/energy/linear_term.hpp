#pragma once
#include <span>
#include <vector>

#include "erythro/energy/energy_term.hpp"

namespace erythro {

// E = c . x, a potential of constant forces -c (c: size dim*N, pN; E in pN*um). Not a mechanism
// of the membrane: the first-order correction that makes a coarse level's energy agree with the
// finer level's gradient in the multilevel solver (minimize/multilevel.hpp), where c changes
// between coarse solves (set_coefficients). Zero Hessian; sets no force scale.
class LinearTerm final : public EnergyTerm {
 public:
  explicit LinearTerm(int num_dofs) : c_(static_cast<std::size_t>(num_dofs), 0.0) {}
  std::string_view name() const override { return "linear"; }
  std::string_view symbol() const override { return "E_lin"; }
  double evaluate(std::span<const double> x, std::span<double> grad) const override;
  bool add_hessian(std::span<const double> x, BlockHessian& h) const override;
  double characteristic_force() const override { return 0.0; }

  // Replaces c (size dim*N, pN); throws Error on a size mismatch.
  void set_coefficients(std::span<const double> c);
  std::span<const double> coefficients() const { return c_; }

 private:
  std::vector<double> c_;
};

}  // namespace erythro
