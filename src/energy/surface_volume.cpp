#include <algorithm>

#include "erythro/energy/block_hessian.hpp"
#include "erythro/energy/surface_terms.hpp"
#include "point3.hpp"
#include "vec3.hpp"

namespace erythro {
using detail::V3;

SurfaceVolume::SurfaceVolume(std::shared_ptr<const SurfaceTopology> topo, double k_v, double v_ref_um3, double /*l0_mean_um*/)
    : topo_(std::move(topo)), k_(k_v), v_ref_(v_ref_um3) {
  schedule_ = detail::ElementSchedule::build<3>(topo_->num_triangles(), topo_->num_vertices(),
                                                [&](int t) { return topo_->triangles()[static_cast<std::size_t>(t)]; });
}

double SurfaceVolume::enclosed_volume(std::span<const double> x, const SurfaceTopology& topo) {
  double v = 0.0;
  for (const auto& [i0, i1, i2] : topo.triangles())
    v += detail::load_p3(x, i0).dot(detail::load_p3(x, i1).cross(detail::load_p3(x, i2)));
  return v / 6.0;
}

double SurfaceVolume::volume(std::span<const double> x) const {
  const auto& tris = topo_->triangles();
  return schedule_.sum_read_only([&](int begin, int end) {
    double sum = 0.0;
    for (std::size_t t = static_cast<std::size_t>(begin); t < static_cast<std::size_t>(end); ++t) {
      const auto& [i0, i1, i2] = tris[t];
      sum += detail::load_p3(x, i0).dot(detail::load_p3(x, i1).cross(detail::load_p3(x, i2)));
    }
    return sum;
  }) / 6.0;
}

double SurfaceVolume::evaluate(std::span<const double> x, std::span<double> grad) const {
  const auto& tris = topo_->triangles();
  // Two passes: the volume (as enclosed_volume, in the schedule's order), then dE/dV dV.
  const double v = volume(x);
  const double rel = (v - v_ref_) / v_ref_;
  if (!grad.empty()) {
    const double c = k_ * rel / v_ref_ / 6.0;  // dE/dV times the 1/6 of dV
    schedule_.sum([&](int begin, int end) {
      for (std::size_t t = static_cast<std::size_t>(begin); t < static_cast<std::size_t>(end); ++t) {
        const auto& [i0, i1, i2] = tris[t];
        const V3 p0 = detail::load3(x, i0), p1 = detail::load3(x, i1), p2 = detail::load3(x, i2);
        detail::add3(grad, i0, c * p1.cross(p2));
        detail::add3(grad, i1, c * p2.cross(p0));
        detail::add3(grad, i2, c * p0.cross(p1));
      }
      return 0.0;
    });
  }
  return 0.5 * k_ * rel * rel;
}

// The sparse part (dE/dV) d2V: with 6 V = sum p0.(p1 x p2), d2(6V)/dp0 dp1 = -[p2]x and
// d2(6V)/dp0 dp2 = [p1]x ([a]x b = a x b), cyclic in (0, 1, 2); no diagonal blocks.
bool SurfaceVolume::add_hessian(std::span<const double> x, BlockHessian& h) const {
  const double v = enclosed_volume(x, *topo_);
  const double s = k_ * (v - v_ref_) / v_ref_ / v_ref_ / 6.0;
  if (s == 0.0) return true;
  auto skew = [](const V3& a) {
    Eigen::Matrix<double, 3, 3, Eigen::RowMajor> m;
    m << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
    return m;
  };
  for (const auto& [i0, i1, i2] : topo_->triangles()) {
    const V3 p0 = detail::load3(x, i0), p1 = detail::load3(x, i1), p2 = detail::load3(x, i2);
    // Blocks (0,1), (1,2), (2,0) and their transposes.
    const Eigen::Matrix<double, 3, 3, Eigen::RowMajor> b01 = -skew(p2), b12 = -skew(p0), b20 = -skew(p1);
    h.add_symmetric(i0, i1, b01.data(), s);
    h.add_symmetric(i1, i2, b12.data(), s);
    h.add_symmetric(i2, i0, b20.data(), s);
  }
  return true;
}

double SurfaceVolume::rank_one_hessian(std::span<const double> x, std::span<double> v) const {
  std::fill(v.begin(), v.end(), 0.0);
  for (const auto& [i0, i1, i2] : topo_->triangles()) {
    const V3 p0 = detail::load3(x, i0), p1 = detail::load3(x, i1), p2 = detail::load3(x, i2);
    detail::add3(v, i0, p1.cross(p2) / 6.0);
    detail::add3(v, i1, p2.cross(p0) / 6.0);
    detail::add3(v, i2, p0.cross(p1) / 6.0);
  }
  return k_ / (v_ref_ * v_ref_);
}

// A global penalty is meant to be stiff: its force at any sizeable deviation (k_V l0^2 / V_ref at
// 100%) is not a force the converged membrane carries, and letting it set the tolerance stopped
// FIRE on the uniformly shrunk sphere (a saddle). The local elastic terms set the force scale.
double SurfaceVolume::characteristic_force() const { return 0.0; }

}  // namespace erythro
