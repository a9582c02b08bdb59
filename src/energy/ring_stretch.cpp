#include <cmath>
#include <numeric>

#include "erythro/core/error.hpp"
#include "erythro/energy/block_hessian.hpp"
#include "erythro/energy/ring_terms.hpp"

namespace erythro {

RingStretch::RingStretch(std::vector<double> k, std::vector<double> l0) : k_(std::move(k)), l0_(std::move(l0)) {
  if (k_.size() != l0_.size() || k_.size() < 3) throw Error("RingStretch: k and l0 need one entry per link (N >= 3)");
}

template <class OnInteraction>
double RingStretch::sum(std::span<const double> x, std::span<double> grad, OnInteraction&& on_interaction) const {
  const int n = static_cast<int>(k_.size());
  double e = 0.0;
  for (int i = 0; i < n; ++i) {
    if (k_[i] == 0.0) continue;  // switched off (e.g. frozen: all its particles fixed)
    const int j = (i + 1 == n) ? 0 : i + 1;
    const double dx = x[2 * j] - x[2 * i], dy = x[2 * j + 1] - x[2 * i + 1];
    const double l = std::sqrt(dx * dx + dy * dy);
    const double dl = l - l0_[i];
    const double ei = 0.5 * k_[i] * dl * dl;
    e += ei;
    on_interaction(i, ei);
    if (!grad.empty()) {
      const double c = k_[i] * dl / l;
      grad[2 * j] += c * dx;
      grad[2 * j + 1] += c * dy;
      grad[2 * i] -= c * dx;
      grad[2 * i + 1] -= c * dy;
    }
  }
  return e;
}

double RingStretch::evaluate(std::span<const double> x, std::span<double> grad) const {
  return sum(x, grad, [](auto, double) {});
}

// As SurfaceStretch: d2E/dx_j2 = k [u u^T + (1 - l0/l)(I - u u^T)], u = (x_j - x_i)/l.
bool RingStretch::add_hessian(std::span<const double> x, BlockHessian& h) const {
  const int n = static_cast<int>(k_.size());
  for (int i = 0; i < n; ++i) {
    if (k_[i] == 0.0) continue;
    const int j = (i + 1 == n) ? 0 : i + 1;
    const double dx = x[2 * j] - x[2 * i], dy = x[2 * j + 1] - x[2 * i + 1];
    const double l = std::sqrt(dx * dx + dy * dy);
    const double ux = dx / l, uy = dy / l, s = 1.0 - l0_[i] / l, k = k_[i];
    double m[4] = {k * ((1 - s) * ux * ux + s), k * (1 - s) * ux * uy, k * (1 - s) * ux * uy, k * ((1 - s) * uy * uy + s)};
    h.add(i, i, m);
    h.add(j, j, m);
    for (double& v : m) v = -v;
    h.add(i, j, m);
    h.add(j, i, m);
  }
  return true;
}

bool RingStretch::energy_per_particle(std::span<const double> x, std::span<double> e) const {
  const int n = static_cast<int>(k_.size());
  sum(x, {}, [&](int i, double ei) {
    e[i] += 0.5 * ei;
    e[i + 1 == n ? 0 : i + 1] += 0.5 * ei;
  });
  return true;
}

double RingStretch::characteristic_force() const {
  double kmax = 0.0;
  for (double k : k_) kmax = std::max(kmax, k);
  return kmax * std::accumulate(l0_.begin(), l0_.end(), 0.0) / static_cast<double>(l0_.size());
}

}  // namespace erythro
