#include <algorithm>
#include <cmath>

#include "erythro/core/error.hpp"
#include "element_hessian.hpp"
#include "hinge_kernel.hpp"
#include "erythro/energy/surface_terms.hpp"
#include "vec3.hpp"

namespace erythro {
using detail::V3;

SurfaceBending::SurfaceBending(std::shared_ptr<const SurfaceTopology> topo, std::vector<double> k,
                               std::vector<double> alpha0_rad, double l0_mean_um)
    : topo_(std::move(topo)), k_(std::move(k)), alpha0_(std::move(alpha0_rad)), l0_mean_(l0_mean_um) {
  if (static_cast<int>(k_.size()) != topo_->num_edges() || alpha0_.size() != k_.size())
    throw Error("SurfaceBending: k and alpha0 need one entry per edge");
  cot_half_alpha0_.reserve(alpha0_.size());
  for (double a0 : alpha0_) cot_half_alpha0_.push_back(std::tan(0.5 * (M_PI - a0)));
  schedule_ = detail::ElementSchedule::build<4>(topo_->num_edges(), topo_->num_vertices(), [&](int i) {
    const Hinge& h = topo_->hinges()[static_cast<std::size_t>(i)];
    return std::array<int, 4>{h.v0, h.v1, h.a, h.b};
  });
}

// With e = v1 - v0, n0 = e x (a - v0) (outward normal of t0 = (v0, v1, a)) and
// n1 = (v0 - v1) x (b - v1) (outward normal of t1 = (v1, v0, b)): (n0 x n1).e > 0 on a convex
// hinge, so alpha = pi - atan2((n0 x n1).ehat, n0.n1) is pi - beta (convex) or pi + beta (concave).
double SurfaceBending::internal_angle(std::span<const double> x, const Hinge& h) {
  const V3 p0 = detail::load3(x, h.v0), p1 = detail::load3(x, h.v1);
  const V3 pa = detail::load3(x, h.a), pb = detail::load3(x, h.b);
  const V3 e = p1 - p0;
  const V3 n0 = e.cross(pa - p0), n1 = (-e).cross(pb - p1);
  return M_PI - std::atan2(n0.cross(n1).dot(e) / e.norm(), n0.dot(n1));
}


template <class OnInteraction>
double SurfaceBending::sum(std::span<const double> x, std::span<double> grad, std::size_t begin, std::size_t end,
                         OnInteraction&& on_interaction) const {
  const auto& hinges = topo_->hinges();
  double energy = 0.0;
  std::array<detail::P3<double>, 4> g;
  for (std::size_t i = begin; i < end; ++i) {
    if (k_[i] == 0.0) continue;  // switched off (e.g. frozen: all its particles fixed)
    const Hinge& h = hinges[i];
    const double ei = detail::hinge_energy<double>(detail::load_p3(x, h.v0), detail::load_p3(x, h.v1), detail::load_p3(x, h.a),
                                           detail::load_p3(x, h.b), k_[i], cot_half_alpha0_[i], grad.empty() ? nullptr : &g);
    energy += ei;
    on_interaction(i, ei);
    if (!grad.empty()) {
      const std::array<int, 4> v{h.a, h.b, h.v0, h.v1};
      for (int m = 0; m < 4; ++m)
        for (int c = 0; c < 3; ++c) grad[3 * static_cast<std::size_t>(v[m]) + c] += g[m][c];
    }
  }
  return energy;
}

bool SurfaceBending::add_hessian(std::span<const double> x, BlockHessian& hess) const {
  using D = detail::Dual<12>;
  const auto& hinges = topo_->hinges();
  std::array<detail::P3<D>, 4> g;
  auto at = [&](int v) { return &x[3 * static_cast<std::size_t>(v)]; };
  for (std::size_t i = 0; i < hinges.size(); ++i) {
    if (k_[i] == 0.0) continue;
    const Hinge& h = hinges[i];
    // Element coordinates in the gradient's order: a, b, v0, v1.
    detail::hinge_energy<D>(detail::seed_p3<12>(at(h.v0), 2), detail::seed_p3<12>(at(h.v1), 3), detail::seed_p3<12>(at(h.a), 0),
                    detail::seed_p3<12>(at(h.b), 1), k_[i],
                    cot_half_alpha0_[i], &g);
    detail::add_element_hessian<12, 3, 4>({h.a, h.b, h.v0, h.v1}, g, hess);
  }
  return true;
}

// Every 3D model evaluates this term in the fused edge pass (surface_passes.hpp), batched; its
// own loop here serves models and tests that use the term alone, and is the plain element loop.
double SurfaceBending::evaluate(std::span<const double> x, std::span<double> grad) const {
  return schedule_.sum([&](int begin, int end) {
    return sum(x, grad, static_cast<std::size_t>(begin), static_cast<std::size_t>(end), [](auto, double) {});
  });
}

bool SurfaceBending::energy_per_particle(std::span<const double> x, std::span<double> e) const {
  const auto& hinges = topo_->hinges();
  sum(x, {}, 0, k_.size(), [&](std::size_t i, double ei) {
    e[hinges[i].v0] += 0.5 * ei;
    e[hinges[i].v1] += 0.5 * ei;
  });
  return true;
}

double SurfaceBending::characteristic_force() const { return *std::max_element(k_.begin(), k_.end()) / l0_mean_; }

}  // namespace erythro
