#include "erythro/energy/linear_term.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "erythro/core/error.hpp"

namespace erythro {

double LinearTerm::evaluate(std::span<const double> x, std::span<double> grad) const {
  if (x.size() != c_.size()) throw Error(fmt::format("LinearTerm: {} coordinates for {} coefficients", x.size(), c_.size()));
  double e = 0;
  for (std::size_t i = 0; i < c_.size(); ++i) e += c_[i] * x[i];
  if (!grad.empty())
    for (std::size_t i = 0; i < c_.size(); ++i) grad[i] += c_[i];
  return e;
}

bool LinearTerm::add_hessian(std::span<const double> x, BlockHessian& h) const {
  (void)x;
  (void)h;
  return true;  // exactly zero
}

void LinearTerm::set_coefficients(std::span<const double> c) {
  if (c.size() != c_.size()) throw Error(fmt::format("LinearTerm: {} coefficients for {} coordinates", c.size(), c_.size()));
  std::copy(c.begin(), c.end(), c_.begin());
}

}  // namespace erythro
