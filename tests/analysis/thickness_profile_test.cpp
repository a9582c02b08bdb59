#include "erythro/analysis/thickness_profile.hpp"

#include <cmath>
#include <functional>
#include <limits>
#include <numbers>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "erythro/core/error.hpp"
#include "erythro/mesh/generators.hpp"
#include "support/known_shapes.hpp"

namespace erythro {
namespace {

using Eigen::Vector3d;

using test::discocyte_mesh;
using test::map_vertices;

TEST(ThicknessProfile, OblateSpheroidGivesItsClosedForm) {
  // x^2/a^2 + y^2/a^2 + z^2/c^2 = 1: thickness 2 c sqrt(1 - r^2/a^2), the same in every direction.
  const double a = 4.0, c = 1.3;
  for (int n : {8, 16}) {
    const Membrane m = map_vertices(make_icosphere(GeodesicClass::II, n, 1.0), [&](const Vector3d& u) {
      return Vector3d(a * u.x(), a * u.y(), c * u.z());
    });
    const ShapeMetrics sm = measure_shape(m);
    const std::vector<double> radii = {0.0, 1.0, 2.0, 3.0, 3.5};
    const ThicknessProfile t = thickness_profile(m, sm, radii);
    ASSERT_EQ(t.mean_um.size(), radii.size());
    EXPECT_EQ(t.azimuths, 16);
    // The inscribed polyhedron is thinner than the spheroid by O(h^2): a few per cent at n = 8.
    const double tol = n == 8 ? 0.04 : 0.012;
    for (std::size_t i = 0; i < radii.size(); ++i) {
      const double exact = 2 * c * std::sqrt(1 - radii[i] * radii[i] / (a * a));
      EXPECT_NEAR(t.mean_um[i], exact, tol * exact) << "n " << n << " r " << radii[i];
      EXPECT_LE(t.max_um[i], exact * (1 + 1e-9)) << "inscribed: never thicker";
      EXPECT_LE(t.min_um[i], t.mean_um[i] + 1e-12);  // the mean of equal values may round past them
      EXPECT_GE(t.max_um[i], t.mean_um[i] - 1e-12);
    }
  }
}

TEST(ThicknessProfile, EvansFungMeshMatchesEquation21AndZeroOutside) {
  const DiscocyteProfile& ef = evans_fung_1972();
  const Membrane m = discocyte_mesh(ef, 32);  // 30722 vertices
  const ShapeMetrics sm = measure_shape(m);
  const std::vector<double> radii = default_thickness_radii_um();
  const ThicknessProfile t = thickness_profile(m, sm, radii);
  for (std::size_t i = 0; i < radii.size(); ++i) {
    const double exact = 2 * ef.half_thickness(radii[i]);
    if (radii[i] > ef.R0_um) {
      EXPECT_EQ(t.mean_um[i], 0.0) << "outside the cell";
    } else if (radii[i] < 3.5) {
      EXPECT_NEAR(t.mean_um[i], exact, 0.01) << "r " << radii[i];
    }
  }
  EXPECT_LT(thickness_rms_um(t, ef, 3.9), 0.01);
  // Against the Ponder fit the same mesh is measurably off.
  EXPECT_GT(thickness_rms_um(t, ponder_fit(), 3.9), 0.1);
}

TEST(ThicknessProfile, TiltedAndShiftedCellIsMeasuredInItsOwnFrame) {
  const DiscocyteProfile& ef = evans_fung_1972();
  const Membrane m0 = discocyte_mesh(ef, 16);
  const Eigen::Matrix3d rot = Eigen::AngleAxisd(0.7, Vector3d(1, 2, 0.5).normalized()).toRotationMatrix();
  const Membrane m1 = map_vertices(m0, [&](const Vector3d& p) { return Vector3d(rot * p + Vector3d(3, -1, 2)); });
  const std::vector<double> radii = {0.0, 1.5, 2.5, 3.5};
  const ThicknessProfile a = thickness_profile(m0, measure_shape(m0), radii);
  const ThicknessProfile b = thickness_profile(m1, measure_shape(m1), radii);
  for (std::size_t i = 0; i < radii.size(); ++i) EXPECT_NEAR(a.mean_um[i], b.mean_um[i], 1e-6);
}

TEST(ThicknessProfile, NonAxisymmetricCellShowsItsSpread) {
  // An ellipsoid with semi-axes 4, 3, 1: at r = 3.5 the line along y misses it, along x does not.
  const Membrane m = map_vertices(make_icosphere(GeodesicClass::II, 16, 1.0),
                                  [&](const Vector3d& u) { return Vector3d(4 * u.x(), 3 * u.y(), u.z()); });
  const std::vector<double> radii = {3.5};
  const ThicknessProfile t = thickness_profile(m, measure_shape(m), radii);
  EXPECT_EQ(t.min_um[0], 0.0);
  EXPECT_NEAR(t.max_um[0], 2 * std::sqrt(1 - 3.5 * 3.5 / 16), 0.02);
}

TEST(ThicknessProfile, RingUsesBothSides) {
  const double R = 3.0;
  const Membrane ring = make_ring(400, R);
  const ShapeMetrics sm = measure_shape(ring);
  const std::vector<double> radii = {0.0, 2.0, 3.5};
  const ThicknessProfile t = thickness_profile(ring, sm, radii);
  EXPECT_EQ(t.azimuths, 2);
  EXPECT_NEAR(t.mean_um[0], 2 * R, 1e-3);
  EXPECT_NEAR(t.mean_um[1], 2 * std::sqrt(R * R - 4.0), 1e-3);
  EXPECT_EQ(t.mean_um[2], 0.0);
}

TEST(ThicknessProfile, RefusesBadRadiiAndAzimuths) {
  const Membrane m = make_icosphere(GeodesicClass::II, 4, 3.0);
  const ShapeMetrics sm = measure_shape(m);
  const std::vector<double> bad = {1.0, -0.5};
  EXPECT_THROW(thickness_profile(m, sm, bad), InputError);
  const std::vector<double> nan = {std::numeric_limits<double>::quiet_NaN()};
  EXPECT_THROW(thickness_profile(m, sm, nan), InputError);
  const std::vector<double> ok = {1.0};
  EXPECT_THROW(thickness_profile(m, sm, ok, 0), InputError);
}

}  // namespace
}  // namespace erythro
