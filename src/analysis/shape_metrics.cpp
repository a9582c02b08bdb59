#include "erythro/analysis/shape_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include <Eigen/Dense>
#include <fmt/format.h>

#include "erythro/analysis/cross_section.hpp"
#include "erythro/core/error.hpp"
#include "membrane_check.hpp"

namespace erythro {
namespace {

using Eigen::Matrix2d;
using Eigen::Matrix3d;
using Eigen::Vector2d;
using Eigen::Vector3d;

// ---- Named tolerances (see the definitions in shape_metrics.hpp) ----
// Two gyration eigenvalues count as equal when |a - b| / max(a, b) is below this (2%).
constexpr double kEigenEqualTol = 0.02;
// 2D: "oblate" when the section's z extent is below this fraction of its x extent.
constexpr double kOblate2DExtentRatio = 0.9;
// Biconcave: centre thickness below this fraction of the maximum thickness.
constexpr double kBiconcaveCentreRatio = 0.9;
// Cup: centre mid-line displaced from the rim mid-line by more than this fraction of the
// maximum thickness.
constexpr double kMidlineShiftRatio = 0.25;
// The rim is sought where |x| >= this fraction of the section's extent on that side.
constexpr double kRimOuterFraction = 0.5;
// Frame sign: a third moment |m3| / l1^1.5 below this is "negligible" (symmetric shape) and the
// lab-component rule decides instead. Mesh round-off of a symmetric shape is ~1e-15.
constexpr double kSkewNegligible = 1e-8;
// Vertices with |y| below this (times the shape's size) lie "on" the section plane.
constexpr double kPlaneEpsRel = 1e-10;
// Uniform grid of vertical lines for thickness_max, in addition to every section vertex's x.
constexpr int kThicknessGrid = 2000;
// compare_to_reference: reference sampled with this many points per half, and both curves
// subdivided into pieces of at most 1/kComparePieces of their length.
constexpr int kReferenceSamplesPerHalf = 2000;
constexpr int kComparePieces = 4000;

bool nearly_equal(double a, double b) {
  const double m = std::max(std::abs(a), std::abs(b));
  return m == 0.0 || std::abs(a - b) / m < kEigenEqualTol;
}

// Sign rule for one axis: positive third moment, or (if negligible) largest lab component > 0.
template <typename Vec>
Vec orient_axis(const Vec& axis, double third_moment, double l1) {
  const double scale = std::pow(std::max(l1, 0.0), 1.5);
  if (scale > 0 && std::abs(third_moment) > kSkewNegligible * scale)
    return third_moment > 0 ? axis : Vec(-axis);
  Eigen::Index k = 0;
  axis.cwiseAbs().maxCoeff(&k);
  return axis[k] >= 0 ? axis : Vec(-axis);
}

void validate(const Membrane& m) { analysis_detail::check_membrane(m, "measure_shape"); }

// Thickness statistics of a section in its frame (x, z), see the header for the definitions.
void measure_section(const std::vector<Vector2d>& sec, ShapeMetrics& out) {
  double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin;
  for (const auto& p : sec) {
    xmin = std::min(xmin, p.x());
    xmax = std::max(xmax, p.x());
  }
  out.diameter_um = xmax - xmin;

  std::vector<double> xs;
  xs.reserve(sec.size() + kThicknessGrid + 2);
  xs.push_back(0.0);  // the centre
  for (const auto& p : sec) xs.push_back(p.x());
  for (int k = 0; k <= kThicknessGrid; ++k) xs.push_back(xmin + (xmax - xmin) * k / kThicknessGrid);
  const std::vector<VerticalChord> chords = vertical_chords(sec, xs);

  const VerticalChord& centre = chords[0];
  out.thickness_min_um = centre.length();
  double tmax = 0;
  // Rim on each side: thickest chord with x >= f xmax (right) or x <= f xmin (left).
  double best_right = -1, best_left = -1, mid_right = 0, mid_left = 0;
  for (std::size_t i = 0; i < xs.size(); ++i) {
    const VerticalChord& c = chords[i];
    if (!c.hit) continue;
    const double t = c.length();
    tmax = std::max(tmax, t);
    if (xmax > 0 && xs[i] >= kRimOuterFraction * xmax && t > best_right) {
      best_right = t;
      mid_right = c.mid();
    }
    if (xmin < 0 && xs[i] <= kRimOuterFraction * xmin && t > best_left) {
      best_left = t;
      mid_left = c.mid();
    }
  }
  out.thickness_max_um = tmax;

  double mid_rim = 0;
  if (best_right >= 0 && best_left >= 0) {
    mid_rim = 0.5 * (mid_right + mid_left);
  } else if (best_right >= 0) {
    mid_rim = mid_right;
  } else {
    mid_rim = mid_left;
  }
  const double mid_centre = centre.hit ? centre.mid() : mid_rim;
  if (std::abs(mid_centre - mid_rim) > kMidlineShiftRatio * tmax) {
    out.concavity = "cup";
  } else if (out.thickness_min_um < kBiconcaveCentreRatio * tmax) {
    out.concavity = "biconcave";
  } else {
    out.concavity = "convex";
  }
}

ShapeMetrics measure_3d(const Membrane& m) {
  ShapeMetrics out;
  out.dim = 3;
  const int n = m.num_particles();
  std::vector<Vector3d> v(static_cast<std::size_t>(n));
  Vector3d o = Vector3d::Zero();
  for (int i = 0; i < n; ++i) {
    v[static_cast<std::size_t>(i)] = m.positions.segment<3>(3 * i);
    o += v[static_cast<std::size_t>(i)];
  }
  o /= n;  // work relative to the vertex mean (conditioning only)
  for (auto& p : v) p -= o;

  const auto& tris = m.surface->triangles();
  double area = 0, vol = 0;
  Vector3d vol_first = Vector3d::Zero(), shell_first = Vector3d::Zero();
  Matrix3d shell_second = Matrix3d::Zero();
  for (const auto& t : tris) {
    const Vector3d& a = v[static_cast<std::size_t>(t[0])];
    const Vector3d& b = v[static_cast<std::size_t>(t[1])];
    const Vector3d& c = v[static_cast<std::size_t>(t[2])];
    const double at = 0.5 * (b - a).cross(c - a).norm();
    const double vt = a.dot(b.cross(c)) / 6.0;  // signed tetrahedron with the origin
    const Vector3d s = a + b + c;
    area += at;
    vol += vt;
    vol_first += vt * s / 4.0;
    shell_first += at * s / 3.0;
    // Exact second moment of a uniform triangle: A/12 (sum v v^T + s s^T).
    shell_second += at / 12.0 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
  }
  if (!(area > 0)) throw MeshError("measure_shape: the surface has zero area");
  if (!(vol > 0))
    throw MeshError(fmt::format("measure_shape: enclosed volume {} um^3 is not positive; the surface must "
                                "be closed and its triangles outward-oriented", vol));
  out.area_um2 = area;
  out.volume_um3 = vol;
  out.reduced_volume = 6.0 * std::sqrt(std::numbers::pi) * vol / std::pow(area, 1.5);

  const Vector3d centroid = vol_first / vol;  // volume centroid (relative to o)
  const Vector3d shell_mean = shell_first / area;
  const Matrix3d gyr = shell_second / area - shell_mean * shell_mean.transpose();
  const Eigen::SelfAdjointEigenSolver<Matrix3d> es(gyr);
  if (es.info() != Eigen::Success) throw MeshError("measure_shape: gyration tensor eigen-decomposition failed");
  const Vector3d ev = es.eigenvalues();  // ascending
  const double l1 = ev[2], l2 = ev[1], l3 = ev[0];
  out.gyration_eigenvalues = Vector3d(l1, l2, l3);

  // Third moments of the shell along the candidate axes, about the volume centroid:
  // for a uniform triangle, mean of (u . lambda)^3 over barycentric lambda = h3(u) / 10.
  auto third_moment = [&](const Vector3d& e) {
    double m3 = 0;
    for (const auto& t : tris) {
      const Vector3d& a = v[static_cast<std::size_t>(t[0])];
      const Vector3d& b = v[static_cast<std::size_t>(t[1])];
      const Vector3d& c = v[static_cast<std::size_t>(t[2])];
      const double at = 0.5 * (b - a).cross(c - a).norm();
      const double u0 = e.dot(a - centroid), u1 = e.dot(b - centroid), u2 = e.dot(c - centroid);
      const double h3 = u0 * u0 * u0 + u1 * u1 * u1 + u2 * u2 * u2 +
                        u0 * u0 * (u1 + u2) + u1 * u1 * (u0 + u2) + u2 * u2 * (u0 + u1) + u0 * u1 * u2;
      m3 += at * h3 / 10.0;
    }
    return m3 / area;
  };
  const Vector3d ex = orient_axis<Vector3d>(es.eigenvectors().col(2), third_moment(es.eigenvectors().col(2)), l1);
  const Vector3d ez = orient_axis<Vector3d>(es.eigenvectors().col(0), third_moment(es.eigenvectors().col(0)), l1);
  const Vector3d ey = ez.cross(ex);

  std::vector<Vector3d> q(v.size());
  double ymin = std::numeric_limits<double>::infinity(), ymax = -ymin, size = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vector3d d = v[i] - centroid;
    q[i] = Vector3d(ex.dot(d), ey.dot(d), ez.dot(d));
    ymin = std::min(ymin, q[i].y());
    ymax = std::max(ymax, q[i].y());
    size = std::max(size, q[i].cwiseAbs().maxCoeff());
  }
  out.diameter_minor_um = ymax - ymin;
  out.frame_origin = o + centroid;
  out.frame_rotation.row(0) = ex.transpose();
  out.frame_rotation.row(1) = ey.transpose();
  out.frame_rotation.row(2) = ez.transpose();

  auto loops = section_at_y0(q, tris, kPlaneEpsRel * size);
  const bool have_section = !loops.empty() && loops.front().size() >= 3;
  if (have_section) {
    out.section_loops = static_cast<int>(loops.size());
    out.section = std::move(loops.front());
  } else {
    out.section_failure = "the principal plane y = 0 does not cut the surface in a closed loop";
  }

  if (nearly_equal(l1, l3)) {
    out.branch = "spherical";
  } else if (nearly_equal(l1, l2) && !nearly_equal(l2, l3)) {
    out.branch = "oblate-axisymmetric";
  } else if (nearly_equal(l2, l3) && !nearly_equal(l1, l2)) {
    out.branch = "prolate";
  } else {
    out.branch = "triaxial";
  }
  if (have_section) {
    measure_section(out.section, out);
  } else {
    double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin;
    for (const Vector3d& p : q) {
      xmin = std::min(xmin, p.x());
      xmax = std::max(xmax, p.x());
    }
    out.diameter_um = xmax - xmin;
    out.thickness_max_um = out.thickness_min_um = std::numeric_limits<double>::quiet_NaN();
    out.concavity = "unmeasured";
  }
  return out;
}

ShapeMetrics measure_2d(const Membrane& m) {
  ShapeMetrics out;
  out.dim = 2;
  const int n = m.num_particles();
  std::vector<Vector2d> p(static_cast<std::size_t>(n));
  Vector2d o = Vector2d::Zero();
  for (int i = 0; i < n; ++i) {
    p[static_cast<std::size_t>(i)] = m.positions.segment<2>(2 * i);
    o += p[static_cast<std::size_t>(i)];
  }
  o /= n;
  for (auto& x : p) x -= o;

  double area2 = 0, perim = 0;
  Vector2d area_first = Vector2d::Zero(), ring_first = Vector2d::Zero();
  Matrix2d ring_second = Matrix2d::Zero();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vector2d& a = p[i];
    const Vector2d& b = p[(i + 1) % p.size()];
    const double cr = a.x() * b.y() - b.x() * a.y();
    const double len = (b - a).norm();
    area2 += cr;
    area_first += cr * (a + b);
    perim += len;
    ring_first += len * (a + b) / 2.0;
    // Exact second moment of a uniform segment: L/6 (2 a a^T + 2 b b^T + a b^T + b a^T).
    ring_second += len / 6.0 *
                   (2.0 * a * a.transpose() + 2.0 * b * b.transpose() + a * b.transpose() + b * a.transpose());
  }
  const double area = 0.5 * area2;
  if (!(area > 0))
    throw MeshError(fmt::format("measure_shape: ring encloses signed area {} um^2; it must be a simple "
                                "counter-clockwise ring", area));
  if (!(perim > 0)) throw MeshError("measure_shape: ring has zero length");
  out.section_area_um2 = area;
  out.perimeter_um = perim;
  out.reduced_volume = 4.0 * std::numbers::pi * area / (perim * perim);

  const Vector2d centroid = area_first / (6.0 * area);
  const Vector2d ring_mean = ring_first / perim;
  const Matrix2d gyr = ring_second / perim - ring_mean * ring_mean.transpose();
  const Eigen::SelfAdjointEigenSolver<Matrix2d> es(gyr);
  const double l1 = es.eigenvalues()[1], l2 = es.eigenvalues()[0];
  out.gyration_eigenvalues = Vector3d(l1, l2, 0.0);

  const Vector2d e1 = es.eigenvectors().col(1);
  double m3 = 0;  // third moment of the ring along e1: mean over a segment of u^3 = h3(ua, ub) / 4
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vector2d& a = p[i];
    const Vector2d& b = p[(i + 1) % p.size()];
    const double ua = e1.dot(a - centroid), ub = e1.dot(b - centroid);
    m3 += (b - a).norm() * (ua * ua * ua + ua * ua * ub + ua * ub * ub + ub * ub * ub) / 4.0;
  }
  const Vector2d ex = orient_axis<Vector2d>(e1, m3 / perim, l1);
  const Vector2d ez(-ex.y(), ex.x());  // +90 deg: keeps the ring counter-clockwise

  out.section.reserve(p.size());
  double zmin = std::numeric_limits<double>::infinity(), zmax = -zmin;
  for (const auto& x : p) {
    const Vector2d d = x - centroid;
    out.section.emplace_back(ex.dot(d), ez.dot(d));
    zmin = std::min(zmin, out.section.back().y());
    zmax = std::max(zmax, out.section.back().y());
  }
  out.section_loops = 1;
  out.frame_origin = Vector3d(o.x() + centroid.x(), o.y() + centroid.y(), 0.0);
  out.frame_rotation.setIdentity();
  out.frame_rotation.block<1, 2>(0, 0) = ex.transpose();
  out.frame_rotation.block<1, 2>(1, 0) = ez.transpose();
  measure_section(out.section, out);
  out.branch = (zmax - zmin) < kOblate2DExtentRatio * out.diameter_um ? "oblate" : "circular";
  return out;
}

// Samples of a closed polyline: vertices plus subdivisions into pieces <= length / pieces,
// with trapezoid arc-length weights.
void sample_closed(const std::vector<Vector2d>& c, int pieces, std::vector<Vector2d>& pts,
                   std::vector<double>& w) {
  const double h = closed_polyline_length(c) / pieces;
  pts.clear();
  std::vector<double> seg;  // length of the piece after each sample
  for (std::size_t i = 0; i < c.size(); ++i) {
    const Vector2d& a = c[i];
    const Vector2d& b = c[(i + 1) % c.size()];
    const double len = (b - a).norm();
    const int k = h > 0 ? std::max(1, static_cast<int>(std::ceil(len / h))) : 1;
    for (int j = 0; j < k; ++j) {
      pts.push_back(a + (b - a) * (static_cast<double>(j) / k));
      seg.push_back(len / k);
    }
  }
  w.assign(pts.size(), 0.0);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    w[i] += 0.5 * seg[i];
    w[(i + 1) % pts.size()] += 0.5 * seg[i];
  }
}

}  // namespace

ShapeMetrics measure_shape(const Membrane& membrane) {
  validate(membrane);
  return membrane.dim == 3 ? measure_3d(membrane) : measure_2d(membrane);
}

Membrane to_principal_frame(const Membrane& membrane, const ShapeMetrics& metrics) {
  Membrane out = membrane;
  const int d = membrane.dim;
  const Eigen::MatrixXd rot = metrics.frame_rotation.topLeftCorner(d, d);
  const Eigen::VectorXd origin = metrics.frame_origin.head(d);
  for (int i = 0; i < membrane.num_particles(); ++i) {
    out.positions.segment(d * i, d) = rot * (membrane.positions.segment(d * i, d) - origin);
    if (membrane.reference.size() == membrane.positions.size())
      out.reference.segment(d * i, d) = rot * membrane.reference.segment(d * i, d);
  }
  return out;
}

ProfileDeviation compare_to_reference(const std::vector<Eigen::Vector2d>& section,
                                      const DiscocyteProfile& reference) {
  if (section.empty()) {  // not measured (ShapeMetrics::section_failure)
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    return {nan, nan};
  }
  if (section.size() < 3)
    throw InputError("section", fmt::format("{} points", section.size()), "a closed polyline of at least 3 points");
  for (const auto& p : section)
    if (!p.allFinite()) throw InputError("section", "non-finite point", "finite coordinates (um)");
  const std::vector<Vector2d> theirs = reference.outline(kReferenceSamplesPerHalf);

  ProfileDeviation dev;
  double mean_sq[2] = {0, 0};
  const std::vector<Vector2d>* from[2] = {&section, &theirs};
  const std::vector<Vector2d>* to[2] = {&theirs, &section};
  std::vector<Vector2d> pts;
  std::vector<double> w;
  for (int dir = 0; dir < 2; ++dir) {
    sample_closed(*from[dir], kComparePieces, pts, w);
    const ClosedPolylineDistance distance(*to[dir]);
    double sw = 0, swd = 0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const double d = distance(pts[i]);
      dev.max_um = std::max(dev.max_um, d);
      sw += w[i];
      swd += w[i] * d * d;
    }
    mean_sq[dir] = sw > 0 ? swd / sw : 0.0;
  }
  dev.rms_um = std::sqrt(0.5 * (mean_sq[0] + mean_sq[1]));
  return dev;
}

}  // namespace erythro
