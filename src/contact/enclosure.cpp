#include "erythro/contact/enclosure.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace erythro {

double winding_number(const Membrane& m, const double* p) {
  const int n = m.num_particles();
  if (m.dim == 2) {
    double total = 0;
    for (int i = 0; i < n; ++i) {
      const int j = (i + 1) % n;
      const double ax = m.positions[2 * i] - p[0], ay = m.positions[2 * i + 1] - p[1];
      const double bx = m.positions[2 * j] - p[0], by = m.positions[2 * j + 1] - p[1];
      total += std::atan2(ax * by - ay * bx, ax * bx + ay * by);
    }
    return total / (2 * std::numbers::pi);
  }
  const Eigen::Vector3d q(p[0], p[1], p[2]);
  double total = 0;
  for (const auto& t : m.surface->triangles()) {
    const Eigen::Vector3d a = m.positions.segment<3>(3 * t[0]) - q;
    const Eigen::Vector3d b = m.positions.segment<3>(3 * t[1]) - q;
    const Eigen::Vector3d c = m.positions.segment<3>(3 * t[2]) - q;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double num = a.dot(b.cross(c));
    const double den = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
    total += 2 * std::atan2(num, den);
  }
  return total / (4 * std::numbers::pi);
}

namespace {

// Closest point of triangle abc to p (Ericson, Real-Time Collision Detection, 5.1.5).
Eigen::Vector3d closest_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                    const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

}  // namespace

double distance_to_membrane(const Membrane& m, const double* p) {
  const int n = m.num_particles();
  double best = std::numeric_limits<double>::infinity();
  if (m.dim == 2) {
    const Eigen::Vector2d q(p[0], p[1]);
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector2d a = m.positions.segment<2>(2 * i), b = m.positions.segment<2>(2 * ((i + 1) % n));
      const Eigen::Vector2d ab = b - a;
      const double t = std::clamp(ab.squaredNorm() > 0 ? (q - a).dot(ab) / ab.squaredNorm() : 0.0, 0.0, 1.0);
      best = std::min(best, (a + t * ab - q).norm());
    }
    return best;
  }
  const Eigen::Vector3d q(p[0], p[1], p[2]);
  for (const auto& t : m.surface->triangles()) {
    const Eigen::Vector3d c = closest_on_triangle(q, m.positions.segment<3>(3 * t[0]), m.positions.segment<3>(3 * t[1]),
                                                  m.positions.segment<3>(3 * t[2]));
    best = std::min(best, (c - q).norm());
  }
  return best;
}

double depth_inside(const Membrane& m, const double* p) { return point_inside(m, p) ? distance_to_membrane(m, p) : 0.0; }

}  // namespace erythro
