#include "erythro/energy/energy_model.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "erythro/core/error.hpp"

namespace erythro {

void EnergyModel::add_fused(std::unique_ptr<FusedTerms> pass) {
  std::vector<std::size_t> index;
  for (const EnergyTerm* t : pass->terms()) {
    const auto it = std::find_if(terms_.begin(), terms_.end(), [&](const auto& u) { return u.get() == t; });
    if (it == terms_.end()) throw Error("EnergyModel::add_fused: a pass over a term that is not in this model");
    const auto i = static_cast<std::size_t>(it - terms_.begin());
    if (fused_slot_[i] >= 0 || std::find(index.begin(), index.end(), i) != index.end())
      throw Error("EnergyModel::add_fused: term '" + std::string(t->name()) + "' is already in a pass");
    index.push_back(i);
  }
  for (std::size_t i : index) {
    fused_slot_[i] = static_cast<int>(pass_energy_.size());
    pass_energy_.push_back(0.0);
  }
  fused_.push_back(std::move(pass));
}

double EnergyModel::evaluate(std::span<const double> x, std::span<double> grad,
                             std::span<double> per_term) const {
  if (!grad.empty()) std::fill(grad.begin(), grad.end(), 0.0);
  // The fused passes first (their energies into pass_energy_), then the other terms; the total
  // in term order, as if every term had been evaluated on its own.
  std::size_t offset = 0;
  for (const auto& pass : fused_) {
    const std::size_t n = pass->terms().size();
    pass->evaluate(x, grad, std::span<double>(pass_energy_).subspan(offset, n));
    offset += n;
  }
  double total = 0.0;
  for (std::size_t i = 0; i < terms_.size(); ++i) {
    const int slot = fused_slot_[i];
    const double e = slot >= 0 ? pass_energy_[static_cast<std::size_t>(slot)] : terms_[i]->evaluate(x, grad);
    if (!per_term.empty()) per_term[i] = e;
    total += e;
  }
  if (!grad.empty() && !fixed_.empty()) {
    for (int i = 0; i < num_particles_; ++i)
      if (fixed_[static_cast<std::size_t>(i)] != 0)
        for (int d = 0; d < dim_; ++d) grad[static_cast<std::size_t>(dim_ * i + d)] = 0.0;
  }
  if (!grad.empty() && rotation_) project_rotation(x, grad);
  return total;
}

void EnergyModel::set_projected_rotation(const std::array<double, 3>& point, const std::array<double, 3>& axis) {
  if (dim_ != 3) throw Error("EnergyModel::set_projected_rotation: a 3D model only");
  const double norm = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
  if (!(norm > 0) || !std::isfinite(norm)) throw Error("EnergyModel::set_projected_rotation: the axis must be a non-zero vector");
  rotation_ = Rotation{point, {axis[0] / norm, axis[1] / norm, axis[2] / norm}};
}

void EnergyModel::project_rotation(std::span<const double> x, std::span<double> grad) const {
  const auto& c = rotation_->point;
  const auto& a = rotation_->axis;
  auto field = [&](int i, double* u) {
    const double px = x[static_cast<std::size_t>(3 * i)] - c[0], py = x[static_cast<std::size_t>(3 * i + 1)] - c[1],
                 pz = x[static_cast<std::size_t>(3 * i + 2)] - c[2];
    u[0] = a[1] * pz - a[2] * py;
    u[1] = a[2] * px - a[0] * pz;
    u[2] = a[0] * py - a[1] * px;
  };
  double gu = 0, uu = 0, u[3];
  for (int i = 0; i < num_particles_; ++i) {
    if (!fixed_.empty() && fixed_[static_cast<std::size_t>(i)] != 0) continue;
    field(i, u);
    for (int d = 0; d < 3; ++d) {
      gu += grad[static_cast<std::size_t>(3 * i + d)] * u[d];
      uu += u[d] * u[d];
    }
  }
  if (!(uu > 0)) return;
  const double s = gu / uu;
  for (int i = 0; i < num_particles_; ++i) {
    if (!fixed_.empty() && fixed_[static_cast<std::size_t>(i)] != 0) continue;
    field(i, u);
    for (int d = 0; d < 3; ++d) grad[static_cast<std::size_t>(3 * i + d)] -= s * u[d];
  }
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

std::vector<std::size_t> EnergyModel::assemble_hessian(std::span<const double> x, BlockHessian& h) const {
  if (h.dim() != dim_ || h.num_particles() != num_particles_)
    throw Error("EnergyModel::assemble_hessian: a Hessian of " + std::to_string(h.num_particles()) + " particles in " +
                std::to_string(h.dim()) + "D for a model of " + std::to_string(num_particles_) + " in " +
                std::to_string(dim_) + "D");
  h.set_zero();
  std::vector<std::size_t> missing;
  for (std::size_t i = 0; i < terms_.size(); ++i)
    if (!terms_[i]->add_hessian(x, h)) missing.push_back(i);
  return missing;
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
