#include "erythro/minimize/minimizer.hpp"

#include <atomic>

#include <cmath>
#include <random>

#include <fmt/format.h>

#include "erythro/core/error.hpp"
#include "monitor.hpp"

namespace erythro {

std::string to_string(MinimizerKind kind) {
  switch (kind) {
    case MinimizerKind::Fire: return "fire";
    case MinimizerKind::Lbfgs: return "lbfgs";
    case MinimizerKind::Damped: return "damped";
    case MinimizerKind::Newton: return "newton";
    case MinimizerKind::LbfgsNewton: return "lbfgs-newton";
  }
  return "?";
}

MinimizerKind parse_minimizer(const std::string& text, const std::string& field) {
  if (text == "fire") return MinimizerKind::Fire;
  if (text == "lbfgs") return MinimizerKind::Lbfgs;
  if (text == "damped") return MinimizerKind::Damped;
  if (text == "newton") return MinimizerKind::Newton;
  if (text == "lbfgs-newton") return MinimizerKind::LbfgsNewton;
  throw InputError(field, "\"" + text + "\"",
                   "one of fire (FIRE 2.0), lbfgs (L-BFGS), damped (thesis damped dynamics), newton (trust-region Newton on exact Hessians), "
                   "lbfgs-newton (L-BFGS, then Newton near the minimum)");
}

std::string to_string(Termination t) {
  switch (t) {
    case Termination::Converged: return "converged";
    case Termination::MaxIterations: return "max_iterations";
    case Termination::MaxEvaluations: return "max_evaluations";
    case Termination::TimeLimit: return "time_limit";
    case Termination::Stagnated: return "stagnated";
    case Termination::Diverged: return "diverged";
    case Termination::LineSearchFailed: return "line_search_failed";
    case Termination::Cancelled: return "cancelled";
  }
  return "?";
}

void MinimizerOptions::validate() const {
  auto positive = [](double v, const char* field, const char* what) {
    if (!(v > 0) || !std::isfinite(v)) throw InputError(field, fmt::format("{}", v), what);
  };
  auto non_negative = [](double v, const char* field, const char* what) {
    if (!(v >= 0) || !std::isfinite(v)) throw InputError(field, fmt::format("{}", v), what);
  };
  positive(force_tolerance, "force_tolerance", "a finite number > 0 (relative to the force scale)");
  non_negative(force_scale_pN, "force_scale", "a force >= 0 pN (0 = from the energy terms)");
  if (max_iterations <= 0) throw InputError("max_iterations", std::to_string(max_iterations), "an integer > 0");
  if (max_evaluations <= 0) throw InputError("max_evaluations", std::to_string(max_evaluations), "an integer > 0");
  non_negative(max_wall_s, "max_wall_s", "seconds >= 0 (0 = no limit)");
  if (stagnation_window < 0) throw InputError("stagnation_window", std::to_string(stagnation_window), "an integer >= 0");
  positive(max_displacement_um, "max_displacement", "a length > 0 um");
  if (!(divergence_factor > 1)) throw InputError("divergence_factor", fmt::format("{}", divergence_factor), "a number > 1");
  non_negative(fire_dt0, "fire_dt0", ">= 0 (0 = automatic)");
  if (!(fire_dt_max_factor >= 1)) throw InputError("fire_dt_max_factor", fmt::format("{}", fire_dt_max_factor), ">= 1");
  if (!(fire_dt_min_factor > 0 && fire_dt_min_factor <= 1))
    throw InputError("fire_dt_min_factor", fmt::format("{}", fire_dt_min_factor), "in (0, 1]");
  if (!(fire_alpha0 > 0 && fire_alpha0 < 1)) throw InputError("fire_alpha0", fmt::format("{}", fire_alpha0), "in (0, 1)");
  if (!(fire_f_alpha > 0 && fire_f_alpha <= 1)) throw InputError("fire_f_alpha", fmt::format("{}", fire_f_alpha), "in (0, 1]");
  if (!(fire_f_inc >= 1)) throw InputError("fire_f_inc", fmt::format("{}", fire_f_inc), ">= 1");
  if (!(fire_f_dec > 0 && fire_f_dec < 1)) throw InputError("fire_f_dec", fmt::format("{}", fire_f_dec), "in (0, 1)");
  if (fire_n_delay < 0) throw InputError("fire_n_delay", std::to_string(fire_n_delay), ">= 0");
  if (!(damped_c > 0 && damped_c < 1)) throw InputError("damped_c", fmt::format("{}", damped_c), "a damping factor in (0, 1)");
  positive(damped_mass, "damped_mass", "> 0");
  non_negative(damped_dt0, "damped_dt0", ">= 0 (0 = automatic)");
  if (!(damped_dt_max_factor >= 1)) throw InputError("damped_dt_max_factor", fmt::format("{}", damped_dt_max_factor), ">= 1");
  if (newton_cg_max_iterations < 1)
    throw InputError("newton_cg_max_iterations", std::to_string(newton_cg_max_iterations), ">= 1");
  positive(newton_fd_step_um, "newton_fd_step_um", "> 0 (um)");
  if (newton_stagnation_window < 1)
    throw InputError("newton_stagnation_window", std::to_string(newton_stagnation_window), ">= 1");
  if (!(newton_switch_tolerance > 0 && newton_switch_tolerance <= 1))
    throw InputError("newton_switch_tolerance", fmt::format("{}", newton_switch_tolerance), "in (0, 1] (relative, like force_tolerance)");
  non_negative(newton_max_displacement_um, "newton_max_displacement_um", ">= 0 (um; 0 = no cap)");
  if (newton_refactor_cg < 1) throw InputError("newton_refactor_cg", std::to_string(newton_refactor_cg), ">= 1");
  if (newton_rebuild_every < 0) throw InputError("newton_rebuild_every", std::to_string(newton_rebuild_every), ">= 0");
  if (!(damped_dt_growth >= 1)) throw InputError("damped_dt_growth", fmt::format("{}", damped_dt_growth), ">= 1");
  if (lbfgs_memory < 1) throw InputError("lbfgs_memory", std::to_string(lbfgs_memory), "an integer >= 1");
  if (lbfgs_max_restarts < 0) throw InputError("lbfgs_max_restarts", std::to_string(lbfgs_max_restarts), ">= 0");
  if (callback_every < 0) throw InputError("callback_every", std::to_string(callback_every), ">= 0");
}

namespace {
std::atomic<long> g_minimizations{0};
}  // namespace

long minimizations_started() { return g_minimizations.load(std::memory_order_relaxed); }

MinimizerSummary minimize(MinimizerKind kind, const EnergyModel& model, Eigen::VectorXd& x, const MinimizerOptions& options) {
  options.validate();
  if (x.size() != model.num_dofs())
    throw Error(fmt::format("minimize: {} coordinates given for a model of {} degrees of freedom", x.size(), model.num_dofs()));
  g_minimizations.fetch_add(1, std::memory_order_relaxed);
  switch (kind) {
    case MinimizerKind::Fire: return detail::run_fire(model, x, options);
    case MinimizerKind::Lbfgs: return detail::run_lbfgs(model, x, options);
    case MinimizerKind::Damped: return detail::run_damped(model, x, options);
    case MinimizerKind::Newton: return detail::run_newton(model, x, options);
    case MinimizerKind::LbfgsNewton: return detail::run_lbfgs_newton(model, x, options);
  }
  throw Error("minimize: unknown minimiser");
}

double estimate_max_curvature(const EnergyModel& model, const Eigen::VectorXd& x, int iterations) {
  const Eigen::Index n = x.size();
  std::mt19937 rng(12345);
  std::normal_distribution<double> normal;
  Eigen::VectorXd v(n), g0(n), g1(n), xp(n);
  for (Eigen::Index i = 0; i < n; ++i) v[i] = normal(rng);
  v.normalize();
  model.evaluate(detail::cspan(x), detail::mspan(g0));
  const double scale = std::max(1.0, x.cwiseAbs().maxCoeff());
  const double eps = 1e-7 * scale;
  double lambda = 0;
  for (int k = 0; k < iterations; ++k) {
    xp = x + eps * v;
    model.evaluate(detail::cspan(xp), detail::mspan(g1));
    Eigen::VectorXd hv = (g1 - g0) / eps;
    const double norm = hv.norm();
    if (!(norm > 0) || !std::isfinite(norm)) break;
    lambda = v.dot(hv);
    v = hv / norm;
  }
  return std::abs(lambda);
}

}  // namespace erythro
