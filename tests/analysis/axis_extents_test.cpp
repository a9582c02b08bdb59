#include "erythro/analysis/axis_extents.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace erythro {
namespace {

// An ellipse of semi-axes a (major) and b in the y-z plane, its major axis turned by `angle` from
// y, at x = 0 and x = length; centred at (y0, z0).
Eigen::VectorXd tilted_ellipse(double a, double b, double angle, double length, double y0, double z0, int points = 720) {
  Eigen::VectorXd x(3 * 2 * points);
  for (int end = 0; end < 2; ++end)
    for (int k = 0; k < points; ++k) {
      const double t = 2 * std::numbers::pi * k / points, u = a * std::cos(t), w = b * std::sin(t);
      const int i = end * points + k;
      x[3 * i] = end * length;
      x[3 * i + 1] = y0 + std::cos(angle) * u - std::sin(angle) * w;
      x[3 * i + 2] = z0 + std::sin(angle) * u + std::cos(angle) * w;
    }
  return x;
}

TEST(AxisExtents, EllipseWidthsAcrossTheAxisAreItsAxes) {
  const double a = 3.9, b = 1.2;
  const Eigen::VectorXd x = tilted_ellipse(a, b, 0.7, 5.0, 0.3, -0.2);
  const AxisExtents e = axis_extents(x);
  EXPECT_NEAR(e.x, 5.0, 1e-12);
  // Widest and narrowest projections: 2a and 2b (directions 0.5 deg apart: 2a (1 - cos 0.25 deg)).
  EXPECT_NEAR(e.width_max, 2 * a, 2 * a * 1e-4);
  EXPECT_NEAR(e.width_min, 2 * b, 2e-3);
  EXPECT_LT(e.y, 2 * a);  // tilted: neither frame axis is the widest direction
  EXPECT_GT(e.z, 2 * b);
}

TEST(AxisExtents, AlignmentPutsTheMajorAxisOnY) {
  const double a = 3.9, b = 1.2;
  for (const double angle : {0.0, 0.4, 1.3, -0.9, 2.5}) {
    Eigen::VectorXd x = tilted_ellipse(a, b, angle, 5.0, 0.3, -0.2);
    const Eigen::VectorXd before = x;
    align_major_axis_with_y(x);
    const AxisExtents e = axis_extents(x);
    EXPECT_NEAR(e.y, 2 * a, 1e-6) << angle;
    EXPECT_NEAR(e.z, 2 * b, 1e-6) << angle;
    for (Eigen::Index i = 0; i < x.size() / 3; ++i) {
      EXPECT_EQ(x[3 * i], before[3 * i]);  // x untouched
      EXPECT_NEAR(std::hypot(x[3 * i + 1], x[3 * i + 2]), std::hypot(before[3 * i + 1], before[3 * i + 2]), 1e-12);  // a rotation about x
    }
  }
}

}  // namespace
}  // namespace erythro
