#include <algorithm>
#include <cmath>

#include "erythro/core/error.hpp"
#include "erythro/energy/ring_terms.hpp"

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

template <class OnInteraction>
double RingBending::sum(std::span<const double> x, std::span<double> grad, OnInteraction&& on_interaction) const {
  const int n = static_cast<int>(k_.size());
  double e = 0.0;
  for (int i = 0; i < n; ++i) {
    if (k_[i] == 0.0) continue;  // switched off (e.g. frozen: all its particles fixed)
    const int p = (i == 0) ? n - 1 : i - 1, q = (i + 1 == n) ? 0 : i + 1;
    const double ax = x[2 * i] - x[2 * p], ay = x[2 * i + 1] - x[2 * p + 1];
    const double bx = x[2 * q] - x[2 * i], by = x[2 * q + 1] - x[2 * i + 1];
    const double phi = std::atan2(ax * by - ay * bx, ax * bx + ay * by);  // turning angle
    const double alpha = M_PI - phi;
    const double t = std::tan(0.5 * (alpha - alpha0_[i]));
    const double ei = 0.5 * k_[i] * t * t;
    e += ei;
    on_interaction(i, ei);
    if (!grad.empty()) {
      // dE/dalpha = k t (1 + t^2) / 2; dalpha = -dphi.
      const double de_dphi = -0.5 * k_[i] * t * (1.0 + t * t);
      const double a2 = ax * ax + ay * ay, b2 = bx * bx + by * by;
      // dphi/dx_{i+1} = J b/|b|^2, dphi/dx_{i-1} = J a/|a|^2, J(v) = (-v_y, v_x).
      const double gbx = -by / b2, gby = bx / b2;
      const double gax = -ay / a2, gay = ax / a2;
      grad[2 * q] += de_dphi * gbx;
      grad[2 * q + 1] += de_dphi * gby;
      grad[2 * p] += de_dphi * gax;
      grad[2 * p + 1] += de_dphi * gay;
      grad[2 * i] -= de_dphi * (gax + gbx);
      grad[2 * i + 1] -= de_dphi * (gay + gby);
    }
  }
  return e;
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
