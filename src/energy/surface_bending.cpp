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

double SurfaceBending::evaluate(std::span<const double> x, std::span<double> grad) const {
  const auto& hinges = topo_->hinges();
  double energy = 0.0;
  for (std::size_t i = 0; i < hinges.size(); ++i) {
    const Hinge& h = hinges[i];
    const V3 p0 = detail::load3(x, h.v0), p1 = detail::load3(x, h.v1);
    const V3 pa = detail::load3(x, h.a), pb = detail::load3(x, h.b);
    const V3 e = p1 - p0;
    const double le = e.norm();
    const V3 n0 = e.cross(pa - p0), n1 = (-e).cross(pb - p1);
    const double alpha = M_PI - std::atan2(n0.cross(n1).dot(e) / le, n0.dot(n1));
    const double t = std::tan(0.5 * (alpha - alpha0_[i]));
    energy += 0.5 * k_[i] * t * t;
    if (!grad.empty()) {
      const double de_dalpha = 0.5 * k_[i] * t * (1.0 + t * t);
      // Gradient of the dihedral angle (Bridson et al. 2003), in terms of alpha.
      const V3 m0 = n0 / n0.squaredNorm(), m1 = n1 / n1.squaredNorm();
      const V3 ehat = e / le;
      const V3 ga = le * m0;
      const V3 gb = le * m1;
      const V3 g0 = (pa - p1).dot(ehat) * m0 + (pb - p1).dot(ehat) * m1;
      const V3 g1 = -(pa - p0).dot(ehat) * m0 - (pb - p0).dot(ehat) * m1;
      detail::add3(grad, h.a, de_dalpha * ga);
      detail::add3(grad, h.b, de_dalpha * gb);
      detail::add3(grad, h.v0, de_dalpha * g0);
      detail::add3(grad, h.v1, de_dalpha * g1);
    }
  }
  return energy;
}

double SurfaceBending::characteristic_force() const { return *std::max_element(k_.begin(), k_.end()) / l0_mean_; }

}  // namespace erythro
