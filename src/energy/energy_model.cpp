#include "erythro/energy/energy_model.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "erythro/core/error.hpp"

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
  if (!grad.empty() && !fixed_.empty()) {
    for (int i = 0; i < num_particles_; ++i)
      if (fixed_[static_cast<std::size_t>(i)] != 0)
        for (int d = 0; d < dim_; ++d) grad[static_cast<std::size_t>(dim_ * i + d)] = 0.0;
  }
  return total;
}

double EnergyModel::evaluate_local(std::span<const double> x, std::span<double> grad) const {
  std::fill(grad.begin(), grad.end(), 0.0);
  double total = 0.0;
  for (const auto& t : terms_)
    if (!t->is_global()) total += t->evaluate(x, grad);
  if (!fixed_.empty()) {
    for (int i = 0; i < num_particles_; ++i)
      if (fixed_[static_cast<std::size_t>(i)] != 0)
        for (int d = 0; d < dim_; ++d) grad[static_cast<std::size_t>(dim_ * i + d)] = 0.0;
  }
  return total;
}

void EnergyModel::set_interaction_graph(std::vector<std::vector<int>> graph) {
  if (!graph.empty() && graph.size() != static_cast<std::size_t>(num_particles_))
    throw Error("EnergyModel::set_interaction_graph: " + std::to_string(graph.size()) + " lists for " +
                std::to_string(num_particles_) + " particles");
  graph_ = std::move(graph);
}

void EnergyModel::set_fixed(std::vector<unsigned char> fixed) {
  if (!fixed.empty() && fixed.size() != static_cast<std::size_t>(num_particles_))
    throw Error("EnergyModel::set_fixed: mask has " + std::to_string(fixed.size()) + " entries for " +
                std::to_string(num_particles_) + " particles");
  fixed_ = std::move(fixed);
}

int EnergyModel::num_fixed() const {
  int n = 0;
  for (unsigned char f : fixed_) n += f != 0 ? 1 : 0;
  return n;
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
