#include "erythro/analysis/shape_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "erythro/analysis/cross_section.hpp"
#include "erythro/core/error.hpp"
#include "erythro/mesh/generators.hpp"
#include "support/known_shapes.hpp"

namespace erythro {
namespace {

constexpr double kPi = std::numbers::pi;
using Eigen::Vector2d;
using Eigen::Vector3d;

using test::discocyte_mesh;
using test::map_vertices;

double max_edge_length(const Membrane& m) {
  double h = 0;
  for (const auto& e : m.surface->edges())
    h = std::max(h, (m.positions.segment<3>(3 * e[0]) - m.positions.segment<3>(3 * e[1])).norm());
  return h;
}

// Smallest distance from the origin to a face plane: the polyhedron contains that ball.
double inscribed_radius(const Membrane& m) {
  double r = std::numeric_limits<double>::infinity();
  for (const auto& t : m.surface->triangles()) {
    const Vector3d a = m.positions.segment<3>(3 * t[0]), b = m.positions.segment<3>(3 * t[1]),
                   c = m.positions.segment<3>(3 * t[2]);
    r = std::min(r, std::abs((b - a).cross(c - a).normalized().dot(a)));
  }
  return r;
}

Membrane ring_from(const std::vector<Vector2d>& pts) {
  Membrane m;
  m.dim = 2;
  m.positions.resize(2 * static_cast<Eigen::Index>(pts.size()));
  for (std::size_t i = 0; i < pts.size(); ++i) m.positions.segment<2>(2 * static_cast<Eigen::Index>(i)) = pts[i];
  m.reference = m.positions;
  return m;
}

// Area of the Evans-Fung surface of revolution by composite Simpson on r = R0 sin t,
// z = 1/2 cos t P(sin^2 t) (smooth in t): A = 2 int_0^{pi/2} 2 pi r |(r', z')| dt.
double profile_area_by_quadrature(const DiscocyteProfile& p) {
  auto integrand = [&](double t) {
    const double s = std::sin(t) * std::sin(t);
    const double P = p.C0_um + p.C2_um * s + p.C4_um * s * s, dP = p.C2_um + 2 * p.C4_um * s;
    const double r = p.R0_um * std::sin(t), dr = p.R0_um * std::cos(t);
    const double dz = 0.5 * (-std::sin(t) * P + std::cos(t) * dP * 2 * std::sin(t) * std::cos(t));
    return 2 * kPi * r * std::hypot(dr, dz);
  };
  const int n = 20000;
  const double h = 0.5 * kPi / n;
  double sum = integrand(0) + integrand(0.5 * kPi);
  for (int i = 1; i < n; ++i) sum += (i % 2 ? 4 : 2) * integrand(i * h);
  return 2 * sum * h / 3;
}

// Volume in closed form: V = pi R0^2 int_0^1 sqrt(1-s) P(s) ds = pi R0^2 (2/3 C0 + 4/15 C2 + 16/105 C4).
double profile_volume(const DiscocyteProfile& p) {
  return kPi * p.R0_um * p.R0_um * (2.0 / 3 * p.C0_um + 4.0 / 15 * p.C2_um + 16.0 / 105 * p.C4_um);
}

// ---------------------------------------------------------------------------------------------

TEST(ShapeMetrics, SphereWithinInscribedPolyhedronBounds) {
  const double r = 3.3;
  const Membrane m = make_sphere_with_count(1922, r);
  const double r_in = inscribed_radius(m);
  // By hand: 3840 faces of mean area 4 pi r^2 / 3840 = 0.036 um^2, edges ~0.29 um, face
  // circumradius ~0.17 um, so the faces sit at most ~0.17^2 / (2 r) = 0.005 um inside the sphere.
  ASSERT_GT(r_in, r - 0.01);
  const ShapeMetrics s = measure_shape(m);
  EXPECT_EQ(s.dim, 3);
  // Inscribed convex polyhedron containing the ball of radius r_in: V, A between the two balls'.
  EXPECT_LT(s.volume_um3, 4.0 / 3 * kPi * r * r * r);
  EXPECT_GT(s.volume_um3, 4.0 / 3 * kPi * r_in * r_in * r_in);
  EXPECT_LT(s.area_um2, 4 * kPi * r * r);
  EXPECT_GT(s.area_um2, 4 * kPi * r_in * r_in);
  EXPECT_NEAR(s.reduced_volume, 1.0, 0.005);
  EXPECT_LE(s.reduced_volume, 1.0);
  EXPECT_EQ(s.branch, "spherical");
  EXPECT_EQ(s.concavity, "convex");
  EXPECT_EQ(s.section_loops, 1);
  for (double d : {s.diameter_um, s.diameter_minor_um, s.thickness_min_um, s.thickness_max_um}) {
    EXPECT_LE(d, 2 * r + 1e-12);
    EXPECT_GE(d, 2 * r_in - 1e-12);
  }
  for (const auto& p : s.section) {  // the cut lies on edges: between the two spheres
    EXPECT_LE(p.norm(), r + 1e-9);
    EXPECT_GE(p.norm(), r_in - 1e-9);
  }
  EXPECT_GT(signed_area(s.section), 0);  // counter-clockwise
}

TEST(ShapeMetrics, EvansFungSurfaceMatchesPublishedAndFormula) {
  const DiscocyteProfile& ef = evans_fung_1972();
  const Membrane m = discocyte_mesh(ef, 16);  // 7682 vertices
  const double h = max_edge_length(m);
  ASSERT_LT(h, 0.25);
  // Mesh tolerance: the cut points lie on edges (chords); a chord of length h on a curve of
  // curvature radius >= rho deviates by at most h^2 / (8 rho). The profile's tightest meridian
  // radius is 0.98 um (just outside the rim top, r = 3.03 um; 1.15 um at r = R0), its parallel
  // radii are larger; take rho = 0.5 um for margin.
  const double tol = h * h / (8 * 0.5);
  const ShapeMetrics s = measure_shape(m);
  EXPECT_NEAR(s.diameter_um, 7.82, tol);
  EXPECT_LE(s.diameter_um, 7.82 + 1e-9);
  EXPECT_NEAR(s.diameter_minor_um, 7.82, tol);
  EXPECT_NEAR(s.thickness_min_um, 0.81, tol);
  EXPECT_NEAR(s.thickness_max_um, ef.thickness_max_um(), tol);
  EXPECT_NEAR(s.thickness_max_um, 2.58, 0.02 + tol);  // published (the formula gives 2.566)
  // Published A 135, V 94 (Table 2.1): within a few percent. The formula's own integrals are
  // A = 134.09, V = 94.09; the inscribed mesh matches those tightly.
  EXPECT_NEAR(s.area_um2, 135.0, 0.03 * 135.0);
  EXPECT_NEAR(s.volume_um3, 94.0, 0.03 * 94.0);
  const double a_exact = profile_area_by_quadrature(ef), v_exact = profile_volume(ef);
  EXPECT_NEAR(a_exact, 134.09, 0.01);
  EXPECT_NEAR(v_exact, 94.09, 0.01);
  EXPECT_NEAR(s.area_um2, a_exact, 0.002 * a_exact);
  EXPECT_NEAR(s.volume_um3, v_exact, 0.002 * v_exact);
  EXPECT_LT(s.area_um2, a_exact);  // inscribed
  EXPECT_NEAR(s.reduced_volume, 6 * std::sqrt(kPi) * v_exact / std::pow(a_exact, 1.5), 0.005);
  EXPECT_EQ(s.branch, "oblate-axisymmetric");
  EXPECT_EQ(s.concavity, "biconcave");
  EXPECT_EQ(s.section_loops, 1);
  EXPECT_GT(s.gyration_eigenvalues[0], 0);
  EXPECT_GE(s.gyration_eigenvalues[0], s.gyration_eigenvalues[1]);
  EXPECT_GE(s.gyration_eigenvalues[1], s.gyration_eigenvalues[2]);
  EXPECT_LT(s.gyration_eigenvalues[2], 0.5 * s.gyration_eigenvalues[1]);

  const ProfileDeviation own = compare_to_reference(s.section, ef);
  EXPECT_LT(own.rms_um, tol);  // tol < 0.01 um here
  EXPECT_LT(own.max_um, tol);
  EXPECT_LE(own.rms_um, own.max_um);
  const ProfileDeviation other = compare_to_reference(s.section, ponder_fit());
  EXPECT_GT(other.rms_um, 0.1);
  EXPECT_GT(other.max_um, 0.3);  // Ponder's R0 is 0.37 um larger
}

TEST(ShapeMetrics, FrameInvariantUnderRotationAndTranslation) {
  const Membrane m = discocyte_mesh(evans_fung_1972(), 8);
  const Eigen::Matrix3d rot = Eigen::AngleAxisd(1.1, Vector3d(0.3, -0.5, 0.81).normalized()).toRotationMatrix();
  const Vector3d shift(5.0, -3.0, 2.0);
  const Membrane moved = map_vertices(m, [&](const Vector3d& p) { return Vector3d(rot * p + shift); });
  const ShapeMetrics a = measure_shape(m), b = measure_shape(moved);
  const double eps = 1e-9;
  EXPECT_NEAR(a.diameter_um, b.diameter_um, eps);
  EXPECT_NEAR(a.diameter_minor_um, b.diameter_minor_um, eps);
  EXPECT_NEAR(a.thickness_min_um, b.thickness_min_um, eps);
  EXPECT_NEAR(a.thickness_max_um, b.thickness_max_um, eps);
  EXPECT_NEAR(a.area_um2, b.area_um2, eps);
  EXPECT_NEAR(a.volume_um3, b.volume_um3, eps);
  EXPECT_NEAR(a.reduced_volume, b.reduced_volume, eps);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(a.gyration_eigenvalues[k], b.gyration_eigenvalues[k], eps);
  EXPECT_EQ(a.branch, b.branch);
  EXPECT_EQ(a.concavity, b.concavity);
  EXPECT_EQ(a.section.size(), b.section.size());
  const ProfileDeviation da = compare_to_reference(a.section, evans_fung_1972());
  const ProfileDeviation db = compare_to_reference(b.section, evans_fung_1972());
  EXPECT_NEAR(da.rms_um, db.rms_um, 1e-9);
  EXPECT_NEAR(da.max_um, db.max_um, 1e-9);
}

TEST(ShapeMetrics, EvansFungRingInTwoDimensions) {
  const DiscocyteProfile& ef = evans_fung_1972();
  const int n = 400;
  std::vector<Vector2d> pts;
  for (int k = 0; k < n; ++k) {  // r = R0 cos(phi), z = 1/2 sin(phi) P(cos^2 phi): CCW
    const double phi = 2 * kPi * k / n, c = std::cos(phi);
    pts.emplace_back(ef.R0_um * c, 0.5 * std::sin(phi) * (ef.C0_um + ef.C2_um * c * c + ef.C4_um * c * c * c * c));
  }
  const ShapeMetrics s = measure_shape(ring_from(pts));
  EXPECT_EQ(s.dim, 2);
  EXPECT_NEAR(s.diameter_um, 7.82, 1e-9);      // vertices at phi = 0, pi
  EXPECT_NEAR(s.thickness_min_um, 0.81, 1e-9);  // vertices at phi = pi/2, 3 pi/2
  EXPECT_NEAR(s.thickness_max_um, ef.thickness_max_um(), 1e-3);
  EXPECT_NEAR(s.thickness_max_um, 2.58, 0.02);
  const double area = ef.R0_um * (ef.C0_um * kPi / 2 + ef.C2_um * kPi / 8 + ef.C4_um * kPi / 16);
  EXPECT_NEAR(s.section_area_um2, area, 1e-3 * area);
  EXPECT_NEAR(s.perimeter_um, closed_polyline_length(pts), 1e-9);
  EXPECT_NEAR(s.reduced_volume, 4 * kPi * s.section_area_um2 / (s.perimeter_um * s.perimeter_um), 1e-12);
  EXPECT_EQ(s.branch, "oblate");
  EXPECT_EQ(s.concavity, "biconcave");
  EXPECT_EQ(s.gyration_eigenvalues[2], 0.0);
  EXPECT_EQ(s.section.size(), pts.size());
  EXPECT_GT(signed_area(s.section), 0);
  const ProfileDeviation own = compare_to_reference(s.section, ef);
  EXPECT_LT(own.rms_um, 1e-3);
  EXPECT_LT(own.max_um, 2e-3);
  EXPECT_GT(compare_to_reference(s.section, ponder_fit()).max_um, 0.3);
}

TEST(ShapeMetrics, EllipseRingGivesAxesAndExactPolygonArea) {
  const double a = 4.0, b = 1.5;
  const int n = 400;
  std::vector<Vector2d> pts;
  const double th = 0.7;  // rotate by 0.7 rad and shift: the result must not change
  const Eigen::Rotation2Dd rot(th);
  for (int k = 0; k < n; ++k) {
    const double phi = 2 * kPi * k / n;
    pts.push_back(rot * Vector2d(a * std::cos(phi), b * std::sin(phi)) + Vector2d(-2.0, 7.0));
  }
  const ShapeMetrics s = measure_shape(ring_from(pts));
  EXPECT_NEAR(s.diameter_um, 2 * a, 1e-9);
  EXPECT_NEAR(s.thickness_min_um, 2 * b, 1e-9);
  EXPECT_NEAR(s.thickness_max_um, 2 * b, 1e-9);
  // Affine image of the regular n-gon: area n/2 a b sin(2 pi / n).
  EXPECT_NEAR(s.section_area_um2, 0.5 * n * a * b * std::sin(2 * kPi / n), 1e-9);
  EXPECT_EQ(s.branch, "oblate");
  EXPECT_EQ(s.concavity, "convex");
  EXPECT_GT(s.gyration_eigenvalues[0], s.gyration_eigenvalues[1]);
}

TEST(ShapeMetrics, CircleRingHasReducedAreaOne) {
  const int n = 400;
  const double r = 3.0;
  const ShapeMetrics s = measure_shape(make_ring(n, r));
  // Regular n-gon: 4 pi A / P^2 = pi / (n tan(pi / n)).
  EXPECT_NEAR(s.reduced_volume, kPi / (n * std::tan(kPi / n)), 1e-12);
  EXPECT_NEAR(s.reduced_volume, 1.0, 1e-4);
  EXPECT_NEAR(s.section_area_um2, 0.5 * n * r * r * std::sin(2 * kPi / n), 1e-9);
  EXPECT_NEAR(s.perimeter_um, 2 * n * r * std::sin(kPi / n), 1e-9);
  EXPECT_EQ(s.branch, "circular");
  EXPECT_EQ(s.concavity, "convex");
  // The axes of a circle are arbitrary: any extent lies between the n-gon's in- and out-diameter.
  for (double d : {s.diameter_um, s.thickness_min_um, s.thickness_max_um}) {
    EXPECT_LE(d, 2 * r + 1e-9);
    EXPECT_GE(d, 2 * r * std::cos(kPi / n) - 1e-9);
  }
}

TEST(ShapeMetrics, EllipsoidBranches) {
  const Membrane sphere = make_icosphere(GeodesicClass::II, 8, 1.0);
  auto scaled = [&](double ax, double ay, double az) {
    return measure_shape(map_vertices(sphere, [&](const Vector3d& p) { return Vector3d(ax * p.x(), ay * p.y(), az * p.z()); }));
  };
  const ShapeMetrics prolate = scaled(4.0, 2.0, 2.0);
  EXPECT_EQ(prolate.branch, "prolate");
  EXPECT_NEAR(prolate.diameter_um, 8.0, 0.02);
  EXPECT_NEAR(prolate.diameter_minor_um, 4.0, 0.02);
  const ShapeMetrics triaxial = scaled(4.0, 3.0, 2.0);
  EXPECT_EQ(triaxial.branch, "triaxial");
  EXPECT_NEAR(triaxial.diameter_um, 8.0, 0.02);
  EXPECT_NEAR(triaxial.diameter_minor_um, 6.0, 0.02);
  EXPECT_NEAR(triaxial.thickness_min_um, 4.0, 0.02);
  const ShapeMetrics oblate = scaled(4.0, 4.0, 1.5);
  EXPECT_EQ(oblate.branch, "oblate-axisymmetric");
  EXPECT_EQ(oblate.concavity, "convex");
  EXPECT_NEAR(oblate.thickness_min_um, 3.0, 0.02);
  EXPECT_NEAR(oblate.thickness_max_um, 3.0, 0.02);
  EXPECT_NEAR(oblate.diameter_um, 8.0, 0.02);
  // The same ellipsoid given along another axis order is found in its own frame.
  const ShapeMetrics oblate_y = scaled(4.0, 1.5, 4.0);
  EXPECT_EQ(oblate_y.branch, "oblate-axisymmetric");
  EXPECT_NEAR(oblate_y.thickness_min_um, 3.0, 0.02);
}

TEST(ShapeMetrics, CupShapesAreRecognised) {
  // A flattened ellipsoid bent into a bowl: z += k (x^2 + y^2). Vertical shifts keep the
  // surface embedded; the centre mid-line sits k (R/2)^2 = 1.2 um below the outer half's.
  const Membrane sphere = make_icosphere(GeodesicClass::II, 8, 1.0);
  const Membrane bowl = map_vertices(sphere, [](const Vector3d& p) {
    const Vector3d q(4.0 * p.x(), 4.0 * p.y(), 0.8 * p.z());
    return Vector3d(q.x(), q.y(), q.z() + 0.3 * (q.x() * q.x() + q.y() * q.y()));
  });
  const ShapeMetrics s = measure_shape(bowl);
  EXPECT_EQ(s.concavity, "cup");
  EXPECT_NEAR(s.thickness_min_um, 1.6, 0.02);
  EXPECT_EQ(s.branch, "oblate-axisymmetric");

  std::vector<Vector2d> pts;
  for (int k = 0; k < 400; ++k) {
    const double phi = 2 * kPi * k / 400, x = 4.0 * std::cos(phi);
    pts.emplace_back(x, 0.8 * std::sin(phi) + 0.3 * x * x);
  }
  const ShapeMetrics s2 = measure_shape(ring_from(pts));
  EXPECT_EQ(s2.concavity, "cup");
  EXPECT_NEAR(s2.thickness_min_um, 1.6, 1e-3);
}

TEST(ShapeMetrics, SectionThroughVerticesOnThePlane) {
  // Octahedron: four vertices lie exactly on y = 0; they count as y = +eps, so the cut is the
  // square through them, one loop, no duplicates.
  const std::vector<Vector3d> v = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  std::vector<std::array<int, 3>> tris = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                                          {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  const auto loops = section_at_y0(v, tris, 1e-10);
  ASSERT_EQ(loops.size(), 1u);
  ASSERT_EQ(loops[0].size(), 4u);
  EXPECT_NEAR(loops[0][0].x(), 1.0, 1e-9);  // starts at the largest x
  EXPECT_NEAR(signed_area(loops[0]), 2.0, 1e-9);
  // Two disjoint octahedra (the second twice as large, shifted along x): two loops, the
  // longest first, each counter-clockwise.
  std::vector<Vector3d> v2 = v;
  for (const auto& p : v) v2.push_back(2.0 * p + Vector3d(10, 0, 0));
  auto tris2 = tris;
  for (const auto& t : tris) tris2.push_back({t[0] + 6, t[1] + 6, t[2] + 6});
  const auto two = section_at_y0(v2, tris2, 1e-10);
  ASSERT_EQ(two.size(), 2u);
  EXPECT_NEAR(signed_area(two[0]), 8.0, 1e-9);
  EXPECT_NEAR(signed_area(two[1]), 2.0, 1e-9);
  EXPECT_NEAR(two[0][0].x(), 12.0, 1e-9);
  // And a vertical chord through a vertex and along a vertical segment.
  const std::vector<Vector2d> square = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const auto chords = vertical_chords(square, {0.0, 0.5, 1.0, 2.0});
  EXPECT_TRUE(chords[0].hit);
  EXPECT_DOUBLE_EQ(chords[0].length(), 1.0);
  EXPECT_DOUBLE_EQ(chords[1].length(), 1.0);
  EXPECT_DOUBLE_EQ(chords[2].length(), 1.0);
  EXPECT_FALSE(chords[3].hit);
}

TEST(ShapeMetrics, GridDistanceEqualsBruteForce) {
  const auto outline = evans_fung_1972().outline(300);
  const ClosedPolylineDistance grid(outline);
  for (int i = 0; i < 2000; ++i) {  // deterministic scatter over and around the curve
    const Vector2d p(-6.0 + 12.0 * std::fmod(0.6180339887 * i, 1.0), -3.0 + 6.0 * std::fmod(0.7548776662 * i, 1.0));
    EXPECT_NEAR(grid(p), distance_to_closed_polyline(p, outline), 1e-12) << p.transpose();
  }
  EXPECT_NEAR(grid(Vector2d(100.0, 0.0)), 100.0 - 3.91, 1e-9);  // far outside the grid
}

TEST(ShapeMetrics, CompareToReferenceClosedForms) {
  // C2 = C4 = 0, C0 = 2 R0: the reference is the circle of radius R0 = 2.
  const DiscocyteProfile circle{"test", "test", 2.0, 4.0, 0.0, 0.0};
  auto ring = [](double radius, Vector2d centre) {
    std::vector<Vector2d> pts;
    for (int k = 0; k < 1000; ++k) {
      const double phi = 2 * kPi * k / 1000;
      pts.push_back(centre + radius * Vector2d(std::cos(phi), std::sin(phi)));
    }
    return pts;
  };
  const ProfileDeviation same = compare_to_reference(ring(2.0, {0, 0}), circle);
  EXPECT_LT(same.max_um, 1e-4);
  // Concentric circle of radius 2.5: every distance is 0.5.
  const ProfileDeviation bigger = compare_to_reference(ring(2.5, {0, 0}), circle);
  EXPECT_NEAR(bigger.rms_um, 0.5, 1e-4);
  EXPECT_NEAR(bigger.max_um, 0.5, 1e-4);
  // Shifted by 0.3: Hausdorff 0.3; both directions give d(phi) = |sqrt(4.09 + 1.2 cos phi) - 2|
  // in the angle about the other circle's centre, weighted uniformly in arc length.
  const ProfileDeviation shifted = compare_to_reference(ring(2.0, {0.3, 0}), circle);
  EXPECT_NEAR(shifted.max_um, 0.3, 1e-4);
  double ms = 0;
  const int q = 100000;
  for (int k = 0; k < q; ++k) {
    const double d = std::sqrt(4.09 + 1.2 * std::cos(2 * kPi * (k + 0.5) / q)) - 2.0;
    ms += d * d / q;
  }
  EXPECT_NEAR(shifted.rms_um, std::sqrt(ms), 1e-4);
  // The same curve sampled very unevenly (phi = 2 pi (u + 0.15 sin 2 pi u)): the arc-length
  // weighting makes the result independent of the sampling.
  std::vector<Vector2d> uneven;
  for (int k = 0; k < 300; ++k) {
    const double u = k / 300.0, phi = 2 * kPi * (u + 0.15 * std::sin(2 * kPi * u));
    uneven.push_back(Vector2d(0.3, 0) + 2.0 * Vector2d(std::cos(phi), std::sin(phi)));
  }
  const ProfileDeviation uneven_dev = compare_to_reference(uneven, circle);
  EXPECT_NEAR(uneven_dev.rms_um, std::sqrt(ms), 2e-4);
  EXPECT_NEAR(uneven_dev.max_um, 0.3, 2e-4);
  EXPECT_THROW(compare_to_reference({{0, 0}, {1, 0}}, circle), InputError);
}

TEST(ShapeMetrics, RejectsInvalidInput) {
  Membrane bad = make_ring(10, 1.0);
  bad.dim = 4;
  EXPECT_THROW(measure_shape(bad), InputError);
  Membrane no_surface = make_sphere_with_count(122, 1.0);
  no_surface.surface.reset();
  EXPECT_THROW(measure_shape(no_surface), MeshError);
  Membrane clockwise = make_ring(10, 1.0);
  for (int i = 0; i < 10; ++i) clockwise.positions[2 * i + 1] *= -1;
  EXPECT_THROW(measure_shape(clockwise), MeshError);
  Membrane inverted = make_sphere_with_count(122, 1.0);
  inverted.positions *= -1;  // point reflection: triangles now face inwards
  EXPECT_THROW(measure_shape(inverted), MeshError);
  Membrane nan = make_ring(10, 1.0);
  nan.positions[3] = std::nan("");
  EXPECT_THROW(measure_shape(nan), InputError);
}

}  // namespace
}  // namespace erythro
