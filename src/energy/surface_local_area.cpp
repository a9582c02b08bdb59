#include <algorithm>
#include <cmath>
#include <numeric>

#include "erythro/core/error.hpp"
#include "element_batch.hpp"
#include "element_hessian.hpp"
#include "triangle_area_kernel.hpp"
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
  plan_ = detail::BatchPlan::build<3>(topo_->num_triangles(), topo_->num_vertices(),
                                     [&](int t) { return topo_->triangles()[static_cast<std::size_t>(t)]; });
}

namespace {

// The triangle kernel on every element of a batch (coeff k, A0).
template <bool WithGrad>
[[gnu::always_inline]] inline void triangle_batch(detail::ElementBatch<3>& b) {
  using P = detail::P3<double>;
  std::array<P, 3> g;
  for (int j = 0; j < b.count; ++j) {
    const P p0{b.in[0][j], b.in[1][j], b.in[2][j]}, p1{b.in[3][j], b.in[4][j], b.in[5][j]}, p2{b.in[6][j], b.in[7][j], b.in[8][j]};
    b.energy[0][j] = detail::triangle_area_energy<double>(p0, p1, p2, b.coeff[0][j], b.coeff[1][j], WithGrad ? &g : nullptr);
    if constexpr (WithGrad) b.put_gradient(j, g, b.coeff[0][j] != 0.0);
  }
}
ERYTHRO_ISA_CLONES void triangle_batch_value(detail::ElementBatch<3>& b) { triangle_batch<false>(b); }
ERYTHRO_ISA_CLONES void triangle_batch_gradient(detail::ElementBatch<3>& b) { triangle_batch<true>(b); }

}  // namespace

double SurfaceLocalArea::evaluate(std::span<const double> x, std::span<double> grad) const {
  const bool with_grad = !grad.empty();
  return schedule_.sum([&](int begin, int end) {
    detail::ElementBatch<3> b;
    double e = 0.0;
    b.run(plan_, x, begin, end, [&](std::size_t t) { return std::array<double, 2>{k_[t], a0_[t]}; }, [&](int k) {
      with_grad ? triangle_batch_gradient(b) : triangle_batch_value(b);
      if (with_grad) b.scatter_gradient(plan_, k, grad);
      e = b.add_energy(0, e, 0);  // k = 0: switched off
    });
    return e;
  });
}

bool SurfaceLocalArea::add_hessian(std::span<const double> x, BlockHessian& h) const {
  using D = detail::Dual<9>;
  const auto& tris = topo_->triangles();
  std::array<detail::P3<D>, 3> g;
  for (std::size_t t = 0; t < tris.size(); ++t) {
    if (k_[t] == 0.0) continue;
    const auto [i0, i1, i2] = tris[t];
    detail::triangle_area_energy<D>(detail::seed_p3<9>(&x[3 * static_cast<std::size_t>(i0)], 0),
                            detail::seed_p3<9>(&x[3 * static_cast<std::size_t>(i1)], 1),
                            detail::seed_p3<9>(&x[3 * static_cast<std::size_t>(i2)], 2), k_[t], a0_[t], &g);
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
