// The thesis's minimiser (Sec. 3.2.1, Eqs. 3.2-3.3): damped Newtonian dynamics
//   v(t+dt) = c v(t) + a(t) dt,  s(t+dt) = s(t) + v(t+dt) dt,  a = F/m,
// with the time step increased as the run proceeds (the thesis raised dt near equilibrium).
// Kept for fidelity and for timing against FIRE and L-BFGS.
#include <cmath>

#include "monitor.hpp"

namespace erythro::detail {

MinimizerSummary run_damped(const EnergyModel& model, Eigen::VectorXd& x, const MinimizerOptions& o) {
  Monitor mon(MinimizerKind::Damped, model, o);
  const Eigen::Index n = x.size();
  const int dim = model.dim();
  Eigen::VectorXd g(n), v = Eigen::VectorXd::Zero(n), step(n);
  const double lambda = estimate_max_curvature(model, x) / o.damped_mass;
  const double dt_stable = lambda > 0 ? 1.9 / std::sqrt(lambda) : 1e300;
  double dt = o.damped_dt0 > 0 ? o.damped_dt0 : initial_time_step(lambda);
  const double dt_max = std::min(o.damped_dt_max_factor * dt, dt_stable);
  double energy = 0, fmax = 0;
  if (auto t = mon.start(x, g, energy, fmax)) return mon.finish(*t, 0, x);
  for (long it = 1;; ++it) {
    v = o.damped_c * v - (dt / o.damped_mass) * g;
    step.noalias() = dt * v;
    const double dmax = max_particle_norm(dim, step);
    if (dmax > o.max_displacement_um) step *= o.max_displacement_um / dmax;
    x.noalias() += step;
    dt = std::min(dt * o.damped_dt_growth, dt_max);
    energy = mon.evaluate(cspan(x), mspan(g));
    fmax = mon.max_force(cspan(g));
    if (auto t = mon.check(it, energy, fmax, cspan(x))) return mon.finish(*t, it, x);
  }
}

}  // namespace erythro::detail
