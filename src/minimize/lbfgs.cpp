// L-BFGS: LBFGS++'s algorithm (Debian liblbfgspp-dev) on erythro's fused vector passes. LBFGS++'s
// own stopping test uses ||g|| relative to ||x||, which depends on where the origin is; it is
// switched off and erythro's max-particle-force test is applied at every evaluation instead (a
// point accepted there is a real evaluated point). Line-search failures restart the solver from
// the best point with a fresh history. Given a carry (MinimizerOptions::lbfgs_carry), the first
// direction comes from the pairs the last call left, and the call leaves its own there.
#include <algorithm>
#include <cmath>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>

#include "lbfgs_passes.hpp"
#include "monitor.hpp"

namespace erythro {

struct LbfgsMemory {
  std::optional<detail::LbfgsHistory> history;
};

std::shared_ptr<LbfgsMemory> make_lbfgs_memory() { return std::make_shared<LbfgsMemory>(); }

}  // namespace erythro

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
  const Eigen::Index n = x.size();
  const auto nn = static_cast<std::size_t>(n);
  LbfgsPasses passes(n);
  // The objective: evaluates, applies the force test, tracks the best point. Stops by exception.
  auto objective = [&](const double* xp, double* gp) -> double {
    const std::span<const double> xv(xp, nn);
    const std::span<double> grad(gp, nn);
    const double e = mon.evaluate(xv, grad);
    if (!std::isfinite(e) || !Eigen::Map<const Eigen::VectorXd>(gp, n).allFinite()) {
      // A trial point of the line search left the region where the energy is defined (e.g. a
      // hinge folded flat): report a huge energy so the line search backtracks. The iterates
      // themselves only ever decrease the energy.
      std::fill(grad.begin(), grad.end(), 0.0);
      if (first) throw Stop{Termination::Diverged};
      return 1e300;
    }
    const double fmax = mon.max_force(grad);
    if (first) {
      mon.set_start_energy(e);
      first = false;
      best_energy = e;
      passes.copy(best_x.data(), xp);
    } else if (std::isfinite(e) && e <= best_energy) {
      best_energy = e;
      passes.copy(best_x.data(), xp);
    }
    ++iteration;  // counts evaluations as iterations for the monitor's stagnation/limits
    if (auto t = mon.check(iteration, e, fmax, xv)) {
      if (*t == Termination::Converged) passes.copy(best_x.data(), xp);
      if (*t == Termination::Diverged && std::isfinite(e)) {
        // A runaway trial point inside a line search is not a divergence of the iterate; let
        // the line search shrink it.
        return e;
      }
      throw Stop{*t};
    }
    return e;
  };
  // LBFGS++'s solver and its strong-Wolfe backtracking line search (LBFGSSolver::minimize,
  // LineSearchBacktracking; Debian 12's liblbfgspp-dev 0.1.0), step for step, on erythro's fused
  // vector passes (lbfgs_passes.hpp): the same iterates, bit for bit, up to 2730 particles (one
  // block of the passes' sums); blocked, threaded sums beyond. Its own tests stay off (gradient
  // norm only when exactly zero), as before. Line-search failures restart from the best point.
  constexpr double kFtol = 1e-4, kWolfe = 0.9, kMinStep = 1e-20, kMaxStep = 1e20, kDec = 0.5, kInc = 2.1;
  constexpr int kMaxLinesearch = 40;
  std::optional<LbfgsHistory> own;
  LbfgsMemory* carry = o.lbfgs_carry.get();
  if (carry && (!carry->history || carry->history->size() != n || carry->history->memory() != o.lbfgs_memory))
    carry->history.emplace(n, o.lbfgs_memory);
  if (!carry) own.emplace(n, o.lbfgs_memory);
  LbfgsHistory& history = carry ? *carry->history : *own;
  bool resume = carry && history.pairs() > 0;  // the first direction from the carried pairs
  Eigen::VectorXd xa(n), xb(n), ga(n), gb(n), drt(n);
  int restarts = 0;
  for (;;) {
    double* xc = xa.data();  // the iterate
    double* gc = ga.data();  // its gradient
    double* xt = xb.data();  // the line search's trial point
    double* gt = gb.data();
    if (!resume) history.clear();
    try {
      passes.copy(xc, best_x.data());
      double fx = objective(xc, gc);
      auto [dd, dg_init] = passes.negate(drt.data(), gc);
      if (dd <= 0) {
        x = xa;  // (xc is xa's storage here)
        return mon.finish(Termination::Converged, iteration, x);
      }
      double step = 1.0 / std::sqrt(dd);
      if (resume) {
        resume = false;
        const double dg = history.direction(passes, drt.data(), gc);
        if (dg < 0) {
          dg_init = dg;
          step = 1.0;
        } else {
          history.clear();
          (void)passes.negate(drt.data(), gc);
        }
      }
      for (;;) {
        // Line search from xc along drt (LineSearchBacktracking, strong Wolfe).
        if (step <= 0) throw std::invalid_argument("'step' must be positive");
        if (dg_init > 0) throw std::logic_error("the moving direction increases the objective function value");
        const double fx_init = fx, test_decr = kFtol * dg_init;
        int iter = 0;
        for (; iter < kMaxLinesearch; ++iter) {
          passes.step(xt, xc, step, drt.data());
          fx = objective(xt, gt);
          double width;
          if (fx > fx_init + step * test_decr || fx != fx) {
            width = kDec;
          } else {
            const double dg = passes.dot(gt, drt.data());
            if (dg < kWolfe * dg_init) {
              width = kInc;
            } else if (dg > -kWolfe * dg_init) {
              width = kDec;
            } else {
              break;  // strong Wolfe conditions met
            }
          }
          if (step < kMinStep) throw std::runtime_error("the line search step became smaller than the minimum value allowed");
          if (step > kMaxStep) throw std::runtime_error("the line search step became larger than the maximum value allowed");
          step *= width;
        }
        if (iter >= kMaxLinesearch) throw std::runtime_error("the line search routine reached the maximum number of iterations");
        // The correction pair, the new iterate, its direction and g . drt.
        const double gg = history.add(passes, xt, xc, gt, gc);
        std::swap(xc, xt);
        std::swap(gc, gt);
        if (gg <= 0) {
          x = Eigen::Map<const Eigen::VectorXd>(xc, n);
          return mon.finish(Termination::Converged, iteration, x);
        }
        dg_init = history.direction(passes, drt.data(), gc);
        step = 1.0;
      }
    } catch (const Stop& stop) {
      x = best_x;
      return mon.finish(stop.reason, iteration, x);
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
