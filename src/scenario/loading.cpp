#include "erythro/scenario/loading.hpp"

namespace erythro {

MinimizerKind loading_minimizer_default(int /*dim*/) { return MinimizerKind::Newton; }

MinimizerOptions loading_minimizer_defaults(int /*dim*/) {
  MinimizerOptions o;
  o.lbfgs_memory = 20;
  o.force_tolerance = 1e-8;
  return o;
}

MinimizerSummary minimize_loading(MinimizerKind kind, const EnergyModel& model, Eigen::VectorXd& x,
                                  const MinimizerOptions& options, bool start_with_lbfgs) {
  if (!start_with_lbfgs || kind == MinimizerKind::Lbfgs || kind == MinimizerKind::Damped)
    return minimize(kind, model, x, options);
  const MinimizerSummary first = minimize(MinimizerKind::Lbfgs, model, x, options);
  if (first.converged() || first.termination == Termination::Diverged || first.termination == Termination::Cancelled)
    return first;
  MinimizerSummary s = minimize(kind, model, x, options);
  s.iterations += first.iterations;
  s.evaluations += first.evaluations;
  s.wall_s += first.wall_s;
  s.message = "lbfgs+" + to_string(kind) + ": " + s.message;
  return s;
}

MinimizerOptions with_bending_force_scale(const EnergyModel& model, MinimizerOptions o) {
  if (o.force_scale_pN <= 0)
    for (std::size_t t = 0; t < model.num_terms(); ++t)
      if (model.term(t).name() == "bending" && model.term(t).characteristic_force() > 0)
        o.force_scale_pN = model.term(t).characteristic_force();
  return o;
}

}  // namespace erythro
