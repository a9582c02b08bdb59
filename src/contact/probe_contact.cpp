#include "erythro/contact/probe_contact.hpp"

#include "erythro/core/error.hpp"
#include "erythro/energy/block_hessian.hpp"

namespace erythro {

ProbeContact::ProbeContact(int dim, int num_particles, const ProbeGeometry& geometry, double k_con)
    : dim_(dim), n_(num_particles), probe_(dim, geometry), k_(k_con) {
  if (!(k_con > 0)) throw InputError("contact stiffness", std::to_string(k_con) + " pN/um", "a stiffness > 0");
}

double ProbeContact::evaluate(std::span<const double> x, std::span<double> grad) const {
  double e = 0.0;
  double g[3];
  const bool want = !grad.empty();
  for (int i = 0; i < n_; ++i) {
    const double* p = x.data() + static_cast<std::ptrdiff_t>(dim_) * i;
    const double d = probe_.penetration(p, want ? g : nullptr);
    if (d <= 0) continue;
    e += 0.5 * k_ * d * d;
    if (want)
      for (int c = 0; c < dim_; ++c) grad[static_cast<std::size_t>(dim_ * i + c)] += k_ * d * g[c];
  }
  return e;
}

// d2/dp2 (k/2 d^2) = k (g g^T + d d2d), g = dd/dp (a unit vector), d2d the surface's curvature.
bool ProbeContact::add_hessian(std::span<const double> x, BlockHessian& h) const {
  double g[3], c[9], b[9];
  for (int i = 0; i < n_; ++i) {
    const double d = probe_.penetration(x.data() + static_cast<std::ptrdiff_t>(dim_) * i, g, c);
    if (d <= 0) continue;
    for (int r = 0; r < dim_; ++r)
      for (int s = 0; s < dim_; ++s) b[r * dim_ + s] = k_ * (g[r] * g[s] + d * c[r * dim_ + s]);
    h.add(i, i, b);
  }
  return true;
}

void ProbeContact::penetrations(std::span<const double> x, std::span<double> out) const {
  for (int i = 0; i < n_; ++i)
    out[static_cast<std::size_t>(i)] = probe_.penetration(x.data() + static_cast<std::ptrdiff_t>(dim_) * i, nullptr);
}

Eigen::VectorXd ProbeContact::force_on_membrane(std::span<const double> x) const {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(dim_);
  double g[3];
  for (int i = 0; i < n_; ++i) {
    const double d = probe_.penetration(x.data() + static_cast<std::ptrdiff_t>(dim_) * i, g);
    if (d <= 0) continue;
    for (int c = 0; c < dim_; ++c) f[c] -= k_ * d * g[c];  // -dE/dx_i
  }
  return f;
}

}  // namespace erythro
