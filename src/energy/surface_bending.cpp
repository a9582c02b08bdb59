#include <algorithm>
#include <cmath>

#include "erythro/core/error.hpp"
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
double SurfaceBending::sum(std::span<const double> x, std::span<double> grad, OnInteraction&& on_interaction) const {
  const auto& hinges = topo_->hinges();
  double energy = 0.0;
  for (std::size_t i = 0; i < hinges.size(); ++i) {
    if (k_[i] == 0.0) continue;  // switched off (e.g. frozen: all its particles fixed)
    const Hinge& h = hinges[i];
    const V3 p0 = detail::load3(x, h.v0), p1 = detail::load3(x, h.v1);
    const V3 pa = detail::load3(x, h.a), pb = detail::load3(x, h.b);
    const V3 e = p1 - p0;
    const double le = std::sqrt(e.squaredNorm());
    const double il = 1.0 / le;
    const V3 n0 = e.cross(pa - p0), n1 = (-e).cross(pb - p1);
    const double iq0 = 1.0 / n0.squaredNorm(), iq1 = 1.0 / n1.squaredNorm();
    const double inv = std::sqrt(iq0 * iq1);
    // beta (signed, convex > 0): cos = n0.n1/|n0||n1|, sin = (n0 x n1).ehat/|n0||n1|.
    const double c = n0.dot(n1) * inv;
    const double sn = n0.cross(n1).dot(e) * (inv * il);
    // tau = tan(beta/2); alpha = pi - beta, so (alpha - alpha0)/2 = (pi - alpha0)/2 - beta/2 and
    // t = tan((alpha - alpha0)/2) = (T0 - tau)/(1 + T0 tau), T0 = tan((pi - alpha0)/2).
    const double tau = (c > -0.5) ? sn / (1.0 + c) : (1.0 - c) / sn;
    const double t0 = cot_half_alpha0_[i];
    const double t = (t0 - tau) / (1.0 + t0 * tau);
    const double ei = 0.5 * k_[i] * t * t;
    energy += ei;
    on_interaction(i, ei);
    if (!grad.empty()) {
      const double de_dalpha = 0.5 * k_[i] * t * (1.0 + t * t);
      // Gradient of the dihedral angle (Bridson et al. 2003), in terms of alpha.
      const V3 m0 = iq0 * n0, m1 = iq1 * n1;
      const V3 ga = le * m0;
      const V3 gb = le * m1;
      const V3 g0 = ((pa - p1).dot(e) * il) * m0 + ((pb - p1).dot(e) * il) * m1;
      const V3 g1 = -(ga + gb + g0);  // translation invariance: the four gradients sum to zero
      detail::add3(grad, h.a, de_dalpha * ga);
      detail::add3(grad, h.b, de_dalpha * gb);
      detail::add3(grad, h.v0, de_dalpha * g0);
      detail::add3(grad, h.v1, de_dalpha * g1);
    }
  }
  return energy;
}

double SurfaceBending::evaluate(std::span<const double> x, std::span<double> grad) const {
  return sum(x, grad, [](auto, double) {});
}

bool SurfaceBending::energy_per_particle(std::span<const double> x, std::span<double> e) const {
  const auto& hinges = topo_->hinges();
  sum(x, {}, [&](std::size_t i, double ei) {
    e[hinges[i].v0] += 0.5 * ei;
    e[hinges[i].v1] += 0.5 * ei;
  });
  return true;
}

double SurfaceBending::characteristic_force() const { return *std::max_element(k_.begin(), k_.end()) / l0_mean_; }

}  // namespace erythro
