#include <cmath>

#include "erythro/energy/block_hessian.hpp"
#include "erythro/energy/ring_terms.hpp"

namespace erythro {

RingArea::RingArea(double k_a, double a_ref_um2, double /*l0_mean_um*/) : k_(k_a), a_ref_(a_ref_um2) {}

double RingArea::signed_area(std::span<const double> x) {
  const int n = static_cast<int>(x.size()) / 2;
  double a = 0.0;
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1 == n) ? 0 : i + 1;
    a += x[2 * i] * x[2 * j + 1] - x[2 * j] * x[2 * i + 1];
  }
  return 0.5 * a;
}

double RingArea::evaluate(std::span<const double> x, std::span<double> grad) const {
  const double a = signed_area(x);
  const double rel = (a - a_ref_) / a_ref_;
  if (!grad.empty()) {
    const int n = static_cast<int>(x.size()) / 2;
    const double c = k_ * rel / a_ref_;  // dE/dA
    for (int i = 0; i < n; ++i) {
      const int p = (i == 0) ? n - 1 : i - 1, q = (i + 1 == n) ? 0 : i + 1;
      grad[2 * i] += c * 0.5 * (x[2 * q + 1] - x[2 * p + 1]);
      grad[2 * i + 1] += c * 0.5 * (x[2 * p] - x[2 * q]);
    }
  }
  return 0.5 * k_ * rel * rel;
}

// The sparse part (dE/dA) d2A: with dA/dx_i = (y_q - y_p)/2 and dA/dy_i = (x_p - x_q)/2
// (p = i - 1, q = i + 1), d2A/dx_i dy_q = 1/2 = -d2A/dy_i dx_q.
bool RingArea::add_hessian(std::span<const double> x, BlockHessian& h) const {
  const double s = k_ * (signed_area(x) - a_ref_) / a_ref_ / a_ref_;
  if (s == 0.0) return true;
  const int n = static_cast<int>(x.size()) / 2;
  const double b[4] = {0.0, 0.5, -0.5, 0.0};
  for (int i = 0; i < n; ++i) h.add_symmetric(i, (i + 1 == n) ? 0 : i + 1, b, s);
  return true;
}

double RingArea::rank_one_hessian(std::span<const double> x, std::span<double> v) const {
  const int n = static_cast<int>(x.size()) / 2;
  for (int i = 0; i < n; ++i) {
    const int p = (i == 0) ? n - 1 : i - 1, q = (i + 1 == n) ? 0 : i + 1;
    v[2 * i] = 0.5 * (x[2 * q + 1] - x[2 * p + 1]);
    v[2 * i + 1] = 0.5 * (x[2 * p] - x[2 * q]);
  }
  return k_ / (a_ref_ * a_ref_);
}

// A global penalty does not set the force scale (see SurfaceVolume::characteristic_force).
double RingArea::characteristic_force() const { return 0.0; }

}  // namespace erythro
