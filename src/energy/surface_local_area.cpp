#include <algorithm>
#include <cmath>
#include <numeric>

#include "erythro/core/error.hpp"
#include "element_hessian.hpp"
#include "erythro/energy/surface_terms.hpp"
#include "vec3.hpp"

namespace erythro {
using detail::V3;

SurfaceLocalArea::SurfaceLocalArea(std::shared_ptr<const SurfaceTopology> topo, std::vector<double> k, std::vector<double> a0)
    : topo_(std::move(topo)), k_(std::move(k)), a0_(std::move(a0)) {
  if (static_cast<int>(k_.size()) != topo_->num_triangles() || a0_.size() != k_.size())
    throw Error("SurfaceLocalArea: k and A0 need one entry per triangle");
  schedule_ = detail::ElementSchedule::build<3>(topo_->num_triangles(), topo_->num_vertices(),
                                                [&](int t) { return topo_->triangles()[static_cast<std::size_t>(t)]; });
}

namespace {

// One triangle's E = k/2 (A - A0)^2 and its gradient (g[m] = dE/dp_m), for any scalar type.
template <class T>
[[gnu::always_inline]] inline T triangle_area_energy(const detail::Vec3<T>& p0, const detail::Vec3<T>& p1, const detail::Vec3<T>& p2, double k,
                       double a0, std::array<detail::Vec3<T>, 3>* g) {
  using std::sqrt;
  const detail::Vec3<T> n = (p1 - p0).cross(p2 - p0);
  const T twice_area = sqrt(n.squaredNorm());
  const T da = 0.5 * twice_area - a0;
  if (g) {
    // dA/dx_i = 1/2 nhat x (edge opposite i, counter-clockwise).
    const detail::Vec3<T> c = ((0.5 * k) * da / twice_area) * n;
    (*g)[0] = c.cross(p2 - p1);
    (*g)[1] = c.cross(p0 - p2);
    (*g)[2] = c.cross(p1 - p0);
  }
  return (0.5 * k) * da * da;
}

}  // namespace

double SurfaceLocalArea::evaluate(std::span<const double> x, std::span<double> grad) const {
  const auto& tris = topo_->triangles();
  const bool with_grad = !grad.empty();
  return schedule_.sum([&](int begin, int end) {
    double e = 0.0;
    std::array<V3, 3> g;
    for (std::size_t t = static_cast<std::size_t>(begin); t < static_cast<std::size_t>(end); ++t) {
      if (k_[t] == 0.0) continue;  // switched off (e.g. frozen: all its particles fixed)
      const auto [i0, i1, i2] = tris[t];
      e += triangle_area_energy<double>(detail::load3(x, i0), detail::load3(x, i1), detail::load3(x, i2), k_[t], a0_[t],
                                        with_grad ? &g : nullptr);
      if (with_grad) {
        detail::add3(grad, i0, g[0]);
        detail::add3(grad, i1, g[1]);
        detail::add3(grad, i2, g[2]);
      }
    }
    return e;
  });
}

bool SurfaceLocalArea::add_hessian(std::span<const double> x, BlockHessian& h) const {
  using D = detail::Dual<9>;
  const auto& tris = topo_->triangles();
  std::array<detail::Vec3<D>, 3> g;
  for (std::size_t t = 0; t < tris.size(); ++t) {
    if (k_[t] == 0.0) continue;
    const auto [i0, i1, i2] = tris[t];
    triangle_area_energy<D>(detail::seed_point<9, 3>(&x[3 * static_cast<std::size_t>(i0)], 0),
                            detail::seed_point<9, 3>(&x[3 * static_cast<std::size_t>(i1)], 1),
                            detail::seed_point<9, 3>(&x[3 * static_cast<std::size_t>(i2)], 2), k_[t], a0_[t], &g);
    detail::add_element_hessian<9, 3, 3>({i0, i1, i2}, g, h);
  }
  return true;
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
