// lbfgs-newton: L-BFGS while the state is far from a minimum (cheap steps, no Hessian), Newton on
// exact Hessians once the max force is below newton_switch_tolerance (it reaches the minimum in a
// few tens of steps where L-BFGS creeps along soft modes for thousands: the spicule stages' tail,
// docs/performance.md, eighth part). A Newton phase that stops short (stagnated, no positive-
// definite shift, line search) is finished by L-BFGS from Newton's state, so the path never ends
// worse than L-BFGS's own.
#include <algorithm>
#include <chrono>
#include <optional>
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
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  // The run's tolerance in pN, as the phases' monitors compute theirs: what the summary and the
  // progress reports state, whichever phase is running.
  const double tolerance_pN = o.force_tolerance * (o.force_scale_pN > 0 ? o.force_scale_pN : model.force_scale());
  long iterations = 0, evaluations = 0, factorisations = 0;
  std::string path;
  // Each phase sees the budgets left and reports its progress numbered on from the phases before.
  MinimizerOptions phase = o;
  if (o.callback)
    phase.callback = [&](const MinimizerProgress& p) {
      MinimizerProgress q = p;
      q.iteration += iterations;
      q.evaluations += evaluations;
      q.force_tolerance = tolerance_pN;
      return o.callback(q);
    };
  // A limit the phases before have used up: no further phase starts.
  auto exhausted = [&]() -> std::optional<Termination> {
    if (iterations >= o.max_iterations) return Termination::MaxIterations;
    if (evaluations >= o.max_evaluations) return Termination::MaxEvaluations;
    if (o.max_wall_s > 0 && elapsed() >= o.max_wall_s) return Termination::TimeLimit;
    return std::nullopt;
  };
  auto run = [&](MinimizerKind kind, double tolerance) {
    phase.force_tolerance = tolerance;
    phase.max_iterations = o.max_iterations - iterations;
    phase.max_evaluations = o.max_evaluations - evaluations;
    if (o.max_wall_s > 0) phase.max_wall_s = std::max(1e-9, o.max_wall_s - elapsed());  // > 0: 0 would mean no limit
    MinimizerSummary s = kind == MinimizerKind::Lbfgs ? run_lbfgs(model, x, phase) : run_newton(model, x, phase);
    iterations += s.iterations;
    evaluations += s.evaluations;
    factorisations += s.factorisations;
    const bool handed_over = kind == MinimizerKind::Lbfgs && tolerance > o.force_tolerance && s.converged();
    path += fmt::format("{}{} {} it{}", path.empty() ? "" : ", ", to_string(kind), s.iterations,
                        handed_over ? fmt::format(" to {:g}", tolerance) : std::string());
    return s;
  };
  // The phase after `s`, or `s` itself with the limit that stops the path before it.
  auto next = [&](MinimizerSummary s, MinimizerKind kind) {
    if (const auto limit = exhausted()) {
      s.termination = *limit;
      s.message = to_string(*limit);
      return s;
    }
    return run(kind, o.force_tolerance);
  };
  const double handover = std::max(o.force_tolerance, o.newton_switch_tolerance);
  MinimizerSummary s = run(MinimizerKind::Lbfgs, handover);
  const bool approached = s.converged() && handover > o.force_tolerance;
  if (approached || !final_phase(s)) {
    s = next(std::move(s), MinimizerKind::Newton);
    if (!final_phase(s)) s = next(std::move(s), MinimizerKind::Lbfgs);
  }
  s.kind = MinimizerKind::LbfgsNewton;
  s.iterations = iterations;
  s.evaluations = evaluations;
  s.factorisations = factorisations;
  s.force_tolerance_abs = tolerance_pN;
  s.wall_s = elapsed();
  s.message = path + ": " + s.message;
  return s;
}

}  // namespace erythro::detail
