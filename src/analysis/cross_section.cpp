#include "erythro/analysis/cross_section.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <string>
#include <unordered_map>

#include "erythro/core/error.hpp"

namespace erythro {

std::vector<std::vector<Eigen::Vector2d>> section_at_y0(const std::vector<Eigen::Vector3d>& vertices,
                                                        const std::vector<std::array<int, 3>>& triangles,
                                                        double plane_eps) {
  const std::size_t nv = vertices.size();
  // Side of each vertex: |y| < eps counts as y = +eps (strictly positive side).
  std::vector<double> side(nv);
  for (std::size_t i = 0; i < nv; ++i) {
    const double y = vertices[i].y();
    side[i] = std::abs(y) < plane_eps ? plane_eps : y;
  }

  std::unordered_map<std::uint64_t, int> edge_point;  // crossed edge {lo, hi} -> point index
  std::vector<Eigen::Vector2d> pts;
  std::vector<std::array<int, 2>> adj;
  auto crossing = [&](int a, int b) -> int {
    const auto lo = static_cast<std::uint64_t>(std::min(a, b));
    const auto hi = static_cast<std::uint64_t>(std::max(a, b));
    const auto [it, inserted] = edge_point.try_emplace(lo * nv + hi, static_cast<int>(pts.size()));
    if (inserted) {
      // Interpolate from the lower index so the point does not depend on the triangle visited.
      const double t = side[lo] / (side[lo] - side[hi]);
      const Eigen::Vector3d p = vertices[lo] + t * (vertices[hi] - vertices[lo]);
      pts.emplace_back(p.x(), p.z());
      adj.push_back({-1, -1});
    }
    return it->second;
  };
  auto link = [&](int p, int q) {
    auto& slot = adj[static_cast<std::size_t>(p)];
    if (slot[0] < 0) {
      slot[0] = q;
    } else if (slot[1] < 0) {
      slot[1] = q;
    } else {
      throw MeshError("cross-section: a mesh edge is shared by more than two triangles");
    }
  };

  for (const auto& tri : triangles) {
    for (int v : tri)
      if (v < 0 || static_cast<std::size_t>(v) >= nv)
        throw MeshError("cross-section: triangle vertex index " + std::to_string(v) + " out of range");
    int found[2] = {-1, -1};
    int k = 0;
    for (int e = 0; e < 3; ++e) {
      const int a = tri[static_cast<std::size_t>(e)], b = tri[static_cast<std::size_t>((e + 1) % 3)];
      if ((side[static_cast<std::size_t>(a)] > 0) != (side[static_cast<std::size_t>(b)] > 0)) {
        if (k < 2) found[k] = crossing(a, b);
        ++k;
      }
    }
    if (k == 0) continue;
    // Two-valued sides: a triangle is crossed on exactly 0 or 2 edges.
    link(found[0], found[1]);
    link(found[1], found[0]);
  }
  for (const auto& slot : adj)
    if (slot[1] < 0) throw MeshError("cross-section: the surface is open (a cut edge has one triangle)");

  std::vector<std::vector<Eigen::Vector2d>> loops;
  std::vector<char> visited(pts.size(), 0);
  for (std::size_t start = 0; start < pts.size(); ++start) {
    if (visited[start]) continue;
    std::vector<Eigen::Vector2d> loop;
    int prev = -1;
    int cur = static_cast<int>(start);
    while (!visited[static_cast<std::size_t>(cur)]) {
      visited[static_cast<std::size_t>(cur)] = 1;
      loop.push_back(pts[static_cast<std::size_t>(cur)]);
      const auto& slot = adj[static_cast<std::size_t>(cur)];
      const int next = (slot[0] == prev) ? slot[1] : slot[0];
      prev = cur;
      cur = next;
    }
    // Drop consecutive near-duplicates (several cut edges meeting at a vertex on the plane).
    std::vector<Eigen::Vector2d> clean;
    for (const auto& p : loop)
      if (clean.empty() || (p - clean.back()).norm() > plane_eps) clean.push_back(p);
    while (clean.size() > 1 && (clean.front() - clean.back()).norm() <= plane_eps) clean.pop_back();
    if (signed_area(clean) < 0) std::reverse(clean.begin(), clean.end());
    const auto rightmost = std::max_element(clean.begin(), clean.end(),
                                            [](const auto& a, const auto& b) { return a.x() < b.x(); });
    std::rotate(clean.begin(), rightmost, clean.end());
    loops.push_back(std::move(clean));
  }
  std::stable_sort(loops.begin(), loops.end(), [](const auto& a, const auto& b) {
    return closed_polyline_length(a) > closed_polyline_length(b);
  });
  return loops;
}

std::vector<VerticalChord> vertical_chords(const std::vector<Eigen::Vector2d>& closed,
                                           const std::vector<double>& xs) {
  std::vector<VerticalChord> out(xs.size());
  std::vector<std::size_t> order(xs.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return xs[a] < xs[b]; });
  std::vector<double> sx(xs.size());
  for (std::size_t j = 0; j < order.size(); ++j) sx[j] = xs[order[j]];

  auto update = [&](std::size_t j, double z) {
    VerticalChord& c = out[order[j]];
    if (!c.hit) {
      c.hit = true;
      c.top = c.bottom = z;
    } else {
      c.top = std::max(c.top, z);
      c.bottom = std::min(c.bottom, z);
    }
  };
  const std::size_t n = closed.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = closed[i];
    const Eigen::Vector2d& b = closed[(i + 1) % n];
    const double lo = std::min(a.x(), b.x()), hi = std::max(a.x(), b.x());
    for (auto j = static_cast<std::size_t>(std::lower_bound(sx.begin(), sx.end(), lo) - sx.begin());
         j < sx.size() && sx[j] <= hi; ++j) {
      const double x = sx[j];
      if (a.x() == b.x()) {  // vertical segment on the line: both ends count
        update(j, a.y());
        update(j, b.y());
      } else if (x == a.x()) {
        update(j, a.y());
      } else if (x == b.x()) {
        update(j, b.y());
      } else {
        update(j, a.y() + (x - a.x()) / (b.x() - a.x()) * (b.y() - a.y()));
      }
    }
  }
  return out;
}

double closed_polyline_length(const std::vector<Eigen::Vector2d>& closed) {
  double len = 0;
  const std::size_t n = closed.size();
  for (std::size_t i = 0; i < n; ++i) len += (closed[(i + 1) % n] - closed[i]).norm();
  return len;
}

double signed_area(const std::vector<Eigen::Vector2d>& closed) {
  if (closed.size() < 3) return 0.0;
  const Eigen::Vector2d o = closed.front();  // relative coordinates for conditioning
  double twice = 0;
  const std::size_t n = closed.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d a = closed[i] - o, b = closed[(i + 1) % n] - o;
    twice += a.x() * b.y() - b.x() * a.y();
  }
  return 0.5 * twice;
}

double distance_to_closed_polyline(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& closed) {
  const std::size_t n = closed.size();
  if (n == 0) return std::numeric_limits<double>::infinity();
  double best2 = std::numeric_limits<double>::infinity();
  const double px = p.x(), py = p.y();
  for (std::size_t i = 0; i < n; ++i) {
    const double ax = closed[i].x(), ay = closed[i].y();
    const double bx = closed[(i + 1) % n].x(), by = closed[(i + 1) % n].y();
    const double dx = bx - ax, dy = by - ay;
    const double len2 = dx * dx + dy * dy;
    double t = len2 > 0 ? ((px - ax) * dx + (py - ay) * dy) / len2 : 0.0;
    t = std::clamp(t, 0.0, 1.0);
    const double ex = ax + t * dx - px, ey = ay + t * dy - py;
    best2 = std::min(best2, ex * ex + ey * ey);
  }
  return std::sqrt(best2);
}

ClosedPolylineDistance::ClosedPolylineDistance(const std::vector<Eigen::Vector2d>& closed) {
  const std::size_t n = closed.size();
  if (n == 0) return;
  double xmin = closed[0].x(), xmax = xmin, ymin = closed[0].y(), ymax = ymin, len = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = closed[i];
    const Eigen::Vector2d& b = closed[(i + 1) % n];
    ax_.push_back(a.x());
    ay_.push_back(a.y());
    bx_.push_back(b.x());
    by_.push_back(b.y());
    xmin = std::min(xmin, a.x());
    xmax = std::max(xmax, a.x());
    ymin = std::min(ymin, a.y());
    ymax = std::max(ymax, a.y());
    len += (b - a).norm();
  }
  // Cells of about four mean segment lengths, at most ~16 cells per segment in all.
  const double w = xmax - xmin, h = ymax - ymin;
  cell_ = std::max(4.0 * len / static_cast<double>(n), 1e-300);
  const double max_cells = 16.0 * static_cast<double>(n) + 1024.0;
  if ((w / cell_ + 1) * (h / cell_ + 1) > max_cells) cell_ = std::max(w, h) / std::sqrt(max_cells) * 1.5;
  if (!(cell_ > 0) || !std::isfinite(cell_)) cell_ = 1.0;
  x0_ = xmin;
  y0_ = ymin;
  nx_ = static_cast<long>(w / cell_) + 1;
  ny_ = static_cast<long>(h / cell_) + 1;
  auto cx = [&](double x) { return std::clamp(static_cast<long>((x - x0_) / cell_), 0L, nx_ - 1); };
  auto cy = [&](double y) { return std::clamp(static_cast<long>((y - y0_) / cell_), 0L, ny_ - 1); };
  const auto ncell = static_cast<std::size_t>(nx_ * ny_);
  std::vector<std::size_t> count(ncell + 1, 0);
  for (int pass = 0; pass < 2; ++pass) {
    for (std::size_t s = 0; s < n; ++s) {
      const long i0 = cx(std::min(ax_[s], bx_[s])), i1 = cx(std::max(ax_[s], bx_[s]));
      const long j0 = cy(std::min(ay_[s], by_[s])), j1 = cy(std::max(ay_[s], by_[s]));
      for (long j = j0; j <= j1; ++j)
        for (long i = i0; i <= i1; ++i) {
          const auto c = static_cast<std::size_t>(j * nx_ + i);
          if (pass == 0) {
            ++count[c + 1];
          } else {
            cell_items_[count[c]++] = s;
          }
        }
    }
    if (pass == 0) {
      for (std::size_t c = 0; c < ncell; ++c) count[c + 1] += count[c];
      cell_start_ = count;
      cell_items_.resize(count[ncell]);
    }
  }
}

double ClosedPolylineDistance::segment_distance2(std::size_t s, double px, double py) const {
  const double dx = bx_[s] - ax_[s], dy = by_[s] - ay_[s];
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((px - ax_[s]) * dx + (py - ay_[s]) * dy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  const double ex = ax_[s] + t * dx - px, ey = ay_[s] + t * dy - py;
  return ex * ex + ey * ey;
}

double ClosedPolylineDistance::operator()(const Eigen::Vector2d& p) const {
  if (ax_.empty()) return std::numeric_limits<double>::infinity();
  const double px = p.x(), py = p.y();
  const long ci = std::clamp(static_cast<long>(std::floor((px - x0_) / cell_)), 0L, nx_ - 1);
  const long cj = std::clamp(static_cast<long>(std::floor((py - y0_) / cell_)), 0L, ny_ - 1);
  double best2 = std::numeric_limits<double>::infinity();
  auto scan = [&](long i, long j) {
    if (i < 0 || j < 0 || i >= nx_ || j >= ny_) return;
    const auto c = static_cast<std::size_t>(j * nx_ + i);
    for (std::size_t k = cell_start_[c]; k < cell_start_[c + 1]; ++k)
      best2 = std::min(best2, segment_distance2(cell_items_[k], px, py));
  };
  const long kmax = std::max({ci, cj, nx_ - 1 - ci, ny_ - 1 - cj});
  for (long k = 0; k <= kmax; ++k) {
    if (k == 0) {
      scan(ci, cj);
    } else {
      for (long i = ci - k; i <= ci + k; ++i) {
        scan(i, cj - k);
        scan(i, cj + k);
      }
      for (long j = cj - k + 1; j <= cj + k - 1; ++j) {
        scan(ci - k, j);
        scan(ci + k, j);
      }
    }
    // Cells beyond ring k are at least k cells away from p (p clamped into the grid only
    // moves further from them).
    const double reach = static_cast<double>(k) * cell_;
    if (best2 <= reach * reach) break;
  }
  return std::sqrt(best2);
}

}  // namespace erythro
