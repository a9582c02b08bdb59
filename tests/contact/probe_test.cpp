#include "erythro/contact/probe.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "erythro/core/error.hpp"

namespace erythro {
namespace {

constexpr double kDeg = M_PI / 180;

Probe make(int dim, ProbeShape shape, double r, double angle_deg) {
  ProbeGeometry g;
  g.shape = shape;
  g.radius_um = r;
  g.half_angle_deg = angle_deg;
  Probe p(dim, g);
  Eigen::VectorXd tip = Eigen::VectorXd::Zero(dim);
  tip[0] = 0.3;
  tip[dim - 1] = 1.0;
  p.set_tip(tip);
  return p;
}

// Penetration against closed forms: a point on the axis at height h above the tip is h deep in
// a sphere (h <= R); a point beside a cone's side at (rho, z) is at the perpendicular distance.
TEST(Probe, PenetrationMatchesClosedForms) {
  const Probe s = make(3, ProbeShape::Sphere, 2.5, 0);
  const double on_axis[3] = {0.3, 0.0, 1.0 + 0.2};
  EXPECT_NEAR(s.penetration(on_axis, nullptr), 0.2, 1e-12);
  const double outside[3] = {0.3, 0.0, 1.0 - 0.01};
  EXPECT_EQ(s.penetration(outside, nullptr), 0.0);
  // Sphere: depth = R - |p - c| for an off-axis point.
  const double off[3] = {0.3 + 1.0, 0.5, 1.0 + 1.0};
  EXPECT_NEAR(s.penetration(off, nullptr), 2.5 - std::sqrt(1.0 + 0.25 + 1.5 * 1.5), 1e-12);

  // Cone, tip radius r, half-angle a: a point high on the side region; distance to the side
  // line rho cos a - h sin a = r (h above the tip sphere's centre).
  const double r = 0.05, a = 20 * kDeg;
  const Probe c = make(3, ProbeShape::Cone, r, 20);
  const double h = 1.0, rho_side = (r + h * std::sin(a)) / std::cos(a);  // on the surface
  const double inside_by = 0.01;
  const double rho = rho_side - inside_by / std::cos(a);                 // moved horizontally inside
  const double p[3] = {0.3 + rho, 0.0, 1.0 + r + h};
  EXPECT_NEAR(c.penetration(p, nullptr), inside_by, 1e-12);
  // On the axis just above the tip: inside the tip cap.
  const double q[3] = {0.3, 0.0, 1.0 + 0.004};
  EXPECT_NEAR(c.penetration(q, nullptr), 0.004, 1e-12);

  // Pyramid: distance to the nearest face plane through the apex.
  const Probe y = make(3, ProbeShape::Pyramid, 0, 35);
  const double u[3] = {0.3 + 0.1, 0.05, 1.0 + 1.0};
  const double b = 35 * kDeg;
  EXPECT_NEAR(y.penetration(u, nullptr), std::sin(b) * 1.0 - std::cos(b) * 0.1, 1e-12);
}

// The depth gradient is minus the outward unit normal: unit length and equal to finite differences.
TEST(Probe, PenetrationGradientMatchesFiniteDifferences) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> ux(-0.4, 0.4), uz(0.0, 0.6);
  for (int dim : {2, 3}) {
    for (auto [shape, r, a] : {std::tuple{ProbeShape::Sphere, 1.0, 0.0}, std::tuple{ProbeShape::Cone, 0.1, 25.0},
                               std::tuple{ProbeShape::Pyramid, 0.0, 40.0}}) {
      const Probe pr = make(dim, shape, r, a);
      int checked = 0;
      for (int trial = 0; trial < 400 && checked < 40; ++trial) {
        double p[3] = {0.3 + ux(rng), ux(rng), 0};
        p[dim - 1] = 1.0 + uz(rng);
        double g[3] = {0, 0, 0};
        const double d = pr.penetration(p, g);
        if (d < 1e-3) continue;
        ++checked;
        double norm = 0;
        for (int k = 0; k < dim; ++k) norm += g[k] * g[k];
        EXPECT_NEAR(std::sqrt(norm), 1.0, 1e-12);
        const double h = 1e-7;
        for (int k = 0; k < dim; ++k) {
          double pp[3] = {p[0], p[1], p[2]}, pm[3] = {p[0], p[1], p[2]};
          pp[k] += h;
          pm[k] -= h;
          const double fd = (pr.penetration(pp, nullptr) - pr.penetration(pm, nullptr)) / (2 * h);
          EXPECT_NEAR(fd, g[k], 1e-6) << to_string(shape) << " dim " << dim << " k " << k;
        }
      }
      EXPECT_GE(checked, 20) << to_string(shape);
    }
  }
}

// First contact: the lower surface height is 0 on the axis and follows the profile off it; a
// point touched at that height has zero penetration, and a hair deeper is inside.
TEST(Probe, LowerSurfaceIsTheContactProfile) {
  for (auto [shape, r, a] : {std::tuple{ProbeShape::Sphere, 2.5, 0.0}, std::tuple{ProbeShape::Cone, 0.1, 20.0},
                             std::tuple{ProbeShape::Pyramid, 0.0, 35.0}}) {
    const Probe pr = make(3, shape, r, a);
    EXPECT_EQ(pr.lower_surface_height(0, 0), 0.0);
    for (double dx : {0.01, 0.05, 0.3, 0.9}) {
      const double h = pr.lower_surface_height(dx, 0.02);
      if (!std::isfinite(h)) continue;
      const double above[3] = {0.3 + dx, 0.02, 1.0 + h - 1e-9};
      const double below[3] = {0.3 + dx, 0.02, 1.0 + h + 1e-6};
      EXPECT_EQ(pr.penetration(above, nullptr), 0.0) << to_string(shape) << " dx " << dx;
      EXPECT_GT(pr.penetration(below, nullptr), 0.0) << to_string(shape) << " dx " << dx;
    }
  }
  // The cone's tip cap ends where the side is tangent: r cos a from the axis, at r (1 - sin a).
  const Probe c = make(3, ProbeShape::Cone, 0.1, 20);
  EXPECT_NEAR(c.lower_surface_height(0.1 * std::cos(20 * kDeg), 0), 0.1 * (1 - std::sin(20 * kDeg)), 1e-12);
}

TEST(Probe, RefusesBadGeometry) {
  ProbeGeometry g;
  g.radius_um = 0;
  EXPECT_THROW(g.validate(), InputError);
  g.shape = ProbeShape::Cone;
  g.radius_um = 0.01;
  g.half_angle_deg = 90;
  EXPECT_THROW(g.validate(), InputError);
  EXPECT_THROW(parse_probe_shape("needle"), InputError);
}

}  // namespace
}  // namespace erythro
