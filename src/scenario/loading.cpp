#include "erythro/scenario/loading.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "erythro/core/error.hpp"
#include "erythro/core/limits.hpp"

namespace erythro {

MinimizerKind loading_minimizer_default(int /*dim*/) { return MinimizerKind::Newton; }

MinimizerOptions loading_minimizer_defaults(int /*dim*/) {
  MinimizerOptions o;
  o.lbfgs_memory = 20;
  o.force_tolerance = 1e-8;
  return o;
}

namespace {

// FIRE finishing a stalled Newton run gets at most this many iterations (a few minutes at N = 1922).
constexpr long kFallbackIterations = 200'000;

// a then b: evaluations, iterations and time summed, b's termination, both named in the message.
MinimizerSummary chain(const MinimizerSummary& a, MinimizerSummary b) {
  b.iterations += a.iterations;
  b.evaluations += a.evaluations;
  b.wall_s += a.wall_s;
  b.message = to_string(a.kind) + "+" + to_string(b.kind) + ": " + b.message;
  return b;
}

bool final_state(const MinimizerSummary& s) {
  return s.converged() || s.termination == Termination::Diverged || s.termination == Termination::Cancelled;
}

}  // namespace

MinimizerSummary minimize_loading(MinimizerKind kind, const EnergyModel& model, Eigen::VectorXd& x,
                                  const MinimizerOptions& options, bool start_with_lbfgs) {
  MinimizerSummary s;
  // lbfgs-newton makes the same approach itself.
  if (start_with_lbfgs && kind != MinimizerKind::Lbfgs && kind != MinimizerKind::Damped && kind != MinimizerKind::LbfgsNewton) {
    MinimizerOptions approach = options;
    approach.force_tolerance = std::max(options.force_tolerance, options.newton_switch_tolerance);
    const MinimizerSummary first = minimize(MinimizerKind::Lbfgs, model, x, approach);
    const bool done = first.converged() && approach.force_tolerance <= options.force_tolerance;
    if (done || first.termination == Termination::Diverged || first.termination == Termination::Cancelled) return first;
    s = chain(first, minimize(kind, model, x, options));
  } else {
    s = minimize(kind, model, x, options);
  }
  // Newton's preconditioner can fail to capture an indefinite, strongly non-quadratic state (seen
  // where the biconcave cell slips from under the probe, and with a contact 12 000 N/m stiff on the
  // 2D ring at N = 1600): FIRE, which needs neither a Hessian nor a line search, finishes then.
  if ((kind == MinimizerKind::Newton || kind == MinimizerKind::LbfgsNewton) && !final_state(s)) {
    MinimizerOptions fire = options;
    fire.max_iterations = std::min(options.max_iterations, kFallbackIterations);
    s = chain(s, minimize(MinimizerKind::Fire, model, x, fire));
  }
  return s;
}

std::vector<double> evenly_spaced_steps(double max_um, double step_um, std::string_view max_field,
                                        std::string_view step_field) {
  if (!(max_um > 0) || !std::isfinite(max_um))
    throw InputError(std::string(max_field), fmt::format("{} um", max_um), "a finite length > 0");
  if (!(step_um > 0) || !(step_um <= max_um))
    throw InputError(std::string(step_field), fmt::format("{} um", step_um),
                     fmt::format("a length in (0, {} = {} um]", max_field, max_um));
  const double steps = std::ceil(max_um / step_um - 1e-9);
  if (!(steps <= static_cast<double>(limits::kMaxLoadSteps)))
    throw InputError(std::string(step_field), fmt::format("{} um", step_um),
                     fmt::format("at most {} steps to {} = {} um ({:.3g} asked for): a step >= {:.3g} um",
                                 limits::kMaxLoadSteps, max_field, max_um, steps,
                                 max_um / static_cast<double>(limits::kMaxLoadSteps)));
  std::vector<double> s;
  const long count = std::lround(max_um / step_um);
  for (long k = 0; k <= count; ++k) s.push_back(std::min(max_um, static_cast<double>(k) * step_um));
  if (s.back() < max_um - 1e-12) s.push_back(max_um);
  return s;
}

}  // namespace erythro
