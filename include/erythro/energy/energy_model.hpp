#pragma once
#include <array>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "erythro/energy/block_hessian.hpp"
#include "erythro/energy/energy_term.hpp"
#include "erythro/energy/fused_terms.hpp"

namespace erythro {

// The total energy of a membrane: a list of independent terms. Adding a mechanism means adding
// a term, never editing this class. Positions x: size dim*N (um); energies pN*um; gradients pN.
class EnergyModel {
 public:
  EnergyModel(int dim, int num_particles) : dim_(dim), num_particles_(num_particles) {}

  void add(std::unique_ptr<EnergyTerm> term) {
    terms_.push_back(std::move(term));
    fused_slot_.push_back(-1);
  }

  // A pass that evaluates some of the model's terms together (fused_terms.hpp): from now on
  // evaluate() calls it instead of those terms' own evaluate(). Its terms must be terms of this
  // model, each in no other pass (erythro::Error otherwise). Energies are unchanged bit for bit;
  // gradients to round-off.
  void add_fused(std::unique_ptr<FusedTerms> pass);
  std::size_t num_fused() const { return fused_.size(); }

  int dim() const { return dim_; }
  int num_particles() const { return num_particles_; }
  int num_dofs() const { return dim_ * num_particles_; }
  std::size_t num_terms() const { return terms_.size(); }
  const EnergyTerm& term(std::size_t i) const { return *terms_[i]; }

  // Total energy. If grad is non-empty it is overwritten with dE/dx (zero on fixed particles). If per_term is non-empty
  // (size num_terms()) it receives each term's energy.
  double evaluate(std::span<const double> x, std::span<double> grad,
                  std::span<double> per_term = {}) const;

  // The same, summing only the local terms (EnergyTerm::is_global() false): what a sparse
  // Hessian approximation differentiates. grad must be non-empty; fixed particles get zero.
  double evaluate_local(std::span<const double> x, std::span<double> grad) const;

  // The sparse part of the Hessian at x (pN/um): h is zeroed, then every term adds its
  // EnergyTerm::add_hessian. Fixed particles and the projected rotation are not applied (the
  // caller restricts to the free unknowns). Returns the indices of the terms that supply none, for
  // the caller to differentiate numerically. h must be built on interaction_graph().
  std::vector<std::size_t> assemble_hessian(std::span<const double> x, BlockHessian& h) const;

  // Sparsity of the local terms' Hessian: for each particle, the other particles it shares an
  // interaction with (sorted, no duplicates, no self). Set by build_energy_model; empty = unknown.
  void set_interaction_graph(std::vector<std::vector<int>> graph);
  const std::vector<std::vector<int>>& interaction_graph() const { return graph_; }

  // Boundary conditions: particles held fixed (fixed[i] != 0), e.g. adhered to a substrate. After
  // all terms are evaluated their gradient entries are set to zero, so every minimiser leaves
  // them where they are and the force test ignores the (reaction) forces on them. Size N, or
  // empty for none (the default). Throws erythro::Error on a size mismatch.
  void set_fixed(std::vector<unsigned char> fixed);
  const std::vector<unsigned char>& fixed() const { return fixed_; }
  int num_fixed() const;

  // A rigid rotation that leaves the energy unchanged (a symmetry of the loading, e.g. a cell held
  // only by two spherical beads on one axis may turn freely about that axis), removed from the
  // gradient so that minimisers do not wander along it: evaluate() projects the gradient onto the
  // complement of the rotation field u_i = axis x (p_i - point) (3D; fixed particles excluded).
  // The minima are unchanged: where the energy is invariant under the rotation, its gradient has
  // no component along u at a minimum. axis need not be normalised; point and axis in um.
  void set_projected_rotation(const std::array<double, 3>& point, const std::array<double, 3>& axis);
  void clear_projected_rotation() { rotation_.reset(); }

  // Largest characteristic force of the terms (pN): the force scale of relative tolerances
  // (1 pN if no term sets one).
  double force_scale() const;

  // Largest per-particle force magnitude |dE/dx_i| (pN) of a gradient.
  double max_particle_force(std::span<const double> grad) const;

 private:
  int dim_;
  int num_particles_;
  std::vector<std::unique_ptr<EnergyTerm>> terms_;
  std::vector<std::unique_ptr<FusedTerms>> fused_;
  std::vector<int> fused_slot_;              // per term: its entry in pass_energy_, or -1 (in no pass)
  mutable std::vector<double> pass_energy_;  // the passes' energies, pass by pass (evaluate()'s scratch)
  std::vector<unsigned char> fixed_;
  std::vector<std::vector<int>> graph_;
  struct Rotation {
    std::array<double, 3> point, axis;
  };
  std::optional<Rotation> rotation_;
  void project_rotation(std::span<const double> x, std::span<double> grad) const;
};

}  // namespace erythro
