#pragma once
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "erythro/energy/energy_model.hpp"

namespace erythro {

// LbfgsNewton: L-BFGS down to newton_switch_tolerance, then Newton to the run's tolerance (and
// L-BFGS again if Newton stops short; src/minimize/lbfgs_newton.cpp).
enum class MinimizerKind { Fire, Lbfgs, Damped, Newton, LbfgsNewton };
std::string to_string(MinimizerKind kind);
// "fire", "lbfgs", "damped", "newton", "lbfgs-newton"; throws InputError(field, text, allowed).
MinimizerKind parse_minimizer(const std::string& text, const std::string& field = "minimizer");

enum class Termination {
  Converged,         // max particle force below the tolerance
  MaxIterations,
  MaxEvaluations,
  TimeLimit,
  Stagnated,         // no progress in the force over stagnation_window iterations
  Diverged,          // NaN/Inf energy or force, or runaway energy
  LineSearchFailed,  // L-BFGS: repeated line-search failures after restarts
  Cancelled,         // the callback asked to stop
};
std::string to_string(Termination t);

// What the progress callback sees (every callback_every iterations).
struct MinimizerProgress {
  long iteration = 0;
  long evaluations = 0;
  double energy = 0;          // pN*um
  double max_force = 0;       // pN
  double force_tolerance = 0; // pN
  std::span<const double> x;  // current positions, um
};
// Return false to cancel the minimisation.
using MinimizerCallback = std::function<bool(const MinimizerProgress&)>;

// Newton's sparse Cholesky factorisation (its symbolic analysis and its last numeric factor),
// kept between minimisations of the same model structure (the steps of a loading sweep) so that
// it is renewed only when it stops paying. Opaque.
struct NewtonCache;
std::shared_ptr<NewtonCache> make_newton_cache();

// L-BFGS's correction pairs, kept between minimisations of the same unknowns whose Hessian stays
// close (the multilevel cycle's smoothing passes, minimize/multilevel.hpp): a call given one
// starts along the direction of the pairs the last call left (if their size and memory match)
// instead of a steepest-descent step, and leaves its own. Opaque; one minimisation at a time.
struct LbfgsMemory;
std::shared_ptr<LbfgsMemory> make_lbfgs_memory();

// Options shared by all minimisers, with defaults. validate() throws InputError naming the field.
struct MinimizerOptions {
  // Convergence: max_i |F_i| < force_tolerance * force_scale_pN.
  double force_tolerance = 1e-6;   // relative, > 0
  double force_scale_pN = 0;       // pN; 0 = EnergyModel::force_scale() (the terms' characteristic forces)
  long max_iterations = 2'000'000; // > 0
  long max_evaluations = 4'000'000;// > 0
  double max_wall_s = 0;           // s; 0 = no limit
  // Stagnation: stop when the smallest max-force seen has not dropped by 1% within this many
  // iterations (0 = off).
  long stagnation_window = 20'000;
  // Cap on any particle's displacement per step, um (FIRE and damped dynamics; L-BFGS caps the
  // line-search step so that its first trial moves no particle further).
  double max_displacement_um = 0.02;
  // Divergence: energy above divergence_factor * max(E_start, force_scale * 1 um).
  double divergence_factor = 1e6;

  // FIRE 2.0 (Guenole et al. 2020). dt in units where particle mass = 1 (energy-minimisation time).
  double fire_dt0 = 0;             // 0 = 0.1 / sqrt(lambda_max), lambda_max by power iteration
  double fire_dt_max_factor = 10;  // dt_max = factor * dt0
  double fire_dt_min_factor = 0.02;
  double fire_alpha0 = 0.25;
  double fire_f_alpha = 0.99;
  double fire_f_inc = 1.1;
  double fire_f_dec = 0.5;
  int fire_n_delay = 20;

  // Thesis damped dynamics (Eqs. 3.2-3.3): v <- c v + (F/m) dt; x <- x + v dt, with dt growing
  // geometrically from dt0 to dt_max as the run proceeds.
  double damped_c = 0.9;           // in (0, 1)
  double damped_mass = 1.0;        // > 0
  double damped_dt0 = 0;           // 0 = 0.1 / sqrt(lambda_max / m)
  double damped_dt_max_factor = 10; // dt_max = factor * dt0 (capped for stability at 1.9 / sqrt(lambda_max/m))
  double damped_dt_growth = 1.0005; // per iteration, >= 1

  // L-BFGS (LBFGS++).
  int lbfgs_memory = 10;
  int lbfgs_max_restarts = 50;
  std::shared_ptr<LbfgsMemory> lbfgs_carry;  // null (the default): every call starts afresh

  // Newton (newton.cpp): conjugate-gradient iterations per step; the finite-difference step (um)
  // of the CG products while a factorisation is reused, and of the second derivatives of a term
  // that supplies none (EnergyTerm::add_hessian); the CG iterations of a step above which the
  // Hessian is assembled and factorised anew at the next iterate (>= 1); and a forced renewal every
  // so many steps (0 = only by the CG count).
  int newton_cg_max_iterations = 200;
  double newton_fd_step_um = 1e-6;
  int newton_refactor_cg = 20;
  // Longest particle displacement of one Newton step, um (> 0), or 0 for none: the trust region
  // alone (the default; measured faster from the sphere). The loading engine sets it to
  // max_displacement_um, so that a probe or bead cannot be passed through in one step.
  double newton_max_displacement_um = 0;
  int newton_rebuild_every = 0;
  // Newton steps without a 1% drop of the max force before it stops as Stagnated (it replaces
  // stagnation_window, which counts the much cheaper first-order iterations).
  long newton_stagnation_window = 1000;
  std::shared_ptr<NewtonCache> newton_cache;  // null: a fresh factorisation per call
  // Relative force tolerance (in (0, 1], like force_tolerance) at which lbfgs-newton, and the
  // loading steps' L-BFGS approach (minimize_loading), hand over from L-BFGS to Newton. Measured
  // at 1e-4 (docs/performance.md): the adhesion of T4.1-3D at N = 1922, L-BFGS to 1e-8 then Newton
  // 4062 iterations and 0.88 s, to 1e-4 then Newton 507 and 0.18 s (1e-5 0.24 s, 1e-6 0.35 s), the
  // same energy to 1e-15; the echinocyte stages at N = 1922, three seeds, 1e-4 against 3e-5 and
  // 1e-5: the fastest in 7 of 9, the same spicules as L-BFGS alone in all (1e-3 put one on another
  // branch).
  double newton_switch_tolerance = 1e-4;

  long callback_every = 200;
  MinimizerCallback callback;

  void validate() const;
};

struct MinimizerSummary {
  MinimizerKind kind = MinimizerKind::Fire;
  Termination termination = Termination::MaxIterations;
  std::string message;
  long iterations = 0;  // steps; for L-BFGS every evaluation (line-search trials included) counts
  long evaluations = 0;
  long factorisations = 0;             // Newton: sparse Cholesky factorisations (its costliest step)
  double energy = 0;                   // pN*um
  std::vector<double> term_energy;     // pN*um, per EnergyModel term
  double max_force = 0;                // pN
  double force_tolerance_abs = 0;      // pN
  double wall_s = 0;
  bool converged() const { return termination == Termination::Converged; }
};

// Minimises model's energy from x (updated in place). Never throws for numerical trouble:
// divergence, stagnation and limits are reported in the summary.
// How many minimisations this process has started (every minimiser, through minimize()): the CLI
// tells an input refused before any computation (exit 2) from an error found by it (exit 1).
long minimizations_started();

MinimizerSummary minimize(MinimizerKind kind, const EnergyModel& model, Eigen::VectorXd& x,
                          const MinimizerOptions& options);

// Largest eigenvalue (per unit mass) of the energy Hessian at x, by power iteration with
// finite-difference Hessian-vector products. Used to choose stable time steps.
double estimate_max_curvature(const EnergyModel& model, const Eigen::VectorXd& x, int iterations = 30);

}  // namespace erythro
