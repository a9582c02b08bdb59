#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "energy/test_shapes.hpp"
#include "erythro/contact/enclosure.hpp"
#include "erythro/core/error.hpp"
#include "erythro/contact/probe_contact.hpp"
#include "erythro/contact/substrate_contact.hpp"
#include "erythro/energy/energy_model.hpp"
#include "erythro/mesh/generators.hpp"
#include "support/gradient_check.hpp"

namespace erythro {
namespace {

using testing_support::as_fn;
using testing_support::check_gradient;
using testing_support::cs;
using testing_support::ms;

// A geodesic sphere with random jitter of `noise` um in every coordinate.
Membrane jittered_sphere(int count, double r, double noise, unsigned seed) {
  Membrane m = make_sphere_with_count(count, r);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-noise, noise);
  for (Eigen::Index k = 0; k < m.positions.size(); ++k) m.positions[k] += u(rng);
  return m;
}

// A 3D membrane pressed by each probe (many particles inside it): the analytic gradient of
// Eq. 4.2 matches central differences, and so does the exact contact Hessian k (g g^T + d d2d) per
// particle (the sphere's and the cone cap's curvature, the cone side's horizontal curvature, the
// pyramid's flat faces) those of the gradient; contact couples no particles (diagonal blocks).
TEST(ProbeContact, GradientAndHessianMatchFiniteDifferences) {
  const Membrane m = jittered_sphere(482, 3.0, 0.05, 7);
  for (auto [shape, r, a] : {std::tuple{ProbeShape::Sphere, 2.5, 0.0}, std::tuple{ProbeShape::Cone, 0.2, 30.0},
                             std::tuple{ProbeShape::Pyramid, 0.0, 50.0}}) {
    ProbeContact c(3, m.num_particles(), ProbeGeometry{shape, r, a}, 1e4);
    Eigen::VectorXd tip(3);
    tip << 0.2, -0.1, 2.2;  // ~0.8 um below the top of the sphere
    c.probe().set_tip(tip);
    Eigen::VectorXd pen(m.num_particles());
    c.penetrations(cs(m.positions), ms(pen));
    ASSERT_GE((pen.array() > 0).count(), 3) << to_string(shape);
    const auto res = check_gradient(as_fn(c), m.positions, 1e-7);
    EXPECT_LT(res.relative(), 1e-6) << to_string(shape);
    const auto hess = testing_support::check_hessian(c, 3, std::vector<std::vector<int>>(482), m.positions, 1e-7);
    EXPECT_TRUE(hess.supplied);
    EXPECT_GT(hess.max_abs, 0.0);
    EXPECT_LT(hess.relative(), 1e-5) << to_string(shape) << " abs err " << hess.max_abs_error << " of " << hess.max_abs;
  }
}

// Action and reaction: the force the probe applies is minus the sum of the gradient, and for a
// sphere it points through the centre, so its torque about the centre vanishes.
TEST(ProbeContact, ForceIsTheNegatedGradientSumAndSphereTorqueVanishes) {
  const Membrane m = jittered_sphere(482, 3.0, 0.05, 3);
  ProbeContact c(3, m.num_particles(), ProbeGeometry{ProbeShape::Sphere, 2.0, 0.0}, 1e4);
  Eigen::VectorXd tip(3);
  tip << 0.5, 0.3, 2.5;
  c.probe().set_tip(tip);
  Eigen::VectorXd g = Eigen::VectorXd::Zero(m.positions.size());
  c.evaluate(cs(m.positions), ms(g));
  const Eigen::VectorXd f = c.force_on_membrane(cs(m.positions));
  Eigen::Vector3d sum = Eigen::Vector3d::Zero(), torque = Eigen::Vector3d::Zero();
  const Eigen::Vector3d centre = tip + Eigen::Vector3d(0, 0, 2.0);
  for (int i = 0; i < m.num_particles(); ++i) {
    sum += g.segment<3>(3 * i);
    torque += (m.positions.segment<3>(3 * i) - centre).cross(-g.segment<3>(3 * i));
  }
  EXPECT_LT((f + sum).norm(), 1e-9 * f.norm());
  EXPECT_LT(f[2], 0.0);  // the probe pushes the membrane down
  EXPECT_LT(torque.norm(), 1e-9 * f.norm() * 2.0);
}

TEST(SubstrateContact, GradientAndPenetration) {
  const Membrane m = testing_support::dimpled_sphere(122, 3.0, 0.05, 2);
  SubstrateContact s(3, m.num_particles(), -0.5, 1e3);
  EXPECT_GT(s.max_penetration(cs(m.positions)), 0.1);
  const auto res = check_gradient(as_fn(s), m.positions, 1e-7);
  EXPECT_LT(res.relative(), 1e-7);
  // 2D ring: the vertical axis is y.
  const Membrane ring = testing_support::lobed_ring(60, 3.0, 0.1, 3);
  SubstrateContact s2(2, ring.num_particles(), -2.8, 1e3);
  Eigen::VectorXd g = Eigen::VectorXd::Zero(ring.positions.size());
  s2.evaluate(cs(ring.positions), ms(g));
  for (int i = 0; i < ring.num_particles(); ++i) EXPECT_EQ(g[2 * i], 0.0);
  EXPECT_LT(check_gradient(as_fn(s2), ring.positions, 1e-7).relative(), 1e-7);
}

// Fixed particles get a zero gradient, so no minimiser moves them.
TEST(SubstrateContact, HessianMatchesFiniteDifferencesOfTheGradient) {
  const Membrane m = jittered_sphere(162, 3.0, 0.05, 2);
  const SubstrateContact s(3, m.num_particles(), -2.0, 1e4);
  const auto res = testing_support::check_hessian(s, 3, std::vector<std::vector<int>>(162), m.positions, 1e-7);
  EXPECT_TRUE(res.supplied);
  EXPECT_DOUBLE_EQ(res.max_abs, 1e4);
  EXPECT_LT(res.relative(), 1e-6);
}

TEST(EnergyModel, FixedParticlesHaveZeroGradient) {
  const Membrane m = testing_support::dimpled_sphere(122, 3.0, 0.05, 2);
  EnergyModel model(3, m.num_particles());
  model.add(std::make_unique<SubstrateContact>(3, m.num_particles(), 0.0, 1e3));
  std::vector<unsigned char> fixed(static_cast<std::size_t>(m.num_particles()), 0);
  int below = 0;
  for (int i = 0; i < m.num_particles(); ++i)
    if (m.positions[3 * i + 2] < 0 && below++ % 2 == 0) fixed[static_cast<std::size_t>(i)] = 1;
  model.set_fixed(fixed);
  EXPECT_EQ(model.num_fixed(), (below + 1) / 2);
  Eigen::VectorXd g(m.positions.size());
  model.evaluate(cs(m.positions), ms(g));
  for (int i = 0; i < m.num_particles(); ++i) {
    if (fixed[static_cast<std::size_t>(i)]) {
      EXPECT_EQ(g.segment<3>(3 * i).norm(), 0.0);
    } else if (m.positions[3 * i + 2] < -0.1) {
      EXPECT_GT(g.segment<3>(3 * i).norm(), 0.0);
    }
  }
  EXPECT_THROW(model.set_fixed(std::vector<unsigned char>(3, 1)), Error);
}

TEST(Enclosure, WindingNumberAndDepthInside) {
  const Membrane s = make_sphere_with_count(482, 3.0);
  const double centre[3] = {0, 0, 0}, near_top[3] = {0, 0, 2.9}, out[3] = {0, 0, 3.2};
  EXPECT_NEAR(winding_number(s, centre), 1.0, 1e-9);
  EXPECT_NEAR(winding_number(s, out), 0.0, 1e-9);
  EXPECT_TRUE(point_inside(s, near_top));
  EXPECT_NEAR(depth_inside(s, near_top), 0.1, 0.02);  // flat facets sit slightly inside the sphere
  EXPECT_EQ(depth_inside(s, out), 0.0);
  const Membrane ring = make_ring(100, 3.0);
  const double in2[2] = {0.0, 2.5}, out2[2] = {0.0, 3.5};
  EXPECT_NEAR(winding_number(ring, in2), 1.0, 1e-9);
  EXPECT_NEAR(depth_inside(ring, in2), 0.5, 0.005);
  EXPECT_EQ(depth_inside(ring, out2), 0.0);
}

}  // namespace
}  // namespace erythro
