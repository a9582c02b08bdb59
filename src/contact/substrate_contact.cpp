#include "erythro/contact/substrate_contact.hpp"

#include <algorithm>

#include "erythro/core/error.hpp"
#include "erythro/energy/block_hessian.hpp"

namespace erythro {

SubstrateContact::SubstrateContact(int dim, int num_particles, double height_um, double k)
    : dim_(dim), n_(num_particles), height_(height_um), k_(k) {
  if (!(k > 0)) throw InputError("substrate stiffness", std::to_string(k) + " pN/um", "a stiffness > 0");
}

double SubstrateContact::evaluate(std::span<const double> x, std::span<double> grad) const {
  double e = 0.0;
  const int v = dim_ - 1;
  for (int i = 0; i < n_; ++i) {
    const std::size_t k = static_cast<std::size_t>(dim_ * i + v);
    const double d = height_ - x[k];
    if (d <= 0) continue;
    e += 0.5 * k_ * d * d;
    if (!grad.empty()) grad[k] -= k_ * d;
  }
  return e;
}

bool SubstrateContact::add_hessian(std::span<const double> x, BlockHessian& h) const {
  const int v = dim_ - 1;
  double b[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
  b[v * dim_ + v] = k_;
  for (int i = 0; i < n_; ++i)
    if (height_ - x[static_cast<std::size_t>(dim_ * i + v)] > 0) h.add(i, i, b);
  return true;
}

double SubstrateContact::max_penetration(std::span<const double> x) const {
  double worst = 0.0;
  for (int i = 0; i < n_; ++i) worst = std::max(worst, height_ - x[static_cast<std::size_t>(dim_ * i + dim_ - 1)]);
  return worst;
}

}  // namespace erythro
