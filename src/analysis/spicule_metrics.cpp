#include "erythro/analysis/spicule_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <queue>
#include <string>
#include <utility>

#include <Eigen/Dense>
#include <fmt/format.h>

#include "erythro/analysis/particle_measure.hpp"
#include "erythro/core/error.hpp"
#include "membrane_check.hpp"

namespace erythro {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

constexpr double kInf = std::numeric_limits<double>::infinity();

void validate_membrane(const Membrane& m) { analysis_detail::check_membrane(m, "spicule metrics"); }

// 3D: enclosed volume (um^3, divergence theorem) and total area (um^2); 2D: enclosed polygon area
// (um^2, shoelace) and ring length (um).
struct Enclosure {
  double content = 0, boundary = 0;
};

Enclosure enclosure(const Membrane& m) {
  Enclosure e;
  if (m.dim == 3) {
    for (const auto& t : m.surface->triangles()) {
      const Vector3d a = m.positions.segment<3>(3 * static_cast<Eigen::Index>(t[0]));
      const Vector3d b = m.positions.segment<3>(3 * static_cast<Eigen::Index>(t[1]));
      const Vector3d c = m.positions.segment<3>(3 * static_cast<Eigen::Index>(t[2]));
      e.content += a.dot(b.cross(c)) / 6.0;
      e.boundary += 0.5 * (b - a).cross(c - a).norm();
    }
    return e;
  }
  const int n = m.num_particles();
  for (int i = 0; i < n; ++i) {
    const Vector2d a = m.positions.segment<2>(2 * static_cast<Eigen::Index>(i));
    const Vector2d b = m.positions.segment<2>(2 * static_cast<Eigen::Index>((i + 1) % n));
    e.content += 0.5 * (a.x() * b.y() - a.y() * b.x());
    e.boundary += (b - a).norm();
  }
  return e;
}

// Validates the membrane (see the header) and returns its enclosure; the curvature signs need an
// outward-oriented surface (counter-clockwise ring), so a non-positive enclosed volume (area) is
// refused.
Enclosure checked_enclosure(const Membrane& m) {
  validate_membrane(m);
  const Enclosure e = enclosure(m);
  if (!(e.boundary > 0)) throw MeshError("spicule metrics: the membrane has zero area (length)");
  if (!(e.content > 0) && m.dim == 3)
    throw MeshError(fmt::format("spicule metrics: enclosed volume {} um^3 is not positive; the surface must be "
                                "closed and its triangles outward-oriented", e.content));
  if (!(e.content > 0))
    throw MeshError(fmt::format("spicule metrics: ring encloses signed area {} um^2; it must be a simple "
                                "counter-clockwise ring", e.content));
  return e;
}

void require_positive(const char* field, double value) {
  if (!std::isfinite(value) || value <= 0.0)
    throw InputError(field, fmt::format("{}", value), "a finite length > 0 (um)");
}

Vector3d p3(const Membrane& m, int i) { return m.positions.segment<3>(3 * static_cast<Eigen::Index>(i)); }
Vector2d p2(const Membrane& m, int i) { return m.positions.segment<2>(2 * static_cast<Eigen::Index>(i)); }

// Per-vertex share of the integrated curvature and of the measure (area or arc length) it is
// spread over: curvature = integrated / measure (see the header).
struct DiscreteCurvature {
  std::vector<double> integrated;  // 3D: (1/4) sum_e l_e beta_e (um); 2D: phi_i (rad)
  std::vector<double> measure;     // 3D: A_v (um^2); 2D: (l_{i-1} + l_i) / 2 (um)
  std::vector<double> value() const {
    std::vector<double> c(integrated.size());
    for (std::size_t i = 0; i < c.size(); ++i) c[i] = integrated[i] / measure[i];
    return c;
  }
};

std::vector<double> measure_of(const Membrane& m) {
  Eigen::VectorXd a;
  particle_measure(m, m.positions, a);
  return {a.data(), a.data() + a.size()};
}

DiscreteCurvature discrete_curvature_3d(const Membrane& m) {
  const SurfaceTopology& topo = *m.surface;
  DiscreteCurvature d{std::vector<double>(static_cast<std::size_t>(m.num_particles()), 0.0), {}};
  for (const Hinge& h : topo.hinges()) {
    const Vector3d x0 = p3(m, h.v0), x1 = p3(m, h.v1), xa = p3(m, h.a), xb = p3(m, h.b);
    const Vector3d e = x1 - x0;
    const double le = e.norm();
    // Outward normals of t0 = (v0, v1, a) and t1 = (v1, v0, b); (n0 x n1).e > 0 where convex.
    const Vector3d n0 = e.cross(xa - x0), n1 = (-e).cross(xb - x1);
    const double beta = std::atan2(n0.cross(n1).dot(e) / le, n0.dot(n1));
    d.integrated[static_cast<std::size_t>(h.v0)] += 0.25 * le * beta;
    d.integrated[static_cast<std::size_t>(h.v1)] += 0.25 * le * beta;
  }
  d.measure = measure_of(m);
  return d;
}

DiscreteCurvature discrete_curvature_2d(const Membrane& m) {
  const int n = m.num_particles();
  DiscreteCurvature d{std::vector<double>(static_cast<std::size_t>(n)), {}};
  for (int i = 0; i < n; ++i) {
    const Vector2d prev = p2(m, (i + n - 1) % n), here = p2(m, i), next = p2(m, (i + 1) % n);
    const Vector2d d0 = here - prev, d1 = next - here;
    const double cross = d0.x() * d1.y() - d0.y() * d1.x();
    d.integrated[static_cast<std::size_t>(i)] = std::atan2(cross, d0.dot(d1));
  }
  d.measure = measure_of(m);
  return d;
}

// ---- 3D helpers: edge graph distances and hop rings ----

// Dijkstra along mesh edges from `source`, visiting vertices with distance <= radius.
// dist must be all +inf on entry; the visited vertices (in order of settling) are returned and
// their entries of dist left set: the caller resets them.
std::vector<int> dijkstra_ball(const Membrane& m, int source, double radius, std::vector<double>& dist) {
  const SurfaceTopology& topo = *m.surface;
  const auto& off = topo.neighbor_offset();
  const auto& nbr = topo.neighbor_index();
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  std::vector<int> settled;
  dist[static_cast<std::size_t>(source)] = 0.0;
  queue.push({0.0, source});
  while (!queue.empty()) {
    const auto [du, u] = queue.top();
    queue.pop();
    if (du > dist[static_cast<std::size_t>(u)]) continue;  // stale entry
    settled.push_back(u);
    const Vector3d xu = p3(m, u);
    for (int k = off[static_cast<std::size_t>(u)]; k < off[static_cast<std::size_t>(u) + 1]; ++k) {
      const int w = nbr[static_cast<std::size_t>(k)];
      const double dw = du + (p3(m, w) - xu).norm();
      if (dw <= radius && dw < dist[static_cast<std::size_t>(w)]) {
        dist[static_cast<std::size_t>(w)] = dw;
        queue.push({dw, w});
      }
    }
  }
  return settled;
}

void reset(std::vector<double>& dist, const std::vector<int>& touched) {
  for (int v : touched) dist[static_cast<std::size_t>(v)] = kInf;
}

// True when c[t] beats every other vertex u in `ball`: c[t] > c[u], or equal and t < u.
bool is_maximum(int t, const std::vector<int>& ball, const std::vector<double>& c) {
  const double ct = c[static_cast<std::size_t>(t)];
  for (int u : ball) {
    if (u == t) continue;
    const double cu = c[static_cast<std::size_t>(u)];
    if (cu > ct || (cu == ct && u < t)) return false;
  }
  return true;
}

Spicule measure_tip_3d(const Membrane& m, int tip, const DiscreteCurvature& dc, const std::vector<double>& curv,
                       const std::vector<Vector3d>& area_normal, double neck_search_um,
                       std::vector<double>& dist, std::vector<int>& hop) {
  const SurfaceTopology& topo = *m.surface;
  const auto& off = topo.neighbor_offset();
  const auto& nbr = topo.neighbor_index();
  auto neighbours = [&](int v, auto&& f) {
    for (int k = off[static_cast<std::size_t>(v)]; k < off[static_cast<std::size_t>(v) + 1]; ++k)
      f(nbr[static_cast<std::size_t>(k)]);
  };
  Spicule s;
  s.tip = tip;
  s.tip_position_um = p3(m, tip);
  const Vector3d x_tip = s.tip_position_um;

  // Tip radius: integrated curvature over the tip and its one-ring, over their area.
  double integ = dc.integrated[static_cast<std::size_t>(tip)], meas = dc.measure[static_cast<std::size_t>(tip)];
  neighbours(tip, [&](int w) {
    integ += dc.integrated[static_cast<std::size_t>(w)];
    meas += dc.measure[static_cast<std::size_t>(w)];
  });
  s.tip_radius_um = integ > 0 ? meas / integ : kInf;

  // Distances from the tip (unbounded), then hop rings k = 1, 2, ... up to K.
  const std::vector<int> touched = dijkstra_ball(m, tip, kInf, dist);
  const Vector3d n_tip = area_normal[static_cast<std::size_t>(tip)].normalized();
  std::vector<int> ring{tip}, next, visited{tip};
  hop[static_cast<std::size_t>(tip)] = 0;
  double best_h = kInf;
  Vector3d best_centre = x_tip;
  for (int k = 1;; ++k) {
    next.clear();
    for (int v : ring)
      neighbours(v, [&](int w) {
        if (hop[static_cast<std::size_t>(w)] < 0) {
          hop[static_cast<std::size_t>(w)] = k;
          next.push_back(w);
          visited.push_back(w);
        }
      });
    if (next.empty()) break;
    ring.swap(next);
    double sum_ha = 0, sum_a = 0, sum_d = 0;
    Vector3d centre = Vector3d::Zero();
    for (int v : ring) {
      sum_ha += curv[static_cast<std::size_t>(v)] * dc.measure[static_cast<std::size_t>(v)];
      sum_a += dc.measure[static_cast<std::size_t>(v)];
      sum_d += dist[static_cast<std::size_t>(v)];
      centre += p3(m, v);
    }
    const auto count = static_cast<double>(ring.size());
    const double ring_h = sum_ha / sum_a;
    if (ring_h < best_h) {
      best_h = ring_h;
      best_centre = centre / count;
    }
    if (sum_d / count >= neck_search_um) break;
  }
  for (int v : visited) hop[static_cast<std::size_t>(v)] = -1;
  reset(dist, touched);
  s.height_um = (x_tip - best_centre).dot(n_tip);
  return s;
}

std::vector<Spicule> find_spicules_3d(const Membrane& m, const SpiculeDetectionOptions& opt) {
  const DiscreteCurvature dc = discrete_curvature_3d(m);
  const std::vector<double> curv = dc.value();
  const int n = m.num_particles();
  std::vector<Vector3d> area_normal(static_cast<std::size_t>(n), Vector3d::Zero());
  for (const auto& t : m.surface->triangles()) {
    const Vector3d c = (p3(m, t[1]) - p3(m, t[0])).cross(p3(m, t[2]) - p3(m, t[0]));
    for (int v : t) area_normal[static_cast<std::size_t>(v)] += c;
  }
  std::vector<double> dist(static_cast<std::size_t>(n), kInf);
  std::vector<int> hop(static_cast<std::size_t>(n), -1);
  std::vector<Spicule> out;
  for (int v = 0; v < n; ++v) {
    const double c = curv[static_cast<std::size_t>(v)];
    if (!(c > 0) || !(1.0 / c < opt.max_tip_radius_um)) continue;
    const std::vector<int> ball = dijkstra_ball(m, v, opt.separation_um, dist);
    const bool tip = is_maximum(v, ball, curv);
    reset(dist, ball);
    if (tip) out.push_back(measure_tip_3d(m, v, dc, curv, area_normal, opt.neck_search_um, dist, hop));
  }
  return out;
}

// ---- 2D ----

std::vector<Spicule> find_spicules_2d(const Membrane& m, const SpiculeDetectionOptions& opt) {
  const DiscreteCurvature dc = discrete_curvature_2d(m);
  const std::vector<double> curv = dc.value();
  const int n = m.num_particles();
  auto wrap = [n](int i) { return ((i % n) + n) % n; };
  auto c_at = [&](int i) { return curv[static_cast<std::size_t>(wrap(i))]; };
  auto link = [&](int i) { return (p2(m, wrap(i + 1)) - p2(m, wrap(i))).norm(); };  // l_i
  std::vector<Spicule> out;
  for (int t = 0; t < n; ++t) {
    const double c = curv[static_cast<std::size_t>(t)];
    if (!(c > 0) || !(1.0 / c < opt.max_tip_radius_um)) continue;
    // Neighbourhood: particles within arc length separation_um either way round.
    std::vector<int> ball{t};
    for (int dir : {+1, -1}) {
      double arc = 0;
      for (int j = 1; j < n; ++j) {
        arc += dir > 0 ? link(t + j - 1) : link(t - j);
        if (arc > opt.separation_um) break;
        ball.push_back(wrap(t + dir * j));
      }
    }
    if (!is_maximum(t, ball, curv)) continue;

    Spicule s;
    s.tip = t;
    const Vector2d x_tip = p2(m, t);
    s.tip_position_um = Vector3d(x_tip.x(), x_tip.y(), 0.0);
    double turn = 0, arc = 0;
    for (int j = -1; j <= 1; ++j) {
      turn += dc.integrated[static_cast<std::size_t>(wrap(t + j))];
      arc += dc.measure[static_cast<std::size_t>(wrap(t + j))];
    }
    s.tip_radius_um = turn > 0 ? arc / turn : kInf;

    // Neck on each side: smallest curvature within K_side steps (ties: nearer the tip).
    const int max_steps = std::max(1, n / 2 - 1);
    int neck[2] = {t, t};
    for (int side = 0; side < 2; ++side) {
      const int dir = side == 0 ? -1 : +1;
      double best = kInf, walked = 0;
      for (int j = 1; j <= max_steps; ++j) {
        walked += dir > 0 ? link(t + j - 1) : link(t - j);
        const int i = wrap(t + dir * j);
        if (c_at(i) < best) {
          best = c_at(i);
          neck[side] = i;
        }
        if (walked >= opt.neck_search_um) break;
      }
    }
    const Vector2d a = p2(m, neck[0]), b = p2(m, neck[1]);
    const Vector2d d = b - a;
    const double len = d.norm();
    // Outward normal of the line a -> b: d rotated by -90 deg.
    s.height_um = len > 0 ? (x_tip - a).dot(Vector2d(d.y(), -d.x())) / len : (x_tip - a).norm();
    out.push_back(s);
  }
  return out;
}

void mean_sd(const std::vector<Spicule>& s, double Spicule::*field, double& mean, double& sd) {
  mean = sd = 0;
  if (s.empty()) return;
  for (const auto& x : s) mean += x.*field;
  mean /= static_cast<double>(s.size());
  for (const auto& x : s) sd += (x.*field - mean) * (x.*field - mean);
  sd = std::sqrt(sd / static_cast<double>(s.size()));
}

}  // namespace

void SpiculeDetectionOptions::validate() const {
  require_positive("max_tip_radius_um", max_tip_radius_um);
  require_positive("separation_um", separation_um);
  require_positive("neck_search_um", neck_search_um);
}

std::vector<double> vertex_mean_curvature(const Membrane& membrane) {
  checked_enclosure(membrane);
  return (membrane.dim == 3 ? discrete_curvature_3d(membrane) : discrete_curvature_2d(membrane)).value();
}

SpiculeMetrics measure_spicules(const Membrane& membrane, const SpiculeDetectionOptions& options) {
  const Enclosure enc = checked_enclosure(membrane);
  options.validate();
  SpiculeMetrics out;
  out.dim = membrane.dim;
  out.spicules = membrane.dim == 3 ? find_spicules_3d(membrane, options) : find_spicules_2d(membrane, options);
  mean_sd(out.spicules, &Spicule::tip_radius_um, out.tip_radius_mean_um, out.tip_radius_sd_um);
  mean_sd(out.spicules, &Spicule::height_um, out.height_mean_um, out.height_sd_um);
  out.sphericity = membrane.dim == 3
                       ? std::cbrt(36.0 * std::numbers::pi) * std::pow(enc.content, 2.0 / 3.0) / enc.boundary
                       : 4.0 * std::numbers::pi * enc.content / (enc.boundary * enc.boundary);
  return out;
}

}  // namespace erythro
