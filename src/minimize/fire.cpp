// FIRE 2.0 (Guenole, Noehring, Vaid, Houlle, Xie, Prakash, Bitzek, Comput. Mater. Sci. 175,
// 109584, 2020): semi-implicit Euler, mixing of velocity towards the force, adaptive dt, and the
// half-step correction on uphill motion. Unit mass.
#include <cmath>

#include "monitor.hpp"

namespace erythro::detail {

MinimizerSummary run_fire(const EnergyModel& model, Eigen::VectorXd& x, const MinimizerOptions& o) {
  Monitor mon(MinimizerKind::Fire, model, o);
  const Eigen::Index n = x.size();
  const int dim = model.dim();
  Eigen::VectorXd g(n), v = Eigen::VectorXd::Zero(n), step(n);
  const double dt0 = o.fire_dt0 > 0 ? o.fire_dt0 : initial_time_step(estimate_max_curvature(model, x));
  const double dt_max = o.fire_dt_max_factor * dt0, dt_min = o.fire_dt_min_factor * dt0;
  double dt = dt0, alpha = o.fire_alpha0;
  int n_positive = 0;
  double energy = 0, fmax = 0;
  if (auto t = mon.start(x, g, energy, fmax)) return mon.finish(*t, 0, x);
  for (long it = 1;; ++it) {
    // Force F = -g.
    const double power = -g.dot(v);
    if (power > 0) {
      if (++n_positive > o.fire_n_delay) {
        dt = std::min(dt * o.fire_f_inc, dt_max);
        alpha *= o.fire_f_alpha;
      }
    } else {
      n_positive = 0;
      if (it > o.fire_n_delay) {
        dt = std::max(dt * o.fire_f_dec, dt_min);
        alpha = o.fire_alpha0;
      }
      x.noalias() -= 0.5 * dt * v;  // step back half a step
      v.setZero();
    }
    // Semi-implicit Euler with mixing.
    v.noalias() -= dt * g;
    const double gnorm = g.norm();
    if (gnorm > 0) {
      const double vnorm = v.norm();
      v = (1 - alpha) * v - (alpha * vnorm / gnorm) * g;
    }
    step.noalias() = dt * v;
    const double dmax = max_particle_norm(dim, step);
    if (dmax > o.max_displacement_um) step *= o.max_displacement_um / dmax;
    x.noalias() += step;
    energy = mon.evaluate(cspan(x), mspan(g));
    fmax = mon.max_force(cspan(g));
    if (auto t = mon.check(it, energy, fmax, cspan(x))) return mon.finish(*t, it, x);
  }
}

}  // namespace erythro::detail
