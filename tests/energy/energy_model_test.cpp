#include "erythro/energy/energy_model.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "energy/test_shapes.hpp"
#include "erythro/config/presets.hpp"
#include "erythro/core/error.hpp"
#include "erythro/energy/build_energy_model.hpp"
#include "support/gradient_check.hpp"

namespace erythro {
namespace {

using testing_support::cs;
using testing_support::dimpled_sphere;
using testing_support::ms;

// The rotation field about the axis a through c at x: u_i = a x (p_i - c).
Eigen::VectorXd rotation_field(const Eigen::VectorXd& x, const Eigen::Vector3d& c, const Eigen::Vector3d& a) {
  Eigen::VectorXd u(x.size());
  for (Eigen::Index i = 0; i < x.size() / 3; ++i) u.segment<3>(3 * i) = a.cross(Eigen::Vector3d(x.segment<3>(3 * i)) - c);
  return u;
}

// The projected gradient is the gradient less its component along the rotation field, the energy
// is untouched, and it is what the minimisers see.
TEST(EnergyModel, ProjectedRotationRemovesExactlyTheRotationComponent) {
  const Membrane m = dimpled_sphere(482, 3.0, 0.05, 3);
  ModelParameters p = find_preset("T3.3").params;
  EnergyModel plain = build_energy_model(m, p), projected = build_energy_model(m, p);
  const Eigen::Vector3d c(0.3, -0.2, 0.1), a = Eigen::Vector3d(1, 0.5, -0.2).normalized();
  projected.set_projected_rotation({c.x(), c.y(), c.z()}, {2 * a.x(), 2 * a.y(), 2 * a.z()});  // any length
  // A gradient with a rotation component: an extra push along the field on top of the shape's own.
  Eigen::VectorXd x = m.positions;
  Eigen::VectorXd g0(x.size()), g1(x.size());
  const double e0 = plain.evaluate(cs(x), ms(g0)), e1 = projected.evaluate(cs(x), ms(g1));
  EXPECT_DOUBLE_EQ(e0, e1);
  const Eigen::VectorXd u = rotation_field(x, c, a);
  const Eigen::VectorXd expect = g0 - (g0.dot(u) / u.squaredNorm()) * u;
  EXPECT_LT((g1 - expect).cwiseAbs().maxCoeff(), 1e-12 * g0.cwiseAbs().maxCoeff());
  EXPECT_LT(std::abs(g1.dot(u)), 1e-12 * g0.norm() * u.norm());
  projected.clear_projected_rotation();
  projected.evaluate(cs(x), ms(g1));
  EXPECT_EQ(g1, g0);
  EnergyModel ring(2, 10);
  EXPECT_THROW(ring.set_projected_rotation({0, 0, 0}, {1, 0, 0}), Error);
  EXPECT_THROW(plain.set_projected_rotation({0, 0, 0}, {0, 0, 0}), Error);
}

}  // namespace
}  // namespace erythro
