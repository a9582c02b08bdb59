#pragma once
#include <vector>

#include <Eigen/Core>

#include "erythro/energy/energy_model.hpp"
#include "erythro/energy/linear_term.hpp"
#include "erythro/mesh/prolongate.hpp"
#include "erythro/minimize/minimizer.hpp"

namespace erythro {

// One coarser level of the multilevel solver: the same membrane problem on a coarser mesh of the
// same reference (as the coarse-to-fine start of run_rest builds it), the transfer P from it to
// the next finer level, and its state. The constructor adds to the model the LinearTerm through
// which the solver makes the level agree with the finer one to first order.
class MultilevelLevel {
 public:
  // model: the coarse energy (dofs 3 * to_finer.coarse_n); x: its state (um), e.g. its converged
  // shape, from which to_finer.apply(x) is where the finer level started. Throws Error on sizes
  // that do not match.
  MultilevelLevel(EnergyModel model, Prolongation to_finer, Eigen::VectorXd x);
  MultilevelLevel(MultilevelLevel&&) noexcept = default;
  MultilevelLevel& operator=(MultilevelLevel&&) noexcept = default;

  const EnergyModel& model() const { return model_; }
  LinearTerm& shift() { return *shift_; }
  const Prolongation& to_finer() const { return to_finer_; }
  Eigen::VectorXd& x() { return x_; }

 private:
  EnergyModel model_;
  LinearTerm* shift_;  // owned by model_
  Prolongation to_finer_;
  Eigen::VectorXd x_;
};

// The cycle's settings. validate() throws InputError naming the field.
struct MultilevelOptions {
  // Iterations of the level's own minimiser between coarse corrections (> 0): the smoothing that
  // removes the errors on the level's own scale, which the coarser level cannot see. With L-BFGS
  // its correction pairs carry over from one pass to the next (MinimizerOptions::lbfgs_carry).
  long smoothing_iterations = 50;
  // A coarse correction's solve stops when its max particle force falls below this fraction of
  // the max of the restricted finer force P^T g that started it (in (0, 1)).
  double coarse_tolerance = 0.2;
  long coarse_max_iterations = 2000;  // per coarse solve (> 0)
  // Cycles (smoothing + coarse correction) before the level goes on with its minimiser alone
  // (>= 0), at every level; a level also does so after 2 corrections its line search rejected.
  int max_cycles = 30;
  void validate() const;
};

// Minimises model's energy from x (updated in place) by nonlinear multilevel cycles (MG/OPT,
// Nash 2000; the full approximation scheme): iterations of `kind` on the level, then a coarse
// correction: the coarser level's energy plus c . y, c chosen so that its gradient at its state
// y0 equals P^T g (the level's gradient restricted), is minimised from y0 (recursively, by the
// same cycle on the levels below), and x moves along P (y - y0) by a backtracking (Armijo) line
// search. The smooth errors that the level's own iterations remove slowly (their number grows
// with N) are removed on the coarse meshes, where they are cheap. coarser[0] is the next coarser
// level than model, coarser[1] the one below it, ...; their states move with the corrections.
// Converged exactly as minimize() (the level's own minimiser reports it, with options' force
// tolerance); iterations and evaluations in the summary are the level's own, the coarse work is
// in its message; the callback sees the level's cumulative iterations. With coarser empty, or a
// model with fixed particles (a boundary condition the coarse levels do not share),
// minimize(kind, model, x, options). Settings measured on T3.3's rest from the sphere at 30722
// (docs/performance.md). Never throws for numerical trouble.
MinimizerSummary minimize_multilevel(MinimizerKind kind, const EnergyModel& model, Eigen::VectorXd& x,
                                     std::vector<MultilevelLevel>& coarser, const MinimizerOptions& options,
                                     const MultilevelOptions& multilevel = {});

}  // namespace erythro
