#pragma once
#include <array>
#include <cstddef>
#include <vector>

#include <Eigen/Core>

namespace erythro {

// Geometry helpers of the shape analysis (shape_metrics.hpp). A "closed polyline" is a vector
// of 2D points (x, z) joined in order, the last point joined to the first (no repeated point).

// Closed loops where the plane y = 0 cuts a closed triangle surface. `vertices` are (x, y, z),
// `triangles` index them. A vertex with |y| < plane_eps is treated as lying at y = +plane_eps,
// so a vertex exactly on the plane never produces a degenerate or branching cut. Each crossing
// point lies on a mesh edge (linear interpolation), and segments are chained through the
// shared edges, so the chaining is exact (no coordinate matching). Every loop is returned
// counter-clockwise in (x, z), starting at its point of largest x; loops are sorted by length,
// longest first. Throws MeshError when an edge is not shared by exactly two triangles.
std::vector<std::vector<Eigen::Vector2d>> section_at_y0(const std::vector<Eigen::Vector3d>& vertices,
                                                        const std::vector<std::array<int, 3>>& triangles,
                                                        double plane_eps);

// The vertical line x = const against a closed polyline: the top-most and bottom-most points
// where it meets the polyline (segments, including vertices and vertical segments on the
// line). hit is false when the line misses the polyline. For a cup-like section the line may
// meet it more than twice; only the extremes count.
struct VerticalChord {
  bool hit = false;
  double top = 0, bottom = 0;
  double length() const { return hit ? top - bottom : 0.0; }
  double mid() const { return 0.5 * (top + bottom); }
};
// One chord per entry of xs (in the order of xs). O(n log n + total crossings).
std::vector<VerticalChord> vertical_chords(const std::vector<Eigen::Vector2d>& closed,
                                           const std::vector<double>& xs);

double closed_polyline_length(const std::vector<Eigen::Vector2d>& closed);
// Shoelace area: positive when counter-clockwise.
double signed_area(const std::vector<Eigen::Vector2d>& closed);
// Distance from p to the nearest point of the closed polyline (its segments, not its vertices).
double distance_to_closed_polyline(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& closed);

// The same distance, for many queries: segments bucketed in a uniform grid, searched ring by
// ring outwards from the query's cell until no unexamined cell can hold a closer segment.
// Exact (same result as distance_to_closed_polyline up to round-off).
class ClosedPolylineDistance {
 public:
  explicit ClosedPolylineDistance(const std::vector<Eigen::Vector2d>& closed);
  double operator()(const Eigen::Vector2d& p) const;

 private:
  double segment_distance2(std::size_t s, double px, double py) const;
  std::vector<double> ax_, ay_, bx_, by_;  // segment s: (ax, ay) -> (bx, by)
  double x0_ = 0, y0_ = 0, cell_ = 1;
  long nx_ = 1, ny_ = 1;
  std::vector<std::size_t> cell_start_, cell_items_;  // CSR: cell -> segment indices
};

}  // namespace erythro
