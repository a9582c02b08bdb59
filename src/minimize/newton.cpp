// Newton's method in a trust region (Steihaug-Toint truncated CG, Nocedal & Wright, Numerical
// Optimization, Alg. 7.2, in the preconditioner's norm), with a backtracking fallback along a
// rejected step (Nocedal & Yuan 1998) for the contact and penalty terms that switch on and off.
//
// The Hessian H = S + sum_k c_k v_k v_k^T: S is sparse on the model's interaction graph, the sum of
// every term's EnergyTerm::add_hessian (analytic, or forward-mode differentiation of the analytic
// gradient), including the sparse part (dE/dQ) d2Q of the global penalties; the rank-one parts
// c_k v_k v_k^T of the global penalties (volume, section area, area difference:
// EnergyTerm::rank_one_hessian) stay out of the sparse matrix. A term that supplies no Hessian is
// differentiated numerically: a local one by forward differences over a distance-2 colouring of the
// interaction graph (Curtis, Powell & Reid 1974; one gradient of that term per colour and
// coordinate), a global one by a directional difference in every product.
//
// The preconditioner is M = (S + sigma I) + V C V^T, (S + sigma I) factorised by CHOLMOD's
// Cholesky (symbolic analysis once per pattern, kept with the numeric factor across minimisations of
// the same structure through NewtonCache) and V C V^T taken in by the Woodbury identity:
// M^-1 g = P^-1 g - W S_c^-1 W^T g, W = P^-1 V, S_c = C^-1 + V^T W (k = 1: Sherman-Morrison); a
// supernodal P is applied with its factor's values rounded to float (supernodal_solve.hpp: a
// preconditioner needs no more, and its solves are most of a loading run's time). The
// shift sigma >= 0 is the first of a tenth of the last shift that worked, then 100 times more per
// failure (from 0: 1e-6), times the largest diagonal entry, for which the Cholesky factorisation
// succeeds (a modified Cholesky that needs no inertia: the factorisation's failure is the test;
// as a preconditioner, a shift larger than needed costs CG iterations, not correctness). With
// sigma = 0, M = H and CG takes one step, Newton's step exactly (a few with the float copy).
//
// H is assembled, and M factorised, at the start and again when a step's CG needed
// newton_refactor_cg iterations (the factor no longer describes H). At the iterate where H was
// assembled the CG products are exact (S v plus the rank-one parts); in between, while the factor
// is reused, they are forward differences of the gradient (one evaluation each, against ~15 for
// an assembly). Fixed particles are not unknowns.
#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Dense>

#include "erythro/core/error.hpp"
#include "erythro/core/parallel.hpp"
#include "erythro/energy/block_hessian.hpp"
#include "cholmod_llt.hpp"
#include "monitor.hpp"
#include "supernodal_solve.hpp"

namespace erythro {

using SpMat = Eigen::SparseMatrix<double>;

struct NewtonCache {
  bool valid = false;      // a numeric factorisation usable as the preconditioner
  bool analysed = false;   // llt's symbolic analysis matches `pattern_*`
  int unknowns = 0;
  std::vector<unsigned char> fixed;
  std::vector<int> pattern_outer, pattern_inner;  // the lower triangle's pattern analysed
  detail::CholmodLlt llt;
  // The triangular solves with a supernodal factor, bound after each factorisation that succeeded
  // (unbound: a simplicial factor, or one beyond float's range, solved by cholmod_solve).
  detail::SupernodalSolve supernodal;
  // z = P^-1 r with the last factorisation.
  void solve(const Eigen::VectorXd& r, Eigen::VectorXd& z) {
    if (supernodal.bound()) {
      z.resize(r.size());
      supernodal.solve(r, z);
    } else {
      z = llt.solve(r);
    }
  }
  // Diagonal shift of the last factorisation that succeeded (relative to the largest diagonal
  // entry; 0 = none was needed): where the next search starts.
  double relative_shift = 0;
  // Woodbury part (lowrank false: none): W = P^-1 V on the unknowns and S_c^-1 (k x k). For k = 1
  // the scalar Sherman-Morrison form, z -= w (c w.r) / (1 + c v.w), rank1_c = c, rank1_s = 1 + c v.w.
  bool lowrank = false;
  Eigen::MatrixXd lowrank_w, lowrank_sinv;
  double rank1_c = 0, rank1_s = 1;
  long factorisations = 0;  // in all, for the benchmarks
};

std::shared_ptr<NewtonCache> make_newton_cache() { return std::make_shared<NewtonCache>(); }

namespace detail {
namespace {

// The factor is supernodal when its analysis counts at least this many flops per entry of L
// (CHOLMOD's own rule for its automatic choice, Common->supernodal_switch, default 40; applied
// here to the LL^T factor the shift search needs, which CHOLMOD's automatic mode would make an
// LDL^T below the switch). The ring's banded Hessians count 9.5 (2D, N = 50-800), the sphere's
// 88 (N = 122) to 280 (N = 1922). Measured (docs/performance.md, issue 17's fifth part) with
// SupernodalSolve's solves: 3D supernodal from N = 122 (stretch at N = 482 0.89 -> 0.71 s, Newton
// rest at 482 0.19 -> 0.17 s); 2D simplicial (rest T4.1-2D at N = 400: 0.19 s simplicial, 0.22 s
// supernodal).
constexpr double kSupernodalSwitch = 40;

// The shift search (relative to the largest diagonal entry): from a tenth of the last shift that
// worked (0 below 1e-8), then x 100 per failure (from 0: 1e-6), at most 7 tries. A failed try costs nearly a whole factorisation
// (CHOLMOD fails late in the nested-dissection order), a shift larger than needed only a few CG
// iterations more: measured (docs/performance.md, issue 17's fourth part) against 1e-8 x 10 (the
// earlier search): stretch at N = 1922 46 -> 32 factorisations (22 -> 10 failed), Newton rest from
// the sphere at 1922 33 -> 22 and at 7682 42 -> 27; 1e-8 x 100, 1e-7 x 100, 1e-8 x 30 and
// 1e-8 x 1000 were between.
constexpr double kShiftFloor = 1e-8;
constexpr double kShiftFirst = 1e-6;
constexpr double kShiftClimb = 100;
constexpr int kShiftAttempts = 7;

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
        cache_(o.newton_cache ? o.newton_cache : make_newton_cache()), hb_(model.dim(), model.interaction_graph()) {
    const auto& fixed = model.fixed();
    dof_.assign(static_cast<std::size_t>(n_), -1);
    int k = 0;
    for (int i = 0; i < n_; ++i) {
      if (!fixed.empty() && fixed[static_cast<std::size_t>(i)] != 0) continue;
      dof_[static_cast<std::size_t>(i)] = dim_ * k++;
    }
    m_ = dim_ * k;
    build_pattern();
    if (cache_->valid && (cache_->unknowns != m_ || cache_->fixed != model.fixed())) cache_->valid = false;
    if (cache_->analysed && (cache_->pattern_outer != outer_ || cache_->pattern_inner != inner_)) {
      cache_->analysed = false;
      cache_->valid = false;
    }
  }

  int unknowns() const { return m_; }
  double shift() const { return cache_->relative_shift; }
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

  // The Hessian at x: S (sparse, on the unknowns, lower triangle in a_) and the rank-one parts.
  void assemble(const Eigen::VectorXd& x) {
    x_hess_ = x;
    const std::vector<std::size_t> missing = model_.assemble_hessian(cspan(x), hb_);
    missing_global_.clear();
    std::vector<std::size_t> missing_local;
    for (std::size_t t : missing) (model_.term(t).is_global() ? missing_global_ : missing_local).push_back(t);
    if (!missing_local.empty()) add_numerical_local(x, missing_local);
    // Copy the blocks' lower-triangle entries into the CSC matrix (positions fixed at construction).
    double* val = a_.valuePtr();
    std::fill(val, val + a_.nonZeros(), 0.0);
    const auto& hv = hb_.values();
    for (std::size_t e = 0; e < pos_.size(); ++e)
      if (pos_[e] >= 0) val[pos_[e]] += hv[e];
    // Rank-one parts of the global penalties that supply their sparse part analytically (a global
    // term differentiated numerically has its whole Hessian in the directional difference).
    v_red_.resize(m_, 0);
    c_.clear();
    v_pre_.resize(m_, 0);
    c_pre_.clear();
    Eigen::VectorXd v_full(x.size()), v;
    for (std::size_t t = 0; t < model_.num_terms(); ++t) {
      if (!model_.term(t).is_global()) continue;
      const double ct = model_.term(t).rank_one_hessian(cspan(x), mspan(v_full));
      if (!(ct > 0 && std::isfinite(ct))) continue;
      gather(v_full, v);
      // A numerically differentiated term's part serves the preconditioner only.
      const bool numerical = std::find(missing.begin(), missing.end(), t) != missing.end();
      Eigen::MatrixXd& vs = numerical ? v_pre_ : v_red_;
      vs.conservativeResize(m_, vs.cols() + 1);
      vs.col(vs.cols() - 1) = v;
      (numerical ? c_pre_ : c_).push_back(ct);
    }
  }

  // Factorises (S + sigma I) at the last assembly and forms the Woodbury part; false if no shift
  // made it positive definite.
  bool factorise() {
    double diag_max = 0;
    for (int k = 0; k < m_; ++k) diag_max = std::max(diag_max, std::abs(a_.valuePtr()[diag_pos_[static_cast<std::size_t>(k)]]));
    if (!(diag_max > 0) || !std::isfinite(diag_max)) diag_max = 1;
    auto& llt = cache_->llt;
    if (!cache_->analysed) {
      llt.cholmod().print = 0;  // a failed (indefinite) try is expected; CHOLMOD need not say so
      // Measured (docs/performance.md): CHOLMOD's nested dissection (METIS-based) beat AMD.
      llt.cholmod().nmethods = 1;
      llt.cholmod().quick_return_if_not_posdef = 1;  // a failed shift: stop at the failed column
      llt.cholmod().method[0].ordering = CHOLMOD_NESDIS;
      llt.setMode(Eigen::CholmodSupernodalLLt);
      llt.analyzePattern(a_);
      if (llt.cholmod().fl < kSupernodalSwitch * llt.cholmod().lnz) {
        llt.setMode(Eigen::CholmodSimplicialLLt);
        llt.analyzePattern(a_);
      }
      cache_->analysed = true;
      cache_->pattern_outer = outer_;
      cache_->pattern_inner = inner_;
    }
    // The rank-one parts the preconditioner takes (exact ones, then the numerical terms').
    Eigen::MatrixXd v_all(m_, v_red_.cols() + v_pre_.cols());
    v_all << v_red_, v_pre_;
    std::vector<double> c_all = c_;
    c_all.insert(c_all.end(), c_pre_.begin(), c_pre_.end());
    double shift = cache_->relative_shift > 0 ? 0.1 * cache_->relative_shift * diag_max : 0.0;
    if (shift < kShiftFloor * diag_max) shift = 0.0;
    cache_->valid = false;
    for (int attempt = 0; attempt < kShiftAttempts; ++attempt) {
      llt.setShift(shift);
      cache_->supernodal.unbind();
      {
        const SerialOpenMpRegions serial;  // CHOLMOD's own 4-thread regions (core/parallel.hpp)
        llt.factorize(a_);
      }
      ++cache_->factorisations;
      if (llt.info() == Eigen::Success) {
        if (llt.factor()->is_super) cache_->supernodal.bind(*llt.factor());
        cache_->lowrank = false;
        const auto k = static_cast<long>(c_all.size());
        if (k > 0) {
          // W = P^-1 V with the same solve as every product of the preconditioner.
          Eigen::MatrixXd w(m_, k);
          Eigen::VectorXd col;
          for (long j = 0; j < k; ++j) {
            cache_->solve(v_all.col(j), col);
            w.col(j) = col;
          }
          Eigen::MatrixXd cap = v_all.transpose() * w;
          for (long i = 0; i < k; ++i) cap(i, i) += 1.0 / c_all[static_cast<std::size_t>(i)];
          cap = 0.5 * (cap + cap.transpose()).eval();
          // P and V C V^T are positive (semi)definite, so S_c = C^-1 + V^T P^-1 V is positive
          // definite; only round-off can spoil it.
          const Eigen::LLT<Eigen::MatrixXd> cap_llt(cap);
          if (w.allFinite() && cap_llt.info() == Eigen::Success) {
            cache_->lowrank = true;
            cache_->lowrank_sinv = cap_llt.solve(Eigen::MatrixXd::Identity(k, k));
            cache_->rank1_c = c_all[0];
            cache_->rank1_s = 1 + c_all[0] * v_all.col(0).dot(w.col(0));
            cache_->lowrank_w = std::move(w);
          }
        }
        cache_->valid = true;
        cache_->unknowns = m_;
        cache_->fixed = model_.fixed();
        cache_->relative_shift = shift / diag_max;
        return true;
      }
      shift = shift > 0 ? shift * kShiftClimb : kShiftFirst * diag_max;
    }
    return false;
  }

  // H v on the free unknowns at x (gradient g_full there). Where the sparse Hessian was assembled
  // at x: S v exactly, the rank-one parts, and for the numerically differentiated global terms a
  // directional difference of their gradients. Elsewhere (the factorisation is being reused, so
  // the Hessian was not renewed: an assembly costs ~15 gradients, a step 1-5 products) a forward
  // difference of the whole gradient, one evaluation.
  void hessian_times(const Eigen::VectorXd& x, const Eigen::VectorXd& g_full, const Eigen::VectorXd& v,
                     Eigen::VectorXd& out) {
    out.setZero(m_);
    const double vmax = v.cwiseAbs().maxCoeff();
    if (!(vmax > 0)) return;
    const double eps = o_.newton_fd_step_um / vmax;
    if (!assembled_at(x)) {
      xv_ = x;
      scatter_add(v, eps, xv_);
      g_tmp_.resize(x.size());
      model_.evaluate(cspan(xv_), mspan(g_tmp_));
      mon_.count_evaluations(1);
      gather((g_tmp_ - g_full) / eps, out);
      return;
    }
    out += a_.selfadjointView<Eigen::Lower>() * v;
    for (long k = 0; k < v_red_.cols(); ++k) out += (c_[static_cast<std::size_t>(k)] * v_red_.col(k).dot(v)) * v_red_.col(k);
    if (missing_global_.empty()) return;
    xv_ = x_hess_;
    scatter_add(v, eps, xv_);
    terms_gradient(xv_, missing_global_, g_tmp_);
    terms_gradient(x_hess_, missing_global_, g_base_);
    mon_.count_evaluations(1);
    Eigen::VectorXd d;
    gather((g_tmp_ - g_base_) / eps, d);
    out += d;
  }

  bool assembled_at(const Eigen::VectorXd& x) const { return x_hess_.size() == x.size() && x_hess_ == x; }

  // z = M^-1 r on the free unknowns (r a reduced vector).
  Eigen::VectorXd apply(const Eigen::VectorXd& r) const {
    Eigen::VectorXd z;
    cache_->solve(r, z);
    if (!cache_->lowrank) return z;
    if (cache_->lowrank_w.cols() == 1) {
      const auto w = cache_->lowrank_w.col(0);
      z -= w * (cache_->rank1_c * w.dot(r) / cache_->rank1_s);
    } else {
      z -= cache_->lowrank_w * (cache_->lowrank_sinv * (cache_->lowrank_w.transpose() * r));
    }
    return z;
  }

  // Steihaug-Toint CG in the trust region ||p||_M <= radius (Nocedal & Wright Alg. 7.2 with the
  // preconditioner's norm, in which the CG iterates grow monotonically): p minimises the quadratic
  // model along the CG path, or leaves it at the boundary along a direction of negative
  // curvature or where the path crosses it. Returns the CG iterations; `boundary` says whether p
  // is on the boundary; gp = g.p and php = p.Hp (the model's decrease is -(gp + php/2)).
  int solve_trust_region(const Eigen::VectorXd& x, const Eigen::VectorXd& g_full, double eta, double radius, Eigen::VectorXd& p, bool& boundary,
                         double& gp, double& php, double& p_norm) {
    Eigen::VectorXd g;
    gather(g_full, g);
    p.setZero(m_);
    Eigen::VectorXd r = -g, z = apply(r), d = z, hd, hp = Eigen::VectorXd::Zero(m_);
    double rz = r.dot(z);
    double pmp = 0, pmd = 0, dmd = rz;  // p.Mp, p.Md, d.Md
    const double stop = eta * g.norm();
    boundary = false;
    int it = 0;
    auto to_boundary = [&](const Eigen::VectorXd& dir, const Eigen::VectorXd& hdir) {
      // tau >= 0 with ||p + tau d||_M = radius.
      const double disc = pmd * pmd + dmd * (radius * radius - pmp);
      const double tau = (-pmd + std::sqrt(std::max(0.0, disc))) / dmd;
      p += tau * dir;
      hp += tau * hdir;
      boundary = true;
    };
    for (; it < o_.newton_cg_max_iterations; ++it) {
      hessian_times(x, g_full, d, hd);
      const double dhd = d.dot(hd);
      if (!(dhd > 0)) {  // negative curvature: to the boundary along d
        to_boundary(d, hd);
        ++it;
        break;
      }
      const double a = rz / dhd;
      const double pmp_next = pmp + 2 * a * pmd + a * a * dmd;
      if (pmp_next >= radius * radius) {
        to_boundary(d, hd);
        ++it;
        break;
      }
      p += a * d;
      hp += a * hd;
      pmp = pmp_next;
      r -= a * hd;
      if (r.norm() <= stop) {
        ++it;
        break;
      }
      z = apply(r);
      const double rz_new = r.dot(z);
      const double beta = rz_new / rz;
      pmd = beta * (pmd + a * dmd);
      dmd = rz_new + beta * beta * dmd;
      d = z + beta * d;
      rz = rz_new;
    }
    gp = g.dot(p);
    php = p.dot(hp);
    p_norm = boundary ? radius : std::sqrt(pmp);
    return it;
  }

  // ||M^-1 g||_M = sqrt(g.M^-1 g): the length of the preconditioned gradient step.
  double preconditioned_gradient_norm(const Eigen::VectorXd& g_full) const {
    Eigen::VectorXd g;
    gather(g_full, g);
    return std::sqrt(std::max(0.0, g.dot(apply(g))));
  }

 private:
  // The lower triangle of S on the free unknowns as a CSC pattern, and where each block entry
  // of hb_ goes in it (pos_, -1: upper triangle or a fixed particle).
  void build_pattern() {
    const int d = dim_, dd = d * d;
    const auto& rs = hb_.row_start();
    const auto& cols = hb_.cols();
    // visit(block entry index, row, col) for every lower-triangle entry on the free unknowns.
    auto each_lower_entry = [&](auto&& visit) {
      for (int i = 0; i < n_; ++i) {
        const int ri = dof_[static_cast<std::size_t>(i)];
        if (ri < 0) continue;
        for (int b = rs[static_cast<std::size_t>(i)]; b < rs[static_cast<std::size_t>(i) + 1]; ++b) {
          const int cj = dof_[static_cast<std::size_t>(cols[static_cast<std::size_t>(b)])];
          if (cj < 0) continue;
          for (int r = 0; r < d; ++r)
            for (int c = 0; c < d; ++c)
              if (ri + r >= cj + c) visit(static_cast<std::size_t>(b * dd + r * d + c), ri + r, cj + c);
        }
      }
    };
    std::vector<Eigen::Triplet<double>> trip;
    each_lower_entry([&](std::size_t, int row, int col) { trip.emplace_back(row, col, 1.0); });
    a_.resize(m_, m_);
    a_.setFromTriplets(trip.begin(), trip.end());
    a_.makeCompressed();
    outer_.assign(a_.outerIndexPtr(), a_.outerIndexPtr() + m_ + 1);
    inner_.assign(a_.innerIndexPtr(), a_.innerIndexPtr() + a_.nonZeros());
    auto position = [&](int row, int col) {
      const int* b = a_.innerIndexPtr() + a_.outerIndexPtr()[col];
      const int* e = a_.innerIndexPtr() + a_.outerIndexPtr()[col + 1];
      const int* it = std::lower_bound(b, e, row);
      return static_cast<int>(it - a_.innerIndexPtr());
    };
    pos_.assign(static_cast<std::size_t>(hb_.num_blocks()) * static_cast<std::size_t>(dd), -1);
    each_lower_entry([&](std::size_t e, int row, int col) { pos_[e] = position(row, col); });
    diag_pos_.resize(static_cast<std::size_t>(m_));
    for (int k = 0; k < m_; ++k) diag_pos_[static_cast<std::size_t>(k)] = position(k, k);
  }

  // Sum of the gradients of `terms` at x into g (overwritten).
  void terms_gradient(const Eigen::VectorXd& x, const std::vector<std::size_t>& terms, Eigen::VectorXd& g) const {
    g.setZero(x.size());
    for (std::size_t t : terms) model_.term(t).evaluate(cspan(x), mspan(g));
  }

  // Forward differences of the gradients of local terms without a Hessian, over the colouring.
  void add_numerical_local(const Eigen::VectorXd& x, const std::vector<std::size_t>& terms) {
    if (groups_.empty()) {
      std::vector<unsigned char> free_particle(static_cast<std::size_t>(n_));
      for (int i = 0; i < n_; ++i) free_particle[static_cast<std::size_t>(i)] = dof_[static_cast<std::size_t>(i)] >= 0;
      groups_ = distance2_colouring(model_.interaction_graph(), free_particle);
    }
    const double h = o_.newton_fd_step_um;
    Eigen::VectorXd g0, g1, xp = x;
    terms_gradient(x, terms, g0);
    mon_.count_evaluations(1);
    auto& vals = hb_.values();
    const int dd = dim_ * dim_;
    for (const auto& group : groups_) {
      for (int d = 0; d < dim_; ++d) {
        for (int j : group) xp[dim_ * j + d] += h;
        terms_gradient(xp, terms, g1);
        mon_.count_evaluations(1);
        for (int j : group) {
          xp[dim_ * j + d] = x[dim_ * j + d];
          auto add_row = [&](int i) {
            const int b = hb_.find(i, j);
            if (b < 0) return;
            for (int r = 0; r < dim_; ++r)
              vals[static_cast<std::size_t>(b * dd + r * dim_ + d)] += (g1[dim_ * i + r] - g0[dim_ * i + r]) / h;
          };
          add_row(j);
          for (int i : model_.interaction_graph()[static_cast<std::size_t>(j)]) add_row(i);
        }
      }
    }
  }

  const EnergyModel& model_;
  const MinimizerOptions& o_;
  Monitor& mon_;
  int dim_, n_, m_ = 0;
  std::vector<int> dof_;
  std::vector<std::vector<int>> groups_;
  std::shared_ptr<NewtonCache> cache_;
  BlockHessian hb_;
  SpMat a_;
  std::vector<int> outer_, inner_, pos_, diag_pos_;
  std::vector<std::size_t> missing_global_;
  Eigen::MatrixXd v_red_, v_pre_;
  std::vector<double> c_, c_pre_;
  Eigen::VectorXd x_hess_, xv_, g_tmp_, g_base_;
};

}  // namespace

namespace {

MinimizerSummary newton_minimise(const EnergyModel& model, Eigen::VectorXd& x, const MinimizerOptions& o) {
  MinimizerOptions monitored = o;
  monitored.stagnation_window = o.newton_stagnation_window;
  Monitor mon(MinimizerKind::Newton, model, monitored);
  NewtonSolver solver(model, o, mon);
  Eigen::VectorXd g(x.size()), g_new(x.size()), x_new(x.size()), p, step(x.size());
  double energy = 0, fmax = 0;
  if (auto t = mon.start(x, g, energy, fmax)) return mon.finish(*t, 0, x);
  if (solver.unknowns() == 0) return mon.finish(Termination::Converged, 0, x);
  const char* no_shift = "newton: no positive-definite shift of the sparse Hessian was found";
  long since_build = 0;
  if (!solver.has_preconditioner()) solver.assemble(x);
  if (solver.has_preconditioner()) {
    since_build = 1;  // a factorisation reused from an earlier minimisation of the same structure
  } else if (!solver.factorise()) {
    mon.set_message(no_shift);
    return mon.finish(Termination::LineSearchFailed, 0, x);
  }
  const double g0 = g.norm();
  // Trust region in the preconditioner's norm: starts at the preconditioned gradient step, grows
  // (x4; measured against x2 and x8: fewest iterations over rest and indentation) after a good step
  // on the boundary (actual/model > 3/4), shrinks to a quarter of the step after a poor one
  // (< 1/4); a step is taken when it lowers the energy by more than 1e-4 of the model's promise
  // (or, within round-off of the energy, lowers the max force), else backtracked.
  double radius = solver.preconditioned_gradient_norm(g);
  int rejected = 0;
  for (long it = 1;; ++it) {
    const double eta = std::min(0.5, std::sqrt(g.norm() / std::max(g0, 1e-300)));
    bool boundary = false;
    double gp = 0, php = 0, p_norm = 0;
    const int cg = solver.solve_trust_region(x, g, eta, radius, p, boundary, gp, php, p_norm);
    step.setZero();
    solver.scatter_add(p, 1.0, step);
    // No particle moves further than newton_max_displacement_um (if set) in one step: the step is
    // shortened, and counts as one on the boundary.
    const double smax = max_particle_norm(model.dim(), step);
    if (o.newton_max_displacement_um > 0 && smax > o.newton_max_displacement_um) {
      const double t = o.newton_max_displacement_um / smax;
      step *= t;
      gp *= t;
      php *= t * t;
      p_norm *= t;
      boundary = true;
    }
    const double predicted = -(gp + 0.5 * php);
    x_new = x + step;
    double e_new = mon.evaluate(cspan(x_new), mspan(g_new));
    const bool finite = std::isfinite(e_new) && g_new.allFinite();
    double f_new = finite ? mon.max_force(cspan(g_new)) : fmax;
    const double rho = (finite && predicted > 0) ? (energy - e_new) / predicted : -1.0;
    const double noise = 1e-13 * std::abs(energy) + 1e-300;
    bool accept = finite && ((predicted > 0 && rho > 1e-4) || (std::abs(e_new - energy) <= noise && f_new < fmax));
    if (!finite || rho < 0.25) {
      radius = 0.25 * p_norm;
    } else if (rho > 0.75 && boundary) {
      radius *= 4.0;
    }
    if (!accept) {
      // Before the next (costlier) iteration, backtrack along the rejected step: a contact or a
      // penalty switching on makes the model wrong far out but right nearby (Nocedal & Yuan 1998,
      // trust regions with a line search). Armijo on the directional derivative g.step.
      const double slope = g.dot(step);
      double a = 0.5;
      for (int k = 0; k < 12 && slope < 0 && !accept; ++k, a *= 0.5) {
        x_new = x + a * step;
        e_new = mon.evaluate(cspan(x_new), mspan(g_new));
        if (!std::isfinite(e_new) || !g_new.allFinite()) continue;
        if (e_new <= energy + 1e-4 * a * slope) {
          accept = true;
          f_new = mon.max_force(cspan(g_new));
          radius = a * p_norm;
        }
      }
    }
    if (!accept) {
      ++rejected;
      if (!(radius > 1e-14 * std::max(1.0, std::sqrt(std::abs(energy)))) || rejected > 60) {
        mon.set_message("newton: the trust region shrank to nothing without a step that lowers the energy");
        return mon.finish(Termination::LineSearchFailed, it, x);
      }
      if (auto t = mon.check_limits(it)) return mon.finish(*t, it, x);
      continue;
    }
    rejected = 0;
    x.swap(x_new);
    g.swap(g_new);
    energy = e_new;
    fmax = f_new;
    if (auto t = mon.check(it, energy, fmax, cspan(x))) return mon.finish(*t, it, x);
    ++since_build;
    // A factor that costs CG iterations no longer describes H: refactorise. (Measured: renewing it
    // at every step, or every 5 while it is shifted, was 1.6-9x slower from the sphere.)
    if (cg >= o.newton_refactor_cg ||
        (o.newton_rebuild_every > 0 && since_build >= o.newton_rebuild_every)) {
      solver.assemble(x);
      if (!solver.factorise()) {
        mon.set_message(no_shift);
        return mon.finish(Termination::LineSearchFailed, it, x);
      }
      since_build = 0;
    }
  }
}

}  // namespace

MinimizerSummary run_newton(const EnergyModel& model, Eigen::VectorXd& x, const MinimizerOptions& o) {
  if (model.interaction_graph().empty())
    throw Error("newton minimiser: the energy model has no interaction graph (build it with build_energy_model)");
  MinimizerOptions with_cache = o;
  if (!with_cache.newton_cache) with_cache.newton_cache = make_newton_cache();
  const long before = with_cache.newton_cache->factorisations;
  MinimizerSummary s = newton_minimise(model, x, with_cache);
  s.factorisations = with_cache.newton_cache->factorisations - before;
  return s;
}

}  // namespace detail
}  // namespace erythro
