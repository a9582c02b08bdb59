#include "erythro/energy/energy_model.hpp"

#include <algorithm>
#include <cmath>

namespace erythro {

double EnergyModel::evaluate(std::span<const double> x, std::span<double> grad,
                             std::span<double> per_term) const {
  if (!grad.empty()) std::fill(grad.begin(), grad.end(), 0.0);
  double total = 0.0;
  for (std::size_t i = 0; i < terms_.size(); ++i) {
    const double e = terms_[i]->evaluate(x, grad);
    if (!per_term.empty()) per_term[i] = e;
    total += e;
  }
  return total;
}

double EnergyModel::force_scale() const {
  double scale = 0.0;
  for (const auto& t : terms_) scale = std::max(scale, t->characteristic_force());
  return scale > 0 ? scale : 1.0;  // 1 pN when no term sets a scale
}

double EnergyModel::max_particle_force(std::span<const double> grad) const {
  double worst = 0.0;
  for (int i = 0; i < num_particles_; ++i) {
    double s = 0.0;
    for (int d = 0; d < dim_; ++d) s += grad[dim_ * i + d] * grad[dim_ * i + d];
    worst = std::max(worst, s);
  }
  return std::sqrt(worst);
}

}  // namespace erythro
