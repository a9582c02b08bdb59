#include "erythro/analysis/particle_measure.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "erythro/mesh/generators.hpp"

namespace erythro {
namespace {

TEST(ParticleMeasure, RegularPolygonSharesAreOneSideEach) {
  // A regular n-gon of circumradius r: each particle holds half of its two sides, 2 r sin(pi/n).
  const int n = 24;
  const double r = 3.3;
  const Membrane m = make_ring(n, r);
  Eigen::VectorXd a;
  particle_measure(m, m.positions, a);
  ASSERT_EQ(a.size(), n);
  for (int i = 0; i < n; ++i) EXPECT_NEAR(a[i], 2 * r * std::sin(std::numbers::pi / n), 1e-12) << i;
}

TEST(ParticleMeasure, IcosahedronSharesAreATwelfthOfItsArea) {
  // Regular icosahedron of circumradius r: edge a = r / sin(2 pi / 5), area 5 sqrt(3) a^2; by
  // symmetry every vertex holds a twelfth.
  const double r = 2.0;
  const Membrane m = make_sphere_with_count(12, r);
  const double a = r / std::sin(2 * std::numbers::pi / 5);
  Eigen::VectorXd share;
  particle_measure(m, m.positions, share);
  ASSERT_EQ(share.size(), 12);
  for (int i = 0; i < 12; ++i) EXPECT_NEAR(share[i], 5 * std::sqrt(3.0) * a * a / 12, 1e-12) << i;
}

TEST(ParticleMeasure, SharesSumToTheAreaOfAnyShapeAndFollowThePositionsGiven) {
  Membrane m = make_sphere_with_count(482, 3.3);
  Eigen::VectorXd x = m.positions;
  for (Eigen::Index i = 0; i < x.size() / 3; ++i) x[3 * i + 2] *= 0.4;  // an oblate spheroid
  double area = 0;
  for (const auto& t : m.surface->triangles())
    area += 0.5 * (x.segment<3>(3 * t[1]) - x.segment<3>(3 * t[0])).cross(x.segment<3>(3 * t[2]) - x.segment<3>(3 * t[0])).norm();
  Eigen::VectorXd share;
  particle_measure(m, x, share);
  EXPECT_NEAR(share.sum(), area, 1e-10 * area);
  Eigen::VectorXd at_sphere;
  particle_measure(m, m.positions, at_sphere);
  EXPECT_GT(at_sphere.sum(), share.sum());  // the sphere, not the flattened shape
}

}  // namespace
}  // namespace erythro
