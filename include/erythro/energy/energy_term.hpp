#pragma once
#include <span>
#include <string_view>

namespace erythro {

class BlockHessian;

// One energy mechanism of the membrane (HOOMD-style evaluator): value and gradient in one pass.
// Positions are flat, particle i at [dim*i, dim*i + dim), um. A term owns its per-interaction
// coefficients and reference values; it never allocates in evaluate().
class EnergyTerm {
 public:
  virtual ~EnergyTerm() = default;

  // Short stable identifier used in outputs, e.g. "stretch", "bending", "volume".
  virtual std::string_view name() const = 0;
  // The thesis symbol, e.g. "E_L".
  virtual std::string_view symbol() const = 0;

  // Energy in pN*um at positions x (size dim*N, um). When grad is non-empty (size dim*N), the
  // gradient dE/dx in pN is ADDED to it (so terms accumulate into one buffer). On large meshes a
  // term threads its own loop (energy/element_schedule.hpp, core/parallel.hpp) with scratch of its
  // own: one evaluate() of a term at a time, never two concurrently on one object.
  virtual double evaluate(std::span<const double> x, std::span<double> grad) const = 0;

  // Each particle's share of this term's energy (pN*um), ADDED to e (size N): every interaction's
  // energy split equally between the particles that define it (a link's two ends, a bending
  // hinge's edge ends, a ring angle's vertex), so the shares sum to evaluate(x). For pictures of
  // where the energy sits (report.html). Returns false, e untouched, for a term that does not
  // attribute its energy to particles (the default; global penalties). Not in the hot loop.
  virtual bool energy_per_particle(std::span<const double> x, std::span<double> e) const {
    (void)x;
    (void)e;
    return false;
  }

  // A force magnitude (pN) characteristic of this term at the reference state, used to make
  // convergence tolerances relative: e.g. k_L * l0 for springs, k_B / l0 for bending. Global
  // penalties (volume, section area) return 0: they are stiff by design and do not set the scale.
  virtual double characteristic_force() const = 0;

  // The term's second derivative at x, ADDED to h (pN/um, blocks on the interaction graph): a
  // local term adds its whole Hessian; a global penalty on a quantity Q adds only its sparse part
  // (dE/dQ) d2Q, the dense rank-one rest c dQ dQ^T coming from rank_one_hessian(). Exact (analytic
  // or forward-mode differentiation of the analytic gradient), FD-tested like the gradients.
  // Returns false, h untouched, for a term that supplies none (the default): Newton then
  // differentiates its gradient numerically. Not in the energy hot loop; allocates nothing.
  virtual bool add_hessian(std::span<const double> x, BlockHessian& h) const {
    (void)x;
    (void)h;
    return false;
  }

  // True for a term that couples every particle (a penalty on a global quantity: volume, section
  // area); its Hessian is dense (low rank). Local terms couple only particles that share an
  // interaction (EnergyModel::interaction_graph()) or, like contact penalties, none.
  virtual bool is_global() const { return false; }

  // A global penalty on one quantity Q (volume, section area: E = k/2 ((Q - Q_ref)/Q_ref)^2) has
  // the Hessian c dQ dQ^T + (dE/dQ) d2Q, dominated near Q_ref by its rank-one part. Writes dQ/dx
  // into v (size dim*N, overwritten) and returns c = d2E/dQ2 > 0; a preconditioner can then take
  // the term in exactly (Sherman-Morrison). 0 = no such part (the default; v untouched).
  virtual double rank_one_hessian(std::span<const double> x, std::span<double> v) const {
    (void)x;
    (void)v;
    return 0.0;
  }
};

}  // namespace erythro
