#include "erythro/energy/linear_term.hpp"

#include <algorithm>
#include <vector>

#include <gtest/gtest.h>

#include "erythro/core/error.hpp"
#include "erythro/energy/block_hessian.hpp"
#include "support/gradient_check.hpp"

namespace erythro {
namespace {

using testing_support::as_fn;
using testing_support::check_gradient;
using testing_support::random_values;

// E = c . x: the value is the dot product, the gradient c everywhere (finite differences of a
// linear function are exact up to round-off), the Hessian exactly zero. No invariance test: the
// term is constant external forces -c by design, not a mechanism of the membrane (it only shifts
// a coarse level's gradient in the multilevel cycle), so a rigid motion changes its energy.
TEST(LinearTerm, ValueGradientAndZeroHessian) {
  LinearTerm t(12);
  EXPECT_EQ(t.evaluate(std::vector<double>(12, 1.0), {}), 0.0);  // starts at c = 0
  const std::vector<double> c = random_values(12, -5, 5, 3), xv = random_values(12, -2, 2, 4);
  t.set_coefficients(c);
  double dot = 0;
  for (std::size_t i = 0; i < 12; ++i) dot += c[i] * xv[i];
  EXPECT_NEAR(t.evaluate(xv, {}), dot, 1e-13);
  const Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(xv.data(), 12);
  const auto r = check_gradient(as_fn(t), x, 1e-4);
  EXPECT_LT(r.relative(), 1e-9);
  std::vector<double> g(12, 1.0);
  (void)t.evaluate(xv, g);  // added, not overwritten
  for (std::size_t i = 0; i < 12; ++i) EXPECT_DOUBLE_EQ(g[i], 1.0 + c[i]);
  const std::vector<std::vector<int>> graph{{1}, {0, 2}, {1, 3}, {2}};
  BlockHessian h(3, graph);
  h.set_zero();
  EXPECT_TRUE(t.add_hessian(xv, h));
  EXPECT_TRUE(std::all_of(h.values().begin(), h.values().end(), [](double v) { return v == 0.0; }));
  EXPECT_EQ(t.characteristic_force(), 0.0);
  EXPECT_THROW(t.set_coefficients(std::vector<double>(11, 0.0)), Error);
  EXPECT_THROW((void)t.evaluate(std::vector<double>(9, 0.0), {}), Error);
}

}  // namespace
}  // namespace erythro
