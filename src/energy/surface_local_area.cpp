#include <algorithm>
#include <cmath>
#include <numeric>

#include "erythro/core/error.hpp"
#include "erythro/energy/surface_terms.hpp"
#include "vec3.hpp"

namespace erythro {
using detail::V3;

SurfaceLocalArea::SurfaceLocalArea(std::shared_ptr<const SurfaceTopology> topo, std::vector<double> k, std::vector<double> a0)
    : topo_(std::move(topo)), k_(std::move(k)), a0_(std::move(a0)) {
  if (static_cast<int>(k_.size()) != topo_->num_triangles() || a0_.size() != k_.size())
    throw Error("SurfaceLocalArea: k and A0 need one entry per triangle");
}

double SurfaceLocalArea::evaluate(std::span<const double> x, std::span<double> grad) const {
  const auto& tris = topo_->triangles();
  double e = 0.0;
  for (std::size_t t = 0; t < tris.size(); ++t) {
    if (k_[t] == 0.0) continue;  // switched off (e.g. frozen: all its particles fixed)
    const auto [i0, i1, i2] = tris[t];
    const V3 p0 = detail::load3(x, i0), p1 = detail::load3(x, i1), p2 = detail::load3(x, i2);
    const V3 n = (p1 - p0).cross(p2 - p0);
    const double twice_area = n.norm();
    const double da = 0.5 * twice_area - a0_[t];
    e += 0.5 * k_[t] * da * da;
    if (!grad.empty()) {
      // dA/dx_i = 1/2 nhat x (edge opposite i, counter-clockwise).
      const V3 c = (0.5 * k_[t] * da / twice_area) * n;
      detail::add3(grad, i0, c.cross(p2 - p1));
      detail::add3(grad, i1, c.cross(p0 - p2));
      detail::add3(grad, i2, c.cross(p1 - p0));
    }
  }
  return e;
}

double SurfaceLocalArea::characteristic_force() const {
  const double a0_mean = std::accumulate(a0_.begin(), a0_.end(), 0.0) / static_cast<double>(a0_.size());
  const double l0 = std::sqrt(4.0 * a0_mean / std::sqrt(3.0));  // equilateral edge of that area
  return *std::max_element(k_.begin(), k_.end()) * a0_mean * l0;
}

double SurfaceLocalArea::surface_area(std::span<const double> x, const SurfaceTopology& topo) {
  double a = 0;
  for (const auto& [i0, i1, i2] : topo.triangles()) {
    const V3 p0 = detail::load3(x, i0);
    a += 0.5 * (detail::load3(x, i1) - p0).cross(detail::load3(x, i2) - p0).norm();
  }
  return a;
}

}  // namespace erythro
