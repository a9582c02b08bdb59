#include "erythro/analysis/thickness_profile.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <fmt/format.h>

#include "erythro/analysis/cross_section.hpp"
#include "erythro/core/error.hpp"

namespace erythro {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

struct Line {
  double x = 0, y = 0;
  double top = -std::numeric_limits<double>::infinity(), bottom = std::numeric_limits<double>::infinity();
};

// Every triangle against every vertical line inside its xy bounding box: the height of the
// triangle's plane over the line where the line's foot lies in the projected triangle (inclusive
// edges, so a line through an edge or vertex is not missed).
void cross_triangles(const std::vector<Vector3d>& p, const std::vector<std::array<int, 3>>& triangles, std::vector<Line>& lines) {
  constexpr double kEdgeSlack = 1e-12;
  for (const auto& t : triangles) {
    const Vector3d &a = p[static_cast<std::size_t>(t[0])], &b = p[static_cast<std::size_t>(t[1])], &c = p[static_cast<std::size_t>(t[2])];
    const double xmin = std::min({a.x(), b.x(), c.x()}), xmax = std::max({a.x(), b.x(), c.x()});
    const double ymin = std::min({a.y(), b.y(), c.y()}), ymax = std::max({a.y(), b.y(), c.y()});
    const double det = (b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y());
    if (std::abs(det) < 1e-300) continue;  // vertical triangle: its neighbours give the crossing
    for (Line& l : lines) {
      if (l.x < xmin || l.x > xmax || l.y < ymin || l.y > ymax) continue;
      const double u = ((l.x - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (l.y - a.y())) / det;
      const double v = ((b.x() - a.x()) * (l.y - a.y()) - (l.x - a.x()) * (b.y() - a.y())) / det;
      if (u < -kEdgeSlack || v < -kEdgeSlack || u + v > 1 + kEdgeSlack) continue;
      const double z = a.z() + u * (b.z() - a.z()) + v * (c.z() - a.z());
      l.top = std::max(l.top, z);
      l.bottom = std::min(l.bottom, z);
    }
  }
}

}  // namespace

std::vector<double> default_thickness_radii_um() {
  std::vector<double> r;
  for (int i = 0; i <= 18; ++i) r.push_back(0.25 * i);
  return r;
}

ThicknessProfile thickness_profile(const Membrane& membrane, const ShapeMetrics& metrics, std::span<const double> radii_um,
                                   int azimuths) {
  for (double r : radii_um)
    if (!std::isfinite(r) || r < 0) throw InputError("radius", fmt::format("{:g}", r), "a finite distance from the axis >= 0 um");
  ThicknessProfile out;
  out.r_um.assign(radii_um.begin(), radii_um.end());
  const int d = membrane.dim;
  if (d == 2) {
    out.azimuths = 2;
    std::vector<double> xs;
    for (double r : radii_um) {
      xs.push_back(r);
      xs.push_back(-r);
    }
    const std::vector<VerticalChord> chords = vertical_chords(metrics.section, xs);
    for (std::size_t i = 0; i < radii_um.size(); ++i) {
      const double a = chords[2 * i].length(), b = chords[2 * i + 1].length();
      out.mean_um.push_back(0.5 * (a + b));
      out.min_um.push_back(std::min(a, b));
      out.max_um.push_back(std::max(a, b));
    }
    return out;
  }
  if (azimuths < 1) throw InputError("azimuths", std::to_string(azimuths), "1 or more");
  out.azimuths = azimuths;
  const int n = membrane.num_particles();
  std::vector<Vector3d> p(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
    p[static_cast<std::size_t>(i)] = metrics.frame_rotation * (membrane.positions.segment<3>(3 * i) - metrics.frame_origin);
  std::vector<Line> lines;
  for (double r : radii_um)
    for (int k = 0; k < azimuths; ++k) {
      const double phi = 2.0 * std::numbers::pi * k / azimuths;
      lines.push_back({r * std::cos(phi), r * std::sin(phi)});
    }
  cross_triangles(p, membrane.surface->triangles(), lines);
  for (std::size_t i = 0; i < radii_um.size(); ++i) {
    double sum = 0, lo = std::numeric_limits<double>::infinity(), hi = 0;
    for (int k = 0; k < azimuths; ++k) {
      const Line& l = lines[i * static_cast<std::size_t>(azimuths) + static_cast<std::size_t>(k)];
      const double t = l.top >= l.bottom ? l.top - l.bottom : 0.0;
      sum += t;
      lo = std::min(lo, t);
      hi = std::max(hi, t);
    }
    out.mean_um.push_back(sum / azimuths);
    out.min_um.push_back(lo);
    out.max_um.push_back(hi);
  }
  return out;
}

double thickness_rms_um(const ThicknessProfile& profile, const DiscocyteProfile& reference, double r_max_um) {
  double s = 0;
  int m = 0;
  for (std::size_t i = 0; i < profile.r_um.size(); ++i) {
    if (profile.r_um[i] > r_max_um) continue;
    const double e = profile.mean_um[i] - 2.0 * reference.half_thickness(profile.r_um[i]);
    s += e * e;
    ++m;
  }
  return m > 0 ? std::sqrt(s / m) : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace erythro
