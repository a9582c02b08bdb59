#include <algorithm>
#include <cmath>

#include "erythro/core/error.hpp"
#include "element_hessian.hpp"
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

namespace {

// One hinge's E = k/2 tan^2((alpha - alpha0)/2) (t0 = tan((pi - alpha0)/2)) and, when g is set,
// its gradient in the order a, b, v0, v1, for any scalar type (double: evaluate(); Dual: the
// element Hessian).
template <class T>
[[gnu::always_inline]] inline T hinge_energy(const detail::Vec3<T>& p0, const detail::Vec3<T>& p1, const detail::Vec3<T>& pa,
               const detail::Vec3<T>& pb, double k, double t0, std::array<detail::Vec3<T>, 4>* g) {
  using std::sqrt;
  using V = detail::Vec3<T>;
  const V e = p1 - p0;
  const T le = sqrt(e.squaredNorm());
  const T il = 1.0 / le;
  const V n0 = e.cross(pa - p0), n1 = (-e).cross(pb - p1);
  const T iq0 = 1.0 / n0.squaredNorm(), iq1 = 1.0 / n1.squaredNorm();
  const T inv = sqrt(iq0 * iq1);
  // beta (signed, convex > 0): cos = n0.n1/|n0||n1|, sin = (n0 x n1).ehat/|n0||n1|.
  const T c = n0.dot(n1) * inv;
  const T sn = n0.cross(n1).dot(e) * (inv * il);
  // tau = tan(beta/2); alpha = pi - beta, so (alpha - alpha0)/2 = (pi - alpha0)/2 - beta/2 and
  // t = tan((alpha - alpha0)/2) = (T0 - tau)/(1 + T0 tau), T0 = tan((pi - alpha0)/2).
  const T tau = (c > -0.5) ? T(sn / (1.0 + c)) : T((1.0 - c) / sn);
  const T t = (t0 - tau) / (1.0 + t0 * tau);
  if (g) {
    const T de_dalpha = 0.5 * k * t * (1.0 + t * t);
    // Gradient of the dihedral angle (Bridson et al. 2003), in terms of alpha.
    const V m0 = iq0 * n0, m1 = iq1 * n1;
    const V ga = le * m0;
    const V gb = le * m1;
    const V g0 = ((pa - p1).dot(e) * il) * m0 + ((pb - p1).dot(e) * il) * m1;
    const V g1 = -(ga + gb + g0);  // translation invariance: the four gradients sum to zero
    (*g)[0] = de_dalpha * ga;
    (*g)[1] = de_dalpha * gb;
    (*g)[2] = de_dalpha * g0;
    (*g)[3] = de_dalpha * g1;
  }
  return 0.5 * k * t * t;
}

}  // namespace

template <class OnInteraction>
double SurfaceBending::sum(std::span<const double> x, std::span<double> grad, std::size_t begin, std::size_t end,
                         OnInteraction&& on_interaction) const {
  const auto& hinges = topo_->hinges();
  double energy = 0.0;
  std::array<V3, 4> g;
  for (std::size_t i = begin; i < end; ++i) {
    if (k_[i] == 0.0) continue;  // switched off (e.g. frozen: all its particles fixed)
    const Hinge& h = hinges[i];
    const double ei = hinge_energy<double>(detail::load3(x, h.v0), detail::load3(x, h.v1), detail::load3(x, h.a),
                                           detail::load3(x, h.b), k_[i], cot_half_alpha0_[i], grad.empty() ? nullptr : &g);
    energy += ei;
    on_interaction(i, ei);
    if (!grad.empty()) {
      detail::add3(grad, h.a, g[0]);
      detail::add3(grad, h.b, g[1]);
      detail::add3(grad, h.v0, g[2]);
      detail::add3(grad, h.v1, g[3]);
    }
  }
  return energy;
}

bool SurfaceBending::add_hessian(std::span<const double> x, BlockHessian& hess) const {
  using D = detail::Dual<12>;
  const auto& hinges = topo_->hinges();
  std::array<detail::Vec3<D>, 4> g;
  auto at = [&](int v) { return &x[3 * static_cast<std::size_t>(v)]; };
  for (std::size_t i = 0; i < hinges.size(); ++i) {
    if (k_[i] == 0.0) continue;
    const Hinge& h = hinges[i];
    // Element coordinates in the gradient's order: a, b, v0, v1.
    hinge_energy<D>(detail::seed_point<12, 3>(at(h.v0), 2), detail::seed_point<12, 3>(at(h.v1), 3),
                    detail::seed_point<12, 3>(at(h.a), 0), detail::seed_point<12, 3>(at(h.b), 1), k_[i],
                    cot_half_alpha0_[i], &g);
    detail::add_element_hessian<12, 3, 4>({h.a, h.b, h.v0, h.v1}, g, hess);
  }
  return true;
}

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
