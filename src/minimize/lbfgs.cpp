// L-BFGS through LBFGS++ (Debian liblbfgspp-dev). LBFGS++'s own stopping test uses ||g|| relative
// to ||x||, which depends on where the origin is; it is switched off and erythro's max-particle-
// force test is applied at every evaluation instead (a point accepted there is a real evaluated
// point). Line-search failures restart the solver from the best point with a fresh history.
#include <cmath>
#include <stdexcept>

#include <LBFGS.h>

#include "monitor.hpp"

namespace erythro::detail {
namespace {

struct Stop {
  Termination reason;
};

}  // namespace

MinimizerSummary run_lbfgs(const EnergyModel& model, Eigen::VectorXd& x, const MinimizerOptions& o) {
  Monitor mon(MinimizerKind::Lbfgs, model, o);
  Eigen::VectorXd best_x = x;
  double best_energy = 0;
  long iteration = 0;
  bool first = true;
  // The objective: evaluates, applies the force test, tracks the best point. Stops by exception.
  auto objective = [&](const Eigen::VectorXd& xv, Eigen::VectorXd& grad) -> double {
    const double e = mon.evaluate(cspan(xv), mspan(grad));
    if (!std::isfinite(e) || !grad.allFinite()) {
      // A trial point of the line search left the region where the energy is defined (e.g. a
      // hinge folded flat): report a huge energy so the line search backtracks. The iterates
      // themselves only ever decrease the energy.
      grad.setZero();
      if (first) throw Stop{Termination::Diverged};
      return 1e300;
    }
    const double fmax = mon.max_force(cspan(grad));
    if (first) {
      mon.set_start_energy(e);
      first = false;
      best_energy = e;
      best_x = xv;
    }
    if (std::isfinite(e) && e <= best_energy) {
      best_energy = e;
      best_x = xv;
    }
    ++iteration;  // counts evaluations as iterations for the monitor's stagnation/limits
    if (auto t = mon.check(iteration, e, fmax, cspan(xv))) {
      if (*t == Termination::Converged) best_x = xv;
      if (*t == Termination::Diverged && std::isfinite(e)) {
        // A runaway trial point inside a line search is not a divergence of the iterate; let
        // the line search shrink it.
        return e;
      }
      throw Stop{*t};
    }
    return e;
  };
  LBFGSpp::LBFGSParam<double> param;
  param.m = o.lbfgs_memory;
  param.epsilon = 0;
  param.epsilon_rel = 0;
  param.past = 0;
  param.max_iterations = 0;
  param.max_linesearch = 40;
  param.linesearch = LBFGSpp::LBFGS_LINESEARCH_BACKTRACKING_STRONG_WOLFE;
  int restarts = 0;
  for (;;) {
    LBFGSpp::LBFGSSolver<double> solver(param);
    Eigen::VectorXd xv = best_x;
    double fx = 0;
    try {
      solver.minimize(objective, xv, fx);
      // With all its own tests off, LBFGS++ only returns early when the gradient is exactly zero.
      x = xv;
      return mon.finish(Termination::Converged, iteration, x);
    } catch (const Stop& s) {
      x = best_x;
      return mon.finish(s.reason, iteration, x);
    } catch (const std::exception& e) {
      // Line search failure (or s.y <= 0): restart from the best point.
      if (++restarts > o.lbfgs_max_restarts) {
        x = best_x;
        mon.set_message(std::string("L-BFGS line search failed ") + std::to_string(restarts) + " times: " + e.what());
        return mon.finish(Termination::LineSearchFailed, iteration, x);
      }
    }
  }
}

}  // namespace erythro::detail
