#pragma once
// Shared finite-difference gradient checker for energy terms and models.
#include <algorithm>
#include <cmath>
#include <functional>
#include <span>
#include <vector>

#include <random>

#include <Eigen/Dense>

#include "erythro/energy/block_hessian.hpp"
#include "erythro/energy/energy_term.hpp"

namespace erythro::testing_support {

inline std::span<const double> cs(const Eigen::VectorXd& v) { return {v.data(), static_cast<std::size_t>(v.size())}; }
inline std::span<double> ms(Eigen::VectorXd& v) { return {v.data(), static_cast<std::size_t>(v.size())}; }

// A term as the energy(x, grad) function check_gradient expects (grad overwritten, not added).
inline auto as_fn(const EnergyTerm& t) {
  return [&t](std::span<const double> x, std::span<double> g) {
    std::fill(g.begin(), g.end(), 0.0);
    return t.evaluate(x, g);
  };
}

// n uniform values in [lo, hi) from a seeded generator (per-interaction coefficients in tests).
inline std::vector<double> random_values(int n, double lo, double hi, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(lo, hi);
  std::vector<double> v(static_cast<std::size_t>(n));
  for (double& x : v) x = u(rng);
  return v;
}

struct GradientCheckResult {
  double max_abs_error = 0;   // max_i |g_fd - g_analytic|
  double max_abs_grad = 0;    // max_i |g_analytic|
  double relative() const { return max_abs_error / std::max(max_abs_grad, 1e-300); }
};

// Central differences with step h (um) on every coordinate. `energy(x, grad)` returns the energy
// and, when grad is non-empty, writes (not adds) the gradient.
inline GradientCheckResult check_gradient(
    const std::function<double(std::span<const double>, std::span<double>)>& energy, Eigen::VectorXd x, double h) {
  Eigen::VectorXd g = Eigen::VectorXd::Zero(x.size());
  energy({x.data(), static_cast<std::size_t>(x.size())}, {g.data(), static_cast<std::size_t>(g.size())});
  GradientCheckResult r;
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const double xi = x[i];
    x[i] = xi + h;
    const double ep = energy({x.data(), static_cast<std::size_t>(x.size())}, {});
    x[i] = xi - h;
    const double em = energy({x.data(), static_cast<std::size_t>(x.size())}, {});
    x[i] = xi;
    const double fd = (ep - em) / (2 * h);
    r.max_abs_error = std::max(r.max_abs_error, std::abs(fd - g[i]));
    r.max_abs_grad = std::max(r.max_abs_grad, std::abs(g[i]));
  }
  return r;
}

// Net force and net torque (about the centroid) of a gradient: both vanish for an energy that is
// invariant under rigid translation and rotation. Returned relative to sum |g_i| and
// sum |x_i - c| |g_i|.
struct RigidBalance {
  double net_force_rel = 0;
  double net_torque_rel = 0;
};
inline RigidBalance rigid_balance(int dim, const Eigen::VectorXd& x, const Eigen::VectorXd& g) {
  const int n = static_cast<int>(x.size()) / dim;
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (int i = 0; i < n; ++i)
    for (int d = 0; d < dim; ++d) c[d] += x[dim * i + d] / n;
  Eigen::Vector3d f = Eigen::Vector3d::Zero(), tq = Eigen::Vector3d::Zero();
  double fs = 0, ts = 0;
  for (int i = 0; i < n; ++i) {
    Eigen::Vector3d p = Eigen::Vector3d::Zero(), gi = Eigen::Vector3d::Zero();
    for (int d = 0; d < dim; ++d) {
      p[d] = x[dim * i + d] - c[d];
      gi[d] = g[dim * i + d];
    }
    f += gi;
    tq += p.cross(gi);
    fs += gi.norm();
    ts += p.norm() * gi.norm();
  }
  return {f.norm() / std::max(fs, 1e-300), tq.norm() / std::max(ts, 1e-300)};
}

// EnergyTerm::rank_one_hessian of a penalty on Q at a state x where Q = Q_ref (so dE/dQ = 0 and
// the Hessian is exactly c v v^T): v matches central differences of Q, and the second difference
// of E along random directions u matches c (v.u)^2. Returns the worst relative error of both.
inline double check_rank_one_hessian(const EnergyTerm& term, const std::function<double(std::span<const double>)>& quantity,
                                     Eigen::VectorXd x, double h, unsigned seed) {
  Eigen::VectorXd v(x.size());
  const double c = term.rank_one_hessian(cs(x), ms(v));
  if (!(c > 0)) return 1e300;
  double worst = 0;
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const double xi = x[i];
    x[i] = xi + h;
    const double qp = quantity(cs(x));
    x[i] = xi - h;
    const double qm = quantity(cs(x));
    x[i] = xi;
    worst = std::max(worst, std::abs((qp - qm) / (2 * h) - v[i]) / std::max(v.cwiseAbs().maxCoeff(), 1e-300));
  }
  std::mt19937 rng(seed);
  std::normal_distribution<double> nd;
  for (int k = 0; k < 3; ++k) {
    Eigen::VectorXd u(x.size());
    for (Eigen::Index i = 0; i < u.size(); ++i) u[i] = nd(rng);
    u /= u.norm();
    const double t = 1e-4;
    const double e0 = term.evaluate(cs(x), {});
    const Eigen::VectorXd xp = x + t * u, xm = x - t * u;
    const double second = (term.evaluate(cs(xp), {}) - 2 * e0 + term.evaluate(cs(xm), {})) / (t * t);
    const double expect = c * std::pow(v.dot(u), 2);
    worst = std::max(worst, std::abs(second - expect) / expect);
  }
  return worst;
}

struct HessianCheckResult {
  bool supplied = false;       // the term's add_hessian returned true
  double max_abs_error = 0;    // max_ij |H_fd - H_analytic| (H_analytic: sparse part + c v v^T)
  double max_abs = 0;          // max_ij |H_analytic|
  double max_asymmetry = 0;    // max_ij |H_ij - H_ji| of the assembled sparse part
  double relative() const { return max_abs_error / std::max(max_abs, 1e-300); }
};

// EnergyTerm::add_hessian (plus rank_one_hessian's c v v^T for a global term) against central
// differences of the term's analytic gradient, every entry of the dense matrix: entries outside
// the block pattern must vanish in the differences too, so a coupling the graph lacks is found.
inline HessianCheckResult check_hessian(const EnergyTerm& term, int dim, const std::vector<std::vector<int>>& graph,
                                        Eigen::VectorXd x, double h) {
  const auto m = x.size();
  const int n = static_cast<int>(m) / dim;
  BlockHessian bh(dim, graph);
  HessianCheckResult r;
  r.supplied = term.add_hessian(cs(x), bh);
  Eigen::MatrixXd ha = Eigen::MatrixXd::Zero(m, m);
  const auto& rs = bh.row_start();
  for (int i = 0; i < n; ++i)
    for (int b = rs[static_cast<std::size_t>(i)]; b < rs[static_cast<std::size_t>(i) + 1]; ++b) {
      const int j = bh.cols()[static_cast<std::size_t>(b)];
      for (int p = 0; p < dim; ++p)
        for (int q = 0; q < dim; ++q)
          ha(dim * i + p, dim * j + q) = bh.values()[static_cast<std::size_t>(b * dim * dim + p * dim + q)];
    }
  Eigen::VectorXd v(m);
  const double c = term.rank_one_hessian(cs(x), ms(v));
  for (Eigen::Index i = 0; i < m; ++i)
    for (Eigen::Index j = 0; j < m; ++j) r.max_asymmetry = std::max(r.max_asymmetry, std::abs(ha(i, j) - ha(j, i)));
  if (c > 0)
    for (Eigen::Index i = 0; i < m; ++i)
      for (Eigen::Index j = 0; j < m; ++j) ha(i, j) += c * v[i] * v[j];
  Eigen::VectorXd gp(m), gm(m);
  for (Eigen::Index j = 0; j < m; ++j) {
    const double xj = x[j];
    gp.setZero();
    gm.setZero();
    x[j] = xj + h;
    term.evaluate(cs(x), ms(gp));
    x[j] = xj - h;
    term.evaluate(cs(x), ms(gm));
    x[j] = xj;
    for (Eigen::Index i = 0; i < m; ++i) {
      r.max_abs_error = std::max(r.max_abs_error, std::abs((gp[i] - gm[i]) / (2 * h) - ha(i, j)));
      r.max_abs = std::max(r.max_abs, std::abs(ha(i, j)));
    }
  }
  return r;
}

}  // namespace erythro::testing_support
