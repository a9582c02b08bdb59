#pragma once
// Bookkeeping shared by the minimisers: evaluation counting, the force test, divergence,
// stagnation, time limit and the progress callback.
#include <chrono>
#include <cmath>
#include <optional>

#include "erythro/core/interrupt.hpp"
#include "erythro/minimize/minimizer.hpp"

namespace erythro::detail {

class Monitor {
 public:
  Monitor(MinimizerKind kind, const EnergyModel& model, const MinimizerOptions& options)
      : model_(model), options_(options), start_(std::chrono::steady_clock::now()) {
    summary_.kind = kind;
    const double scale = options.force_scale_pN > 0 ? options.force_scale_pN : model.force_scale();
    tolerance_ = options.force_tolerance * scale;
    summary_.force_tolerance_abs = tolerance_;
    energy_ceiling_base_ = scale * 1.0;  // pN * um
  }

  double tolerance() const { return tolerance_; }
  long evaluations() const { return summary_.evaluations; }

  double evaluate(std::span<const double> x, std::span<double> grad) {
    ++summary_.evaluations;
    return model_.evaluate(x, grad);
  }
  // Evaluations made outside evaluate() (e.g. finite-difference Hessian products).
  void count_evaluations(long k) { summary_.evaluations += k; }
  double max_force(std::span<const double> grad) const { return model_.max_particle_force(grad); }

  void set_start_energy(double e) { ceiling_ = options_.divergence_factor * std::max(std::abs(e), energy_ceiling_base_); }

  // Evaluates the starting point (energy, gradient g, max force) and sets the divergence ceiling;
  // returns a termination if the start is already final (converged, or not finite).
  std::optional<Termination> start(const Eigen::VectorXd& x, Eigen::VectorXd& g, double& energy, double& fmax) {
    energy = evaluate({x.data(), static_cast<std::size_t>(x.size())}, {g.data(), static_cast<std::size_t>(g.size())});
    set_start_energy(energy);
    fmax = max_force({g.data(), static_cast<std::size_t>(g.size())});
    return check(0, energy, fmax, {x.data(), static_cast<std::size_t>(x.size())});
  }

  // After each iteration. Returns a termination reason, or nullopt to go on.
  std::optional<Termination> check(long iteration, double energy, double fmax, std::span<const double> x) {
    summary_.iterations = iteration;
    if (!std::isfinite(energy) || !std::isfinite(fmax)) {
      message_ = "energy or force became NaN/Inf";
      return Termination::Diverged;
    }
    if (energy > ceiling_) {
      message_ = "energy ran away (above " + std::to_string(ceiling_) + " pN*um)";
      return Termination::Diverged;
    }
    if (fmax < tolerance_) return Termination::Converged;
    if (interrupt_requested()) return interrupted();
    if (fmax < 0.99 * best_force_) {
      best_force_ = fmax;
      best_iteration_ = iteration;
    } else if (options_.stagnation_window > 0 && iteration - best_iteration_ > options_.stagnation_window) {
      message_ = "max force has not dropped by 1% in " + std::to_string(options_.stagnation_window) + " iterations";
      return Termination::Stagnated;
    }
    if (iteration >= options_.max_iterations) return Termination::MaxIterations;
    if (summary_.evaluations >= options_.max_evaluations) return Termination::MaxEvaluations;
    if (options_.callback && options_.callback_every > 0 && iteration % options_.callback_every == 0) {
      MinimizerProgress p{iteration, summary_.evaluations, energy, fmax, tolerance_, x};
      if (!options_.callback(p)) return Termination::Cancelled;
    }
    if (options_.max_wall_s > 0 && (iteration & 63) == 0 && elapsed() > options_.max_wall_s) return Termination::TimeLimit;
    return std::nullopt;
  }

  // The iteration, evaluation and wall-time limits alone (after a step that was not taken).
  std::optional<Termination> check_limits(long iteration) {
    summary_.iterations = iteration;
    if (interrupt_requested()) return interrupted();
    if (iteration >= options_.max_iterations) return Termination::MaxIterations;
    if (summary_.evaluations >= options_.max_evaluations) return Termination::MaxEvaluations;
    if (options_.max_wall_s > 0 && elapsed() > options_.max_wall_s) return Termination::TimeLimit;
    return std::nullopt;
  }

  void set_message(std::string m) { message_ = std::move(m); }

  // A stop asked for from outside (core/interrupt.hpp).
  Termination interrupted() {
    message_ = "interrupted";
    return Termination::Cancelled;
  }

  MinimizerSummary finish(Termination t, long iteration, const Eigen::VectorXd& x) {
    summary_.termination = t;
    summary_.iterations = iteration;
    summary_.term_energy.assign(model_.num_terms(), 0.0);
    Eigen::VectorXd g(x.size());
    summary_.energy = model_.evaluate({x.data(), static_cast<std::size_t>(x.size())},
                                      {g.data(), static_cast<std::size_t>(g.size())}, summary_.term_energy);
    summary_.max_force = model_.max_particle_force({g.data(), static_cast<std::size_t>(g.size())});
    summary_.wall_s = elapsed();
    if (message_.empty()) message_ = to_string(t);
    summary_.message = message_;
    return summary_;
  }

  double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  const EnergyModel& model_;
  const MinimizerOptions& options_;
  std::chrono::steady_clock::time_point start_;
  MinimizerSummary summary_;
  std::string message_;
  double tolerance_ = 0;
  double ceiling_ = 1e300;
  double energy_ceiling_base_ = 0;
  double best_force_ = 1e300;
  long best_iteration_ = 0;
};

inline std::span<const double> cspan(const Eigen::VectorXd& v) { return {v.data(), static_cast<std::size_t>(v.size())}; }
inline std::span<double> mspan(Eigen::VectorXd& v) { return {v.data(), static_cast<std::size_t>(v.size())}; }

// Default initial time step (unit mass) from the largest Hessian eigenvalue: 0.1 / sqrt(lambda).
inline double initial_time_step(double lambda_max) { return lambda_max > 0 ? 0.1 / std::sqrt(lambda_max) : 1e-3; }

// Largest per-particle displacement of a step vector.
inline double max_particle_norm(int dim, const Eigen::VectorXd& d) {
  double worst = 0;
  const Eigen::Index n = d.size() / dim;
  for (Eigen::Index i = 0; i < n; ++i) worst = std::max(worst, d.segment(dim * i, dim).squaredNorm());
  return std::sqrt(worst);
}

MinimizerSummary run_fire(const EnergyModel& model, Eigen::VectorXd& x, const MinimizerOptions& o);
MinimizerSummary run_lbfgs(const EnergyModel& model, Eigen::VectorXd& x, const MinimizerOptions& o);
MinimizerSummary run_damped(const EnergyModel& model, Eigen::VectorXd& x, const MinimizerOptions& o);
MinimizerSummary run_newton(const EnergyModel& model, Eigen::VectorXd& x, const MinimizerOptions& o);
MinimizerSummary run_lbfgs_newton(const EnergyModel& model, Eigen::VectorXd& x, const MinimizerOptions& o);

}  // namespace erythro::detail
