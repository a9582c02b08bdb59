#include <algorithm>
#include <cmath>

#include "erythro/core/error.hpp"
#include "erythro/energy/ring_terms.hpp"
#include "element_hessian.hpp"

namespace erythro {

RingBending::RingBending(std::vector<double> k, std::vector<double> alpha0_rad, double l0_mean_um)
    : k_(std::move(k)), alpha0_(std::move(alpha0_rad)), l0_mean_(l0_mean_um) {
  if (k_.size() != alpha0_.size() || k_.size() < 3)
    throw Error("RingBending: k and alpha0 need one entry per particle (N >= 3)");
}

double RingBending::internal_angle(std::span<const double> x, int i) {
  const int n = static_cast<int>(x.size()) / 2;
  const int p = (i == 0) ? n - 1 : i - 1, q = (i + 1 == n) ? 0 : i + 1;
  const double ax = x[2 * i] - x[2 * p], ay = x[2 * i + 1] - x[2 * p + 1];
  const double bx = x[2 * q] - x[2 * i], by = x[2 * q + 1] - x[2 * i + 1];
  return M_PI - std::atan2(ax * by - ay * bx, ax * bx + ay * by);
}

namespace {

template <class T>
using V2 = Eigen::Matrix<T, 2, 1>;

// One vertex's E = k/2 tan^2((alpha - alpha0)/2), alpha = pi - phi, phi the turning angle from
// link (p -> i) to link (i -> q), and, when g is set, its gradient in the order p, i, q.
template <class T>
[[gnu::always_inline]] inline T turn_energy(const V2<T>& xp, const V2<T>& xi, const V2<T>& xq, double k, double alpha0, std::array<V2<T>, 3>* g) {
  using std::atan2;
  using std::tan;
  const T ax = xi[0] - xp[0], ay = xi[1] - xp[1];
  const T bx = xq[0] - xi[0], by = xq[1] - xi[1];
  const T phi = atan2(T(ax * by - ay * bx), T(ax * bx + ay * by));  // turning angle
  const T alpha = M_PI - phi;
  const T t = tan(T(0.5 * (alpha - alpha0)));
  if (g) {
    // dE/dalpha = k t (1 + t^2) / 2; dalpha = -dphi.
    const T de_dphi = -0.5 * k * t * (1.0 + t * t);
    const T a2 = ax * ax + ay * ay, b2 = bx * bx + by * by;
    // dphi/dx_{i+1} = J b/|b|^2, dphi/dx_{i-1} = J a/|a|^2, J(v) = (-v_y, v_x).
    const T gbx = -by / b2, gby = bx / b2;
    const T gax = -ay / a2, gay = ax / a2;
    (*g)[0] = V2<T>(de_dphi * gax, de_dphi * gay);
    (*g)[1] = V2<T>(-(de_dphi * (gax + gbx)), -(de_dphi * (gay + gby)));
    (*g)[2] = V2<T>(de_dphi * gbx, de_dphi * gby);
  }
  return 0.5 * k * t * t;
}

}  // namespace

template <class OnInteraction>
double RingBending::sum(std::span<const double> x, std::span<double> grad, OnInteraction&& on_interaction) const {
  const int n = static_cast<int>(k_.size());
  double e = 0.0;
  std::array<V2<double>, 3> g;
  auto pt = [&](int j) { return V2<double>(x[2 * j], x[2 * j + 1]); };
  for (int i = 0; i < n; ++i) {
    if (k_[i] == 0.0) continue;  // switched off (e.g. frozen: all its particles fixed)
    const int p = (i == 0) ? n - 1 : i - 1, q = (i + 1 == n) ? 0 : i + 1;
    const double ei = turn_energy<double>(pt(p), pt(i), pt(q), k_[i], alpha0_[i], grad.empty() ? nullptr : &g);
    e += ei;
    on_interaction(i, ei);
    if (!grad.empty()) {
      grad[2 * q] += g[2][0];
      grad[2 * q + 1] += g[2][1];
      grad[2 * p] += g[0][0];
      grad[2 * p + 1] += g[0][1];
      grad[2 * i] += g[1][0];
      grad[2 * i + 1] += g[1][1];
    }
  }
  return e;
}

bool RingBending::add_hessian(std::span<const double> x, BlockHessian& h) const {
  using D = detail::Dual<6>;
  const int n = static_cast<int>(k_.size());
  std::array<V2<D>, 3> g;
  for (int i = 0; i < n; ++i) {
    if (k_[i] == 0.0) continue;
    const int p = (i == 0) ? n - 1 : i - 1, q = (i + 1 == n) ? 0 : i + 1;
    turn_energy<D>(detail::seed_point<6, 2>(&x[2 * static_cast<std::size_t>(p)], 0),
                   detail::seed_point<6, 2>(&x[2 * static_cast<std::size_t>(i)], 1),
                   detail::seed_point<6, 2>(&x[2 * static_cast<std::size_t>(q)], 2), k_[i], alpha0_[i], &g);
    detail::add_element_hessian<6, 2, 3>({p, i, q}, g, h);
  }
  return true;
}

double RingBending::evaluate(std::span<const double> x, std::span<double> grad) const {
  return sum(x, grad, [](auto, double) {});
}

bool RingBending::energy_per_particle(std::span<const double> x, std::span<double> e) const {
  sum(x, {}, [&](int i, double ei) { e[i] += ei; });
  return true;
}

double RingBending::characteristic_force() const {
  return *std::max_element(k_.begin(), k_.end()) / l0_mean_;
}

}  // namespace erythro
