#pragma once
// Small fixed-size helpers for the 3D energy kernels (header-private to src/energy).
#include <span>

#include <Eigen/Dense>

namespace erythro::detail {

using V3 = Eigen::Vector3d;

inline V3 load3(std::span<const double> x, int i) { return V3(x[3 * i], x[3 * i + 1], x[3 * i + 2]); }
inline void add3(std::span<double> g, int i, const V3& v) {
  g[3 * i] += v.x();
  g[3 * i + 1] += v.y();
  g[3 * i + 2] += v.z();
}

}  // namespace erythro::detail
