#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "dihedral.hpp"
#include "element_hessian.hpp"
#include "erythro/core/error.hpp"
#include "erythro/energy/area_difference_terms.hpp"

namespace erythro {
using detail::V3;

namespace {

// Adds s * dM_e/dx of hinge h to out (size 3N): M = (1/2) sum_e l_e beta_e, so per hinge
// dM_e = (1/2) (beta_e dl_e + l_e dbeta_e).
void add_hinge_mean_curvature_gradient(std::span<const double> x, const Hinge& h, double s, std::span<double> out) {
  const detail::HingeGeometry g = detail::hinge_geometry(x, h, true);
  const double sl = 0.5 * s * g.length, sb = 0.5 * s * g.beta;
  detail::add3(out, h.a, sl * g.ga);
  detail::add3(out, h.b, sl * g.gb);
  detail::add3(out, h.v0, sl * g.g0 - sb * g.e_hat);
  detail::add3(out, h.v1, sl * g.g1 + sb * g.e_hat);
}

// Adds s * dM/dx to out (size 3N), hinge by hinge in order.
void add_mean_curvature_gradient(std::span<const double> x, const SurfaceTopology& topo, double s,
                                 std::span<double> out) {
  for (const Hinge& h : topo.hinges()) add_hinge_mean_curvature_gradient(x, h, s, out);
}

}  // namespace

SurfaceAreaDifference::SurfaceAreaDifference(std::shared_ptr<const SurfaceTopology> topo, double k_r_pNum,
                                             double reduced_target, double reference_area_um2, double /*l0_mean_um*/)
    : topo_(std::move(topo)), k_(k_r_pNum), a0_(reference_area_um2), m0_(0.0) {
  if (!topo_) throw Error("SurfaceAreaDifference: no surface topology");
  if (!(k_ >= 0) || !std::isfinite(k_))
    throw InputError("k_r", fmt::format("{:g} pN*um", k_), "a finite bending modulus >= 0");
  if (!(a0_ > 0) || !std::isfinite(a0_))
    throw InputError("A0", fmt::format("{:g} um^2", a0_), "a positive, finite reference area");
  if (!std::isfinite(reduced_target))
    throw InputError("Delta a0", fmt::format("{:g}", reduced_target),
                     "a finite reduced area difference (1 = sphere)");
  m0_ = 4.0 * M_PI * std::sqrt(a0_ / (4.0 * M_PI)) * reduced_target;
  schedule_ = detail::ElementSchedule::build<4>(topo_->num_edges(), topo_->num_vertices(), [&](int i) {
    const Hinge& h = topo_->hinges()[static_cast<std::size_t>(i)];
    return std::array<int, 4>{h.v0, h.v1, h.a, h.b};
  });
}

double SurfaceAreaDifference::integrated_mean_curvature(std::span<const double> x, const SurfaceTopology& topo) {
  double sum = 0.0;
  for (const Hinge& h : topo.hinges()) {
    const detail::HingeGeometry g = detail::hinge_geometry(x, h, false);
    sum += g.length * g.beta;
  }
  return 0.5 * sum;
}

double SurfaceAreaDifference::reduced_area_difference(std::span<const double> x, const SurfaceTopology& topo,
                                                      double reference_area_um2) {
  return integrated_mean_curvature(x, topo) / (4.0 * M_PI * std::sqrt(reference_area_um2 / (4.0 * M_PI)));
}

double SurfaceAreaDifference::evaluate(std::span<const double> x, std::span<double> grad) const {
  const double c = 4.0 * M_PI * k_ / a0_;  // E = c/2 (M - M0)^2
  const auto& hinges = topo_->hinges();
  // Two passes in the schedule's order: M (as integrated_mean_curvature), then c (M - M0) dM.
  const double m = 0.5 * schedule_.sum([&](int begin, int end) {
    double sum = 0.0;
    for (std::size_t i = static_cast<std::size_t>(begin); i < static_cast<std::size_t>(end); ++i) {
      const detail::HingeGeometry g = detail::hinge_geometry(x, hinges[i], false);
      sum += g.length * g.beta;
    }
    return sum;
  });
  const double dm = m - m0_;
  if (!grad.empty() && c != 0.0) {
    const double s = c * dm;
    schedule_.sum([&](int begin, int end) {
      for (std::size_t i = static_cast<std::size_t>(begin); i < static_cast<std::size_t>(end); ++i)
        add_hinge_mean_curvature_gradient(x, hinges[i], s, grad);
      return 0.0;
    });
  }
  return 0.5 * c * dm * dm;
}

// The sparse part c (M - M0) d2M, per hinge the Jacobian of dM_e = (1/2) (beta dl + l dbeta).
bool SurfaceAreaDifference::add_hessian(std::span<const double> x, BlockHessian& hess) const {
  const double c = 4.0 * M_PI * k_ / a0_;
  const double s = c * (integrated_mean_curvature(x, *topo_) - m0_);
  if (s == 0.0) return true;
  using D = detail::Dual<12>;
  auto at = [&](int v) { return &x[3 * static_cast<std::size_t>(v)]; };
  std::array<detail::Vec3<D>, 4> g;
  for (const Hinge& h : topo_->hinges()) {
    const auto hg = detail::hinge_geometry<D>(detail::seed_point<12, 3>(at(h.v0), 2), detail::seed_point<12, 3>(at(h.v1), 3),
                                              detail::seed_point<12, 3>(at(h.a), 0), detail::seed_point<12, 3>(at(h.b), 1), true);
    const D sl = (0.5 * s) * hg.length, sb = (0.5 * s) * hg.beta;
    g[0] = sl * hg.ga;
    g[1] = sl * hg.gb;
    g[2] = sl * hg.g0 - sb * hg.e_hat;
    g[3] = sl * hg.g1 + sb * hg.e_hat;
    detail::add_element_hessian<12, 3, 4>({h.a, h.b, h.v0, h.v1}, g, hess);
  }
  return true;
}

double SurfaceAreaDifference::rank_one_hessian(std::span<const double> x, std::span<double> v) const {
  std::fill(v.begin(), v.end(), 0.0);
  add_mean_curvature_gradient(x, *topo_, 1.0, v);
  return 4.0 * M_PI * k_ / a0_;
}

}  // namespace erythro
