// lbfgs-newton: L-BFGS while the state is far from a minimum (cheap steps, no Hessian), Newton on
// exact Hessians once the max force is below newton_switch_tolerance (it reaches the minimum in a
// few tens of steps where L-BFGS creeps along soft modes for thousands: the spicule stages' tail,
// docs/performance.md, eighth part). A Newton phase that stops short (stagnated, no positive-
// definite shift, line search) is finished by L-BFGS from Newton's state, so the path never ends
// worse than L-BFGS's own.
#include <algorithm>
#include <chrono>
#include <string>

#include <fmt/format.h>

#include "monitor.hpp"

namespace erythro::detail {
namespace {

// A state the path stops at: converged to the run's tolerance, or a stop no further phase can cure.
bool final_phase(const MinimizerSummary& s) {
  switch (s.termination) {
    case Termination::Converged:
    case Termination::MaxIterations:
    case Termination::MaxEvaluations:
    case Termination::TimeLimit:
    case Termination::Diverged:
    case Termination::Cancelled: return true;
    case Termination::Stagnated:
    case Termination::LineSearchFailed: return false;
  }
  return true;
}

}  // namespace

MinimizerSummary run_lbfgs_newton(const EnergyModel& model, Eigen::VectorXd& x, const MinimizerOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  long iterations = 0, evaluations = 0, factorisations = 0;
  std::string path;
  // Each phase sees the budgets left and reports its progress numbered on from the phases before.
  MinimizerOptions phase = o;
  if (o.callback)
    phase.callback = [&](const MinimizerProgress& p) {
      MinimizerProgress q = p;
      q.iteration += iterations;
      q.evaluations += evaluations;
      return o.callback(q);
    };
  auto run = [&](MinimizerKind kind, double tolerance) {
    phase.force_tolerance = tolerance;
    phase.max_iterations = std::max(1L, o.max_iterations - iterations);
    phase.max_evaluations = std::max(1L, o.max_evaluations - evaluations);
    if (o.max_wall_s > 0)
      phase.max_wall_s = std::max(1e-3, o.max_wall_s - std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    MinimizerSummary s = kind == MinimizerKind::Lbfgs ? run_lbfgs(model, x, phase) : run_newton(model, x, phase);
    iterations += s.iterations;
    evaluations += s.evaluations;
    factorisations += s.factorisations;
    const bool handover = kind == MinimizerKind::Lbfgs && tolerance > o.force_tolerance && s.converged();
    path += fmt::format("{}{} {} it{}", path.empty() ? "" : ", ", to_string(kind), s.iterations,
                        handover ? fmt::format(" to {:g}", tolerance) : std::string());
    return s;
  };
  const double handover = std::max(o.force_tolerance, o.newton_switch_tolerance);
  MinimizerSummary s = run(MinimizerKind::Lbfgs, handover);
  const bool approached = s.converged() && handover > o.force_tolerance;
  if (approached || !final_phase(s)) {
    s = run(MinimizerKind::Newton, o.force_tolerance);
    if (!final_phase(s)) s = run(MinimizerKind::Lbfgs, o.force_tolerance);
  }
  s.kind = MinimizerKind::LbfgsNewton;
  s.iterations = iterations;
  s.evaluations = evaluations;
  s.factorisations = factorisations;
  s.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  s.message = path + ": " + s.message;
  return s;
}

}  // namespace erythro::detail
