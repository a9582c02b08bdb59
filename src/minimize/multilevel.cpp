#include "erythro/minimize/multilevel.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <string>

#include <fmt/format.h>

#include "erythro/core/error.hpp"
#include "monitor.hpp"

namespace erythro {

MultilevelLevel::MultilevelLevel(EnergyModel model, Prolongation to_finer, Eigen::VectorXd x)
    : model_(std::move(model)), shift_(nullptr), to_finer_(std::move(to_finer)), x_(std::move(x)) {
  if (model_.dim() != 3 || model_.num_particles() != to_finer_.coarse_n || x_.size() != model_.num_dofs())
    throw Error(fmt::format("MultilevelLevel: a 3D model of {} particles, a transfer from {} and a state of {} coordinates",
                            model_.num_particles(), to_finer_.coarse_n, x_.size()));
  auto shift = std::make_unique<LinearTerm>(model_.num_dofs());
  shift_ = shift.get();
  model_.add(std::move(shift));
}

void MultilevelOptions::validate() const {
  if (smoothing_iterations <= 0)
    throw InputError("multilevel smoothing_iterations", std::to_string(smoothing_iterations), "an integer > 0");
  if (!(coarse_tolerance > 0 && coarse_tolerance < 1))
    throw InputError("multilevel coarse_tolerance", fmt::format("{}", coarse_tolerance), "in (0, 1)");
  if (coarse_max_iterations <= 0)
    throw InputError("multilevel coarse_max_iterations", std::to_string(coarse_max_iterations), "an integer > 0");
  if (max_cycles < 0) throw InputError("multilevel max_cycles", std::to_string(max_cycles), "an integer >= 0");
}

namespace {

using Clock = std::chrono::steady_clock;

using detail::cspan;
using detail::mspan;

class Cycle {
 public:
  Cycle(MinimizerKind kind, std::vector<MultilevelLevel>& coarser, const MultilevelOptions& ml)
      : kind_(kind), coarser_(coarser), ml_(ml), level_iterations_(coarser.size() + 1, 0) {
    for (std::size_t i = 0; i <= coarser.size(); ++i) carry_.push_back(make_lbfgs_memory());
  }

  // Minimises level l's energy (model: the finest, or coarser_[l - 1].model()) from x with mo.
  MinimizerSummary solve(std::size_t l, const EnergyModel& model, Eigen::VectorXd& x, const MinimizerOptions& mo);

  long corrections = 0, rejected = 0;
  const std::vector<long>& level_iterations() const { return level_iterations_; }

 private:
  // One coarse correction of level l at x (energy e0); true when the line search took a step.
  bool correct(std::size_t l, const EnergyModel& model, Eigen::VectorXd& x, const MinimizerOptions& mo, double remaining_s);

  MinimizerKind kind_;
  std::vector<MultilevelLevel>& coarser_;
  const MultilevelOptions& ml_;
  std::vector<long> level_iterations_;
  std::vector<std::shared_ptr<LbfgsMemory>> carry_;  // per level: L-BFGS's pairs between its passes
};

MinimizerSummary Cycle::solve(std::size_t l, const EnergyModel& model, Eigen::VectorXd& x, const MinimizerOptions& mo) {
  const auto t0 = Clock::now();
  const bool has_coarser = l < coarser_.size();
  long its = 0, evs = 0;
  int rejected_here = 0;
  MinimizerSummary out;
  out.kind = kind_;
  for (int cycle = 0;; ++cycle) {
    const bool cycling = has_coarser && cycle < ml_.max_cycles && rejected_here < 2;
    MinimizerOptions step = mo;
    step.max_iterations = mo.max_iterations - its;
    step.max_evaluations = mo.max_evaluations - evs;
    double remaining_s = 0;
    if (mo.max_wall_s > 0) {
      remaining_s = mo.max_wall_s - std::chrono::duration<double>(Clock::now() - t0).count();
      step.max_wall_s = remaining_s;
    }
    if (step.max_iterations <= 0 || step.max_evaluations <= 0 || (mo.max_wall_s > 0 && remaining_s <= 0)) {
      out.termination = step.max_iterations <= 0 ? Termination::MaxIterations
                        : step.max_evaluations <= 0 ? Termination::MaxEvaluations : Termination::TimeLimit;
      break;
    }
    if (cycling) step.max_iterations = std::min(step.max_iterations, ml_.smoothing_iterations);
    // L-BFGS's pairs carried from one pass of the level to the next: a coarse correction or a
    // new shift moves the point, not the Hessian much (the shift's is zero).
    if (kind_ == MinimizerKind::Lbfgs) step.lbfgs_carry = carry_[l];
    if (mo.callback && mo.callback_every > 0) {
      // Called at the level's cumulative multiples of callback_every, as one minimisation would.
      const long offset = its;
      step.callback_every = 1;
      step.callback = [&mo, offset](const MinimizerProgress& p) {
        MinimizerProgress q = p;
        q.iteration += offset;
        return q.iteration % mo.callback_every != 0 || mo.callback(q);
      };
    }
    MinimizerSummary s = minimize(kind_, model, x, step);
    its += s.iterations;
    evs += s.evaluations;
    out = std::move(s);
    // Ran to its own end, or stopped for a reason other than the cycle's iteration cap.
    if (!cycling || out.termination != Termination::MaxIterations || its >= mo.max_iterations) break;
    if (!correct(l, model, x, mo, remaining_s)) ++rejected_here;
  }
  out.iterations = its;
  out.evaluations = evs;
  out.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  level_iterations_[l] += its;
  return out;
}

bool Cycle::correct(std::size_t l, const EnergyModel& model, Eigen::VectorXd& x, const MinimizerOptions& mo, double remaining_s) {
  MultilevelLevel& c = coarser_[l];
  const Prolongation& p = c.to_finer();
  Eigen::VectorXd g(x.size()), r(c.x().size()), gc(c.x().size());
  const double e0 = model.evaluate(cspan(x), mspan(g));
  p.apply_transpose(cspan(g), mspan(r));
  // The coarse gradient at its state, the current shift included; the new shift makes it r.
  (void)c.model().evaluate(cspan(c.x()), mspan(gc));
  Eigen::VectorXd shift = Eigen::Map<const Eigen::VectorXd>(c.shift().coefficients().data(), gc.size()) + r - gc;
  c.shift().set_coefficients(cspan(shift));
  const double tol = ml_.coarse_tolerance * c.model().max_particle_force(cspan(r));
  if (!(tol > 0) || !std::isfinite(e0)) {
    ++rejected;
    return false;
  }
  MinimizerOptions co = mo;
  co.callback = {};
  co.force_scale_pN = 1.0;
  co.force_tolerance = tol;
  co.max_iterations = ml_.coarse_max_iterations;
  co.max_evaluations = 2 * ml_.coarse_max_iterations;
  co.max_wall_s = mo.max_wall_s > 0 ? std::max(remaining_s, 1e-3) : 0.0;
  Eigen::VectorXd y = c.x();
  const MinimizerSummary sc = solve(l + 1, c.model(), y, co);
  if (sc.termination == Termination::Diverged || sc.termination == Termination::Cancelled) {
    ++rejected;
    return false;
  }
  const Eigen::VectorXd dy = y - c.x();
  Eigen::VectorXd d = p.apply(dy);
  const double slope = g.dot(d);
  if (!(slope < 0)) {
    ++rejected;
    return false;
  }
  Eigen::VectorXd trial(x.size());
  double alpha = 1.0;
  for (int k = 0; k < 8; ++k, alpha *= 0.5) {
    trial = x + alpha * d;
    const double e = model.evaluate(cspan(trial), {});
    if (std::isfinite(e) && e <= e0 + 1e-4 * alpha * slope) {
      x = trial;
      c.x() += alpha * dy;
      ++corrections;
      return true;
    }
  }
  ++rejected;
  return false;
}

}  // namespace

MinimizerSummary minimize_multilevel(MinimizerKind kind, const EnergyModel& model, Eigen::VectorXd& x,
                                     std::vector<MultilevelLevel>& coarser, const MinimizerOptions& options,
                                     const MultilevelOptions& multilevel) {
  options.validate();
  multilevel.validate();
  if (coarser.empty()) return minimize(kind, model, x, options);
  if (model.dim() != 3 || coarser.front().to_finer().fine_n() != model.num_particles() || x.size() != model.num_dofs())
    throw Error(fmt::format("minimize_multilevel: a 3D model of {} particles and {} coordinates, its next coarser level "
                            "transferring to {} particles",
                            model.num_particles(), x.size(), coarser.front().to_finer().fine_n()));
  for (std::size_t i = 1; i < coarser.size(); ++i)
    if (coarser[i].to_finer().fine_n() != coarser[i - 1].model().num_particles())
      throw Error(fmt::format("minimize_multilevel: level {} transfers to {} particles, the level above has {}", i + 1,
                              coarser[i].to_finer().fine_n(), coarser[i - 1].model().num_particles()));
  // Held particles are a boundary condition the coarse levels do not share: the level's
  // minimiser alone then.
  if (model.num_fixed() > 0) return minimize(kind, model, x, options);
  Cycle cycle(kind, coarser, multilevel);
  MinimizerSummary s = cycle.solve(0, model, x, options);
  std::string levels;
  for (std::size_t i = 1; i < cycle.level_iterations().size(); ++i)
    levels += fmt::format("{}{} at {}", i > 1 ? ", " : "", cycle.level_iterations()[i], coarser[i - 1].model().num_particles());
  s.message += fmt::format("{}multilevel: {} coarse corrections ({} rejected); coarse iterations {}", s.message.empty() ? "" : "; ",
                           cycle.corrections, cycle.rejected, levels);
  return s;
}

}  // namespace erythro
