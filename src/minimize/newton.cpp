// Truncated Newton (Newton-CG with a line search, Nocedal & Wright, Numerical Optimization,
// Alg. 7.1). Each step solves H p = -g by preconditioned conjugate gradients (Steihaug: stop at
// negative curvature) with exact Hessian-vector products by forward differences of the full
// gradient, so global penalties (volume, section area) enter exactly. The preconditioner is a
// sparse LDL^T factorisation (Eigen SimplicialLDLT) of the local terms' Hessian, assembled by
// finite differences over a distance-2 colouring of the model's interaction graph (Curtis,
// Powell & Reid 1974): one gradient per colour and coordinate. Fixed particles are not unknowns.
// Global penalties with a rank-one Hessian part c_i v_i v_i^T (EnergyTerm::rank_one_hessian: the
// volume or section-area penalty, the area-difference term) join the preconditioner through the
// Woodbury identity: M = P + V C V^T (V = [v_1 .. v_k], C = diag(c_i)), M^-1 g = P^-1 g -
// W S^-1 W^T g with W = P^-1 V and the k x k capacitance S = C^-1 + V^T W (k = 1:
// Sherman-Morrison). The local Hessian P alone can be indefinite at a volume-constrained shape
// (without the penalty the cell would change volume), and a diagonal shift that makes it definite
// weakens the preconditioner. By the inertia of the bordered matrix [P V; V^T -C^-1], M has
// neg(P) + pos(S) - k negative eigenvalues, so M is positive definite exactly when P has at most k
// negative pivots and S has that many negative eigenvalues (and none zero): near a minimum no
// shift is needed. Far from one, a soft cell's P has several negative pivots (T6.1 with beads: up
// to 9) and the shift is still used: measured, the rank-one part saved ~10% there.
#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include "erythro/core/error.hpp"
#include "monitor.hpp"

namespace erythro {

using SpMat = Eigen::SparseMatrix<double>;

struct NewtonCache {
  bool valid = false;
  int unknowns = 0;
  std::vector<unsigned char> fixed;
  Eigen::SimplicialLDLT<SpMat> ldlt;
  // Diagonal shift that made the last factorisation positive definite (relative to the largest
  // diagonal entry; 0 = none was needed): where the next search starts.
  double relative_shift = 0;
  // Woodbury part (lowrank false: none): W = P^-1 V on the unknowns and S^-1 (k x k). For k = 1
  // the scalar Sherman-Morrison form is applied, z -= w (c w.r) / (1 + c v.w), with rank1_c = c
  // and rank1_s = 1 + c v.w (the arithmetic the single-penalty models were validated with).
  bool lowrank = false;
  Eigen::MatrixXd lowrank_w, lowrank_sinv;
  double rank1_c = 0, rank1_s = 1;
};

std::shared_ptr<NewtonCache> make_newton_cache() { return std::make_shared<NewtonCache>(); }

namespace detail {
namespace {

// Greedy colouring: particles within two links of each other in the interaction graph get
// different colours, so one perturbation per colour recovers every Hessian column of it.
std::vector<std::vector<int>> distance2_colouring(const std::vector<std::vector<int>>& graph,
                                                  const std::vector<unsigned char>& free_particle) {
  const int n = static_cast<int>(graph.size());
  std::vector<int> colour(static_cast<std::size_t>(n), -1);
  std::vector<int> mark;
  std::vector<std::vector<int>> groups;
  for (int j = 0; j < n; ++j) {
    if (!free_particle[static_cast<std::size_t>(j)]) continue;
    mark.assign(groups.size() + 1, 0);
    for (int i : graph[static_cast<std::size_t>(j)]) {
      if (colour[static_cast<std::size_t>(i)] >= 0) mark[static_cast<std::size_t>(colour[static_cast<std::size_t>(i)])] = 1;
      for (int k : graph[static_cast<std::size_t>(i)])
        if (colour[static_cast<std::size_t>(k)] >= 0) mark[static_cast<std::size_t>(colour[static_cast<std::size_t>(k)])] = 1;
    }
    int c = 0;
    while (mark[static_cast<std::size_t>(c)]) ++c;
    colour[static_cast<std::size_t>(j)] = c;
    if (c == static_cast<int>(groups.size())) groups.emplace_back();
    groups[static_cast<std::size_t>(c)].push_back(j);
  }
  return groups;
}

class NewtonSolver {
 public:
  NewtonSolver(const EnergyModel& model, const MinimizerOptions& o, Monitor& mon)
      : model_(model), o_(o), mon_(mon), dim_(model.dim()), n_(model.num_particles()),
        cache_(o.newton_cache ? o.newton_cache : make_newton_cache()) {
    const auto& fixed = model.fixed();
    free_.assign(static_cast<std::size_t>(n_), 1);
    dof_.assign(static_cast<std::size_t>(n_), -1);
    int k = 0;
    for (int i = 0; i < n_; ++i) {
      if (!fixed.empty() && fixed[static_cast<std::size_t>(i)] != 0) {
        free_[static_cast<std::size_t>(i)] = 0;
        continue;
      }
      dof_[static_cast<std::size_t>(i)] = dim_ * k++;
    }
    m_ = dim_ * k;
    groups_ = distance2_colouring(model.interaction_graph(), free_);
    if (cache_->valid && (cache_->unknowns != m_ || cache_->fixed != model.fixed())) cache_->valid = false;
  }

  int unknowns() const { return m_; }
  bool has_preconditioner() const { return cache_->valid; }

  // Full DOF vector <-> free unknowns.
  void gather(const Eigen::VectorXd& full, Eigen::VectorXd& red) const {
    red.resize(m_);
    for (int i = 0; i < n_; ++i)
      if (dof_[static_cast<std::size_t>(i)] >= 0) red.segment(dof_[static_cast<std::size_t>(i)], dim_) = full.segment(dim_ * i, dim_);
  }
  void scatter_add(const Eigen::VectorXd& red, double s, Eigen::VectorXd& full) const {
    for (int i = 0; i < n_; ++i)
      if (dof_[static_cast<std::size_t>(i)] >= 0) full.segment(dim_ * i, dim_) += s * red.segment(dof_[static_cast<std::size_t>(i)], dim_);
  }

  // Preconditioner from the local terms' Hessian at x; false if no SPD shift was found.
  bool build_preconditioner(const Eigen::VectorXd& x) {
    const double h = o_.newton_fd_step_um;
    Eigen::VectorXd g0(x.size()), g1(x.size()), xp = x;
    model_.evaluate_local(cspan(x), mspan(g0));
    mon_.count_evaluations(1);
    std::vector<Eigen::Triplet<double>> trip;
    for (const auto& group : groups_) {
      for (int d = 0; d < dim_; ++d) {
        for (int j : group) xp[dim_ * j + d] += h;
        model_.evaluate_local(cspan(xp), mspan(g1));
        mon_.count_evaluations(1);
        for (int j : group) {
          xp[dim_ * j + d] = x[dim_ * j + d];
          const int col = dof_[static_cast<std::size_t>(j)] + d;
          auto add_row = [&](int i) {
            const int r0 = dof_[static_cast<std::size_t>(i)];
            if (r0 < 0) return;
            for (int dd = 0; dd < dim_; ++dd) trip.emplace_back(r0 + dd, col, (g1[dim_ * i + dd] - g0[dim_ * i + dd]) / h);
          };
          add_row(j);
          for (int i : model_.interaction_graph()[static_cast<std::size_t>(j)]) add_row(i);
        }
      }
    }
    SpMat h_fd(m_, m_);
    h_fd.setFromTriplets(trip.begin(), trip.end());
    SpMat sym = SpMat(h_fd.transpose());
    sym = 0.5 * (sym + h_fd);
    double diag_max = 0;
    for (int k = 0; k < m_; ++k) diag_max = std::max(diag_max, std::abs(sym.coeff(k, k)));
    if (!(diag_max > 0)) diag_max = 1;
    SpMat eye(m_, m_);
    eye.setIdentity();
    // The rank-one parts of the global penalties (columns of V, weights c).
    Eigen::MatrixXd v_red(m_, 0);
    std::vector<double> c;
    for (std::size_t t = 0; t < model_.num_terms(); ++t) {
      if (!model_.term(t).is_global()) continue;
      Eigen::VectorXd v_full(x.size()), v;
      const double ct = model_.term(t).rank_one_hessian(cspan(x), mspan(v_full));
      if (!(ct > 0 && std::isfinite(ct))) continue;
      gather(v_full, v);
      v_red.conservativeResize(m_, v_red.cols() + 1);
      v_red.col(v_red.cols() - 1) = v;
      c.push_back(ct);
    }
    const auto k = static_cast<long>(c.size());
    // Shifts tried: from a tenth of the last one that worked (the Hessian changes little between
    // the builds of a sweep, and each failed try costs a factorisation), growing tenfold.
    double shift = cache_->relative_shift > 0 ? 0.1 * cache_->relative_shift * diag_max : 0.0;
    cache_->valid = false;
    for (int attempt = 0; attempt < 12; ++attempt) {
      ldlt_.compute(shift > 0 ? SpMat(sym + shift * eye) : sym);
      if (ldlt_.info() == Eigen::Success) {
        const auto& dd = ldlt_.vectorD();
        const long negative = (dd.array() < 0).count(), zero = (dd.array() == 0).count();
        bool ok = negative == 0 && zero == 0;
        cache_->lowrank = false;
        if (k > 0 && zero == 0 && negative <= k) {
          Eigen::MatrixXd w = ldlt_.solve(v_red);
          Eigen::MatrixXd cap = v_red.transpose() * w;
          for (long i = 0; i < k; ++i) cap(i, i) += 1.0 / c[static_cast<std::size_t>(i)];
          cap = 0.5 * (cap + cap.transpose()).eval();
          const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(cap);
          const auto& ev = es.eigenvalues();
          const double scale = ev.cwiseAbs().maxCoeff();
          const long neg_s = (ev.array() < 0).count();
          const bool regular = w.allFinite() && scale > 0 && (ev.cwiseAbs().array() > 1e-14 * scale).all();
          if (regular && neg_s == negative) {
            ok = true;
            cache_->lowrank = true;
            cache_->lowrank_w = std::move(w);
            cache_->lowrank_sinv = es.eigenvectors() * ev.cwiseInverse().asDiagonal() * es.eigenvectors().transpose();
            cache_->rank1_c = c[0];
            cache_->rank1_s = 1 + c[0] * v_red.col(0).dot(cache_->lowrank_w.col(0));
          }
        }
        if (ok) {
          cache_->valid = true;
          cache_->unknowns = m_;
          cache_->fixed = model_.fixed();
          cache_->relative_shift = shift / diag_max;
          return true;
        }
      }
      shift = shift > 0 ? shift * 10 : 1e-8 * diag_max;
    }
    return false;
  }

  // Hessian-vector product of the full model on the free unknowns, forward differences.
  void hessian_times(const Eigen::VectorXd& x, const Eigen::VectorXd& g_full, const Eigen::VectorXd& v,
                     Eigen::VectorXd& out) {
    const double vmax = v.cwiseAbs().maxCoeff();
    if (!(vmax > 0)) {
      out.setZero(m_);
      return;
    }
    const double eps = o_.newton_fd_step_um / vmax;
    xv_ = x;
    scatter_add(v, eps, xv_);
    gv_.resize(x.size());
    model_.evaluate(cspan(xv_), mspan(gv_));
    mon_.count_evaluations(1);
    gv_ -= g_full;
    gather(gv_, out);
    out /= eps;
  }

  // z = M^-1 r on the free unknowns (r a reduced vector).
  Eigen::VectorXd apply(const Eigen::VectorXd& r) const {
    Eigen::VectorXd z = ldlt_.solve(r);
    if (!cache_->lowrank) return z;
    if (cache_->lowrank_w.cols() == 1) {
      const auto w = cache_->lowrank_w.col(0);
      z -= w * (cache_->rank1_c * w.dot(r) / cache_->rank1_s);
    } else {
      z -= cache_->lowrank_w * (cache_->lowrank_sinv * (cache_->lowrank_w.transpose() * r));
    }
    return z;
  }

  // out = M^-1 g on the free unknowns (g a full DOF vector).
  void precondition(const Eigen::VectorXd& g_full, Eigen::VectorXd& out) const {
    Eigen::VectorXd g;
    gather(g_full, g);
    out = apply(g);
  }

  // Steihaug CG for H p = -g; returns the number of CG iterations.
  int solve(const Eigen::VectorXd& x, const Eigen::VectorXd& g_full, double eta, Eigen::VectorXd& p) {
    Eigen::VectorXd g;
    gather(g_full, g);
    p.setZero(m_);
    Eigen::VectorXd r = -g, z = apply(r), d = z, hd;
    double rz = r.dot(z);
    const double stop = eta * g.norm();
    int it = 0;
    for (; it < o_.newton_cg_max_iterations; ++it) {
      hessian_times(x, g_full, d, hd);
      const double dhd = d.dot(hd);
      if (!(dhd > 0)) {  // negative curvature: the preconditioned descent direction if nothing yet
        if (it == 0) p = d;
        break;
      }
      const double a = rz / dhd;
      p += a * d;
      r -= a * hd;
      if (r.norm() <= stop) {
        ++it;
        break;
      }
      z = apply(r);
      const double rz_new = r.dot(z);
      d = z + (rz_new / rz) * d;
      rz = rz_new;
    }
    return it;
  }

 private:
  const EnergyModel& model_;
  const MinimizerOptions& o_;
  Monitor& mon_;
  int dim_, n_, m_ = 0;
  std::vector<unsigned char> free_;
  std::vector<int> dof_;
  std::vector<std::vector<int>> groups_;
  std::shared_ptr<NewtonCache> cache_;
  Eigen::SimplicialLDLT<SpMat>& ldlt_ = cache_->ldlt;
  Eigen::VectorXd xv_, gv_;
};

}  // namespace

MinimizerSummary run_newton(const EnergyModel& model, Eigen::VectorXd& x, const MinimizerOptions& o) {
  if (model.interaction_graph().empty())
    throw Error("newton minimiser: the energy model has no interaction graph (build it with build_energy_model)");
  MinimizerOptions monitored = o;
  monitored.stagnation_window = o.newton_stagnation_window;
  Monitor mon(MinimizerKind::Newton, model, monitored);
  NewtonSolver solver(model, o, mon);
  const int dim = model.dim();
  Eigen::VectorXd g(x.size()), g_new(x.size()), x_new(x.size()), p, step(x.size());
  double energy = 0, fmax = 0;
  if (auto t = mon.start(x, g, energy, fmax)) return mon.finish(*t, 0, x);
  if (solver.unknowns() == 0) return mon.finish(Termination::Converged, 0, x);
  long since_build = 0;
  if (solver.has_preconditioner()) {
    since_build = 2;  // reused: a failed line search rebuilds it before giving up
  } else if (!solver.build_preconditioner(x)) {
    mon.set_message("newton: no positive-definite shift of the local Hessian was found");
    return mon.finish(Termination::LineSearchFailed, 0, x);
  }
  const double g0 = g.norm();
  for (long it = 1;; ++it) {
    const double eta = std::min(0.5, std::sqrt(g.norm() / std::max(g0, 1e-300)));
    int cg = 0;
    bool accepted = false;
    double e_new = energy, f_new = fmax;
    // Directions in turn: the Newton-CG step; the preconditioned gradient; the gradient. The
    // penalties' curvature switches on and off at contact, so a quadratic model can mislead.
    for (int kind = 0; kind < 3 && !accepted; ++kind) {
      if (kind == 0) {
        cg = solver.solve(x, g, eta, p);
        step.setZero();
        solver.scatter_add(p, 1.0, step);
      } else if (kind == 1) {
        solver.precondition(g, p);
        step.setZero();
        solver.scatter_add(p, -1.0, step);
      } else {
        step = -g;
      }
      const double smax = max_particle_norm(dim, step);
      if (!(smax > 0)) continue;
      if (smax > o.max_displacement_um || kind == 2) step *= o.max_displacement_um / smax;
      const double slope = g.dot(step);
      if (!(slope < 0)) continue;
      double a = 1.0;
      for (int k = 0; k < 40; ++k, a *= 0.5) {
        x_new = x + a * step;
        e_new = mon.evaluate(cspan(x_new), mspan(g_new));
        if (!std::isfinite(e_new) || !g_new.allFinite()) continue;
        f_new = mon.max_force(cspan(g_new));
        // Armijo, or - where the energy change is below its round-off - a smaller max force.
        const double noise = 1e-13 * std::abs(energy) + 1e-300;
        if (e_new <= energy + 1e-4 * a * slope || (std::abs(e_new - energy) <= noise && f_new < fmax)) {
          accepted = true;
          break;
        }
      }
    }
    ++since_build;
    if (!accepted) {
      if (since_build <= 1) {
        mon.set_message("newton: no descent along the Newton step, the preconditioned gradient or the gradient");
        return mon.finish(Termination::LineSearchFailed, it, x);
      }
      if (!solver.build_preconditioner(x)) {
        mon.set_message("newton: no positive-definite shift of the local Hessian was found");
        return mon.finish(Termination::LineSearchFailed, it, x);
      }
      since_build = 0;
      continue;
    }
    x.swap(x_new);
    g.swap(g_new);
    energy = e_new;
    fmax = f_new;
    if (auto t = mon.check(it, energy, fmax, cspan(x))) return mon.finish(*t, it, x);
    // A preconditioner that no longer describes H costs CG iterations: rebuild it.
    if (cg >= o.newton_cg_max_iterations / 4 || (o.newton_rebuild_every > 0 && since_build >= o.newton_rebuild_every)) {
      if (!solver.build_preconditioner(x)) {
        mon.set_message("newton: no positive-definite shift of the local Hessian was found");
        return mon.finish(Termination::LineSearchFailed, it, x);
      }
      since_build = 0;
    }
  }
}

}  // namespace detail
}  // namespace erythro
