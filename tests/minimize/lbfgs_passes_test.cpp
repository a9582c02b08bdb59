#include "../../src/minimize/lbfgs_passes.hpp"

#include <cmath>
#include <cstring>
#include <random>
#include <stdexcept>

#include <Eigen/Core>
#include <LBFGS.h>
#include <gtest/gtest.h>

#include "erythro/core/parallel.hpp"
#include "erythro/energy/build_energy_model.hpp"
#include "erythro/mesh/generators.hpp"
#include "erythro/minimize/minimizer.hpp"

namespace erythro {
namespace {

using detail::LbfgsPasses;

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool same_bits(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return a.size() == b.size() &&
         (a.size() == 0 || std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0);
}

Eigen::VectorXd random_vector(Eigen::Index n, unsigned seed) {
  std::mt19937_64 rng(seed);
  // Magnitudes over several decades, both signs: sums whose value depends on their order.
  std::uniform_real_distribution<double> u(-1.0, 1.0), e(-6.0, 6.0);
  Eigen::VectorXd v(n);
  for (Eigen::Index i = 0; i < n; ++i) v[i] = u(rng) * std::pow(10.0, e(rng));
  return v;
}

// Eigen's dot over blocks of kBlock entries, the block sums added in order (the passes' definition
// for vectors longer than kSingleBlock).
double blocked_eigen_dot(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  const Eigen::Index n = a.size(), k = LbfgsPasses::kBlock;
  double r = a.head(std::min(n, k)).dot(b.head(std::min(n, k)));
  for (Eigen::Index lo = k; lo < n; lo += k) {
    const Eigen::Index len = std::min(k, n - lo);
    r += a.segment(lo, len).dot(b.segment(lo, len));
  }
  return r;
}

// Up to kSingleBlock entries every pass gives the bits of the Eigen expressions LBFGS++'s solver
// evaluates (BFGSMat::apply_Hv, add_correction, the line search), at every length (all the
// remainders of Eigen's packet loop) and at the 3D meshes' lengths.
TEST(LbfgsPasses, GiveEigensBitsUpToOneBlock) {
  for (Eigen::Index n : {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 17, 366, 1446, 5766, 8191, 8192}) {
    const Eigen::VectorXd u = random_vector(n, 1), w = random_vector(n, 2), r0 = random_vector(n, 3), z = random_vector(n, 4);
    LbfgsPasses p(n);
    const double a = 0.37, theta = 1.9;
    Eigen::VectorXd out(n), ref(n);

    ref = a * u;
    double d = p.scale_dot(out.data(), a, u.data(), w.data());
    EXPECT_TRUE(same_bits(out, ref) && same_bits(d, w.dot(ref))) << "scale_dot, n " << n;

    out = r0;
    ref = r0;
    ref.noalias() -= a * u;
    d = p.sub_dot(out.data(), a, u.data(), w.data());
    EXPECT_TRUE(same_bits(out, ref) && same_bits(d, w.dot(ref))) << "sub_dot, n " << n;

    out = r0;
    ref = r0;
    ref.noalias() -= a * u;
    ref /= theta;
    d = p.sub_div_dot(out.data(), a, u.data(), theta, w.data());
    EXPECT_TRUE(same_bits(out, ref) && same_bits(d, w.dot(ref))) << "sub_div_dot, n " << n;

    out = r0;
    ref = r0;
    ref.noalias() += a * u;
    d = p.add_dot(out.data(), a, u.data(), w.data());
    EXPECT_TRUE(same_bits(out, ref) && same_bits(d, w.dot(ref))) << "add_dot, n " << n;

    Eigen::VectorXd s(n), y(n);
    const auto c = p.correction(s.data(), y.data(), u.data(), w.data(), r0.data(), z.data());
    const Eigen::VectorXd s_ref = u - w, y_ref = r0 - z;
    EXPECT_TRUE(same_bits(s, s_ref) && same_bits(y, y_ref)) << "correction, n " << n;
    EXPECT_TRUE(same_bits(c[0], s_ref.dot(y_ref)) && same_bits(c[1], y_ref.squaredNorm())) << "correction, n " << n;
    EXPECT_EQ(c[2] == 0.0, r0.squaredNorm() == 0.0) << n;

    const auto g = p.negate(out.data(), u.data());
    ref = -u;
    EXPECT_TRUE(same_bits(out, ref) && same_bits(g[0], ref.squaredNorm()) && same_bits(g[1], u.dot(ref))) << "negate, n " << n;

    EXPECT_TRUE(same_bits(p.dot(u.data(), w.data()), u.dot(w))) << "dot, n " << n;

    p.step(out.data(), r0.data(), a, u.data());
    ref = r0 + a * u;
    EXPECT_TRUE(same_bits(out, ref)) << "step, n " << n;
    p.copy(out.data(), z.data());
    EXPECT_TRUE(same_bits(out, z)) << "copy, n " << n;
  }
}

// Beyond one block: Eigen's sums block by block, added in block order, for any number of threads.
TEST(LbfgsPasses, SumBlockByBlockTheSameForAnyThreadCount) {
  const int before = num_threads();
  for (Eigen::Index n : {8193, 10241, 23046, 92166}) {
    const Eigen::VectorXd u = random_vector(n, 5), w = random_vector(n, 6), r0 = random_vector(n, 7);
    const double a = -1.3;
    Eigen::VectorXd ref = r0;
    ref.noalias() += a * u;
    const double want = blocked_eigen_dot(w, ref);
    if (n >= 23046) {
      EXPECT_FALSE(same_bits(want, w.dot(ref))) << "the test data should tell the two orders apart";
    }
    for (int threads : {1, 2, 3}) {
      set_num_threads(threads);
      LbfgsPasses p(n);
      Eigen::VectorXd out = r0;
      const double d = p.add_dot(out.data(), a, u.data(), w.data());
      EXPECT_TRUE(same_bits(out, ref)) << n << ", " << threads << " threads";
      EXPECT_TRUE(same_bits(d, want)) << n << ", " << threads << " threads";
      EXPECT_TRUE(same_bits(p.dot(u.data(), w.data()), blocked_eigen_dot(u, w))) << n << ", " << threads << " threads";
    }
  }
  set_num_threads(before);
}

ModelParameters discocyte_params(int n) {
  ModelParameters p;
  p.dim = 3;
  p.n = n;
  p.radius_um = 3.3;
  p.reduction = 0.6;
  p.k_stretch = 50;   // pN/um
  p.k_bend = 20;      // pN*um
  p.k_area = 100;     // pN/um^3
  p.k_volume = 1000;  // pN*um
  return p;
}

// erythro's L-BFGS against LBFGS++'s own solver (LBFGSSolver, strong-Wolfe backtracking, the
// parameters erythro used with it), both stopped after the same number of evaluations: the same
// point, bit for bit, on a sphere deflating towards a discocyte (482 particles: one block).
TEST(Lbfgs, TakesLbfgsppsStepsBitForBit) {
  const Membrane m = make_sphere_with_count(482, 3.3);
  const EnergyModel model = build_energy_model(m, discocyte_params(482));
  for (long evaluations : {1L, 2L, 7L, 150L, 600L}) {
    MinimizerOptions o;
    o.force_tolerance = 1e-12;
    o.max_iterations = evaluations;
    o.stagnation_window = 0;
    Eigen::VectorXd x = m.positions;
    const MinimizerSummary s = minimize(MinimizerKind::Lbfgs, model, x, o);
    ASSERT_EQ(s.termination, Termination::MaxIterations) << s.message;

    // The reference: LBFGS++ with an objective that keeps the best point and stops after
    // `evaluations` evaluations (as erythro's monitor does), restarting after a failed line search.
    struct Stop {};
    Eigen::VectorXd best = m.positions;
    double best_e = 0;
    long count = 0;
    auto f = [&](const Eigen::VectorXd& xv, Eigen::VectorXd& g) {
      const double e = model.evaluate({xv.data(), static_cast<std::size_t>(xv.size())}, {g.data(), static_cast<std::size_t>(g.size())});
      if (count == 0 || e <= best_e) {
        best_e = e;
        best = xv;
      }
      if (++count >= evaluations) throw Stop{};
      return e;
    };
    LBFGSpp::LBFGSParam<double> param;
    param.m = o.lbfgs_memory;
    param.epsilon = 0;
    param.epsilon_rel = 0;
    param.past = 0;
    param.max_iterations = 0;
    param.max_linesearch = 40;
    param.linesearch = LBFGSpp::LBFGS_LINESEARCH_BACKTRACKING_STRONG_WOLFE;
    // A line-search failure restarts from the best point with a fresh solver (as erythro does).
    bool stopped = false;
    for (int restart = 0; restart <= o.lbfgs_max_restarts && !stopped; ++restart) {
      LBFGSpp::LBFGSSolver<double> solver(param);
      Eigen::VectorXd xv = best;
      double fx = 0;
      try {
        solver.minimize(f, xv, fx);
        break;
      } catch (const Stop&) {
        stopped = true;
      } catch (const std::exception&) {
      }
    }
    ASSERT_TRUE(stopped);
    EXPECT_TRUE(same_bits(x, best)) << evaluations << " evaluations: max difference " << (x - best).cwiseAbs().maxCoeff();
  }
}

// Beyond one block the threads share the passes: the same iterates for 1 and 2 threads.
TEST(Lbfgs, SameIteratesForAnyThreadCountBeyondOneBlock) {
  const Membrane m = make_sphere_with_count(7682, 3.3);
  ASSERT_GT(3 * m.num_particles(), LbfgsPasses::kSingleBlock);
  const EnergyModel model = build_energy_model(m, discocyte_params(7682));
  const int before = num_threads();
  Eigen::VectorXd first;
  for (int threads : {1, 2}) {
    set_num_threads(threads);
    MinimizerOptions o;
    o.force_tolerance = 1e-12;
    o.max_iterations = 200;
    o.stagnation_window = 0;
    Eigen::VectorXd x = m.positions;
    const MinimizerSummary s = minimize(MinimizerKind::Lbfgs, model, x, o);
    ASSERT_EQ(s.termination, Termination::MaxIterations) << s.message;
    if (threads == 1) first = x;
    else EXPECT_TRUE(same_bits(x, first));
  }
  set_num_threads(before);
}

}  // namespace
}  // namespace erythro
