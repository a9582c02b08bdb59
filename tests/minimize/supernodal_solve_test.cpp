// Tests of the preconditioner's own triangular solves (src/minimize/supernodal_solve.hpp)
// against CHOLMOD's solve with the same factor and a dense reference.
#include "../src/minimize/supernodal_solve.hpp"
#include "../src/minimize/cholmod_llt.hpp"

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "erythro/core/error.hpp"

namespace erythro::detail {
namespace {

using SpMat = Eigen::SparseMatrix<double>;


// A symmetric positive definite matrix with the structure of Newton's Hessians: 3x3 blocks on
// the edges of a triangulated n x n grid (closed in one direction, like a sphere's band), random
// entries, made diagonally dominant by `dominance` (> 1: better conditioned).
SpMat grid_matrix(int n, double dominance, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int m = 3 * n * n;
  std::vector<Eigen::Triplet<double>> t;
  std::vector<double> row_sum(static_cast<std::size_t>(m), 0.0);
  auto couple = [&](int a, int b) {
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) {
        const double v = u(rng);
        t.emplace_back(3 * a + r, 3 * b + c, v);
        t.emplace_back(3 * b + c, 3 * a + r, v);
        row_sum[static_cast<std::size_t>(3 * a + r)] += std::abs(v);
        row_sum[static_cast<std::size_t>(3 * b + c)] += std::abs(v);
      }
  };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const int a = i * n + j;
      couple(a, i * n + (j + 1) % n);
      if (i + 1 < n) couple(a, (i + 1) * n + j), couple(a, (i + 1) * n + (j + 1) % n);
    }
  for (int k = 0; k < m; ++k) t.emplace_back(k, k, dominance * row_sum[static_cast<std::size_t>(k)] + 0.1);
  SpMat a(m, m);
  a.setFromTriplets(t.begin(), t.end());
  return SpMat(a.triangularView<Eigen::Lower>());
}

void factorise(CholmodLlt& f, const SpMat& lower) {
  f.setMode(Eigen::CholmodSupernodalLLt);
  f.cholmod().nmethods = 1;
  f.cholmod().method[0].ordering = CHOLMOD_NESDIS;
  f.compute(lower);
  ASSERT_EQ(f.info(), Eigen::Success);
  ASSERT_TRUE(f.factor()->is_super);
}

TEST(SupernodalSolve, AgreesWithTheDoubleSolveToTheFloatRoundingOfTheFactorTimesTheConditionNumber) {
  for (const double dominance : {1.05, 2.0}) {
    const SpMat lower = grid_matrix(14, dominance, 7);  // 588 unknowns, supernodes of many sizes
    CholmodLlt f;
    factorise(f, lower);
    ASSERT_GT(f.factor()->nsuper, 20u);
    SupernodalSolve s;
    ASSERT_TRUE(s.bind(*f.factor()));
    const Eigen::MatrixXd a = Eigen::MatrixXd(lower).selfadjointView<Eigen::Lower>();
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(a);
    const double kappa = eig.eigenvalues().maxCoeff() / eig.eigenvalues().minCoeff();
    std::mt19937 rng(3);
    std::normal_distribution<double> nd;
    for (int trial = 0; trial < 5; ++trial) {
      Eigen::VectorXd b(a.rows());
      for (Eigen::Index i = 0; i < b.size(); ++i) b[i] = nd(rng);
      const Eigen::VectorXd ref = a.llt().solve(b);
      const Eigen::VectorXd chol = f.solve(b);
      Eigen::VectorXd x(b.size());
      s.solve(b, x);
      // Rounding L to float perturbs L L^T by ~2^-24 relative entry by entry, so the solution by
      // at most ~kappa times that (times a modest factor for the n terms of each entry).
      const double bound = 8.0 * kappa * std::ldexp(1.0, -24);
      EXPECT_LT((x - ref).norm() / ref.norm(), bound) << "kappa " << kappa;
      EXPECT_LT((chol - ref).norm() / ref.norm(), 1e-12);
      // ...and not by nothing: the float factor is in use.
      EXPECT_GT((x - ref).norm() / ref.norm(), 1e-12);
    }
  }
}

TEST(SupernodalSolve, IsOneSymmetricLinearOperatorForAConjugateGradient) {
  const SpMat lower = grid_matrix(12, 1.2, 11);
  CholmodLlt f;
  factorise(f, lower);
  SupernodalSolve s;
  ASSERT_TRUE(s.bind(*f.factor()));
  std::mt19937 rng(5);
  std::normal_distribution<double> nd;
  const Eigen::Index m = lower.rows();
  Eigen::VectorXd u(m), v(m), mu(m), mv(m), muv(m), uv(m);
  for (Eigen::Index i = 0; i < m; ++i) u[i] = nd(rng), v[i] = nd(rng);
  s.solve(u, mu);
  s.solve(v, mv);
  // Symmetric: u.(M^-1 v) = v.(M^-1 u), to double round-off (the float factor is one matrix).
  EXPECT_NEAR(u.dot(mv), v.dot(mu), 1e-12 * std::abs(u.dot(mv)) + 1e-14);
  // Linear: M^-1 (u + 2v) = M^-1 u + 2 M^-1 v.
  uv = u + 2 * v;
  s.solve(uv, muv);
  EXPECT_LT((muv - (mu + 2 * mv)).norm(), 1e-12 * muv.norm());
  // Positive definite: u.(M^-1 u) > 0.
  EXPECT_GT(u.dot(mu), 0);
  // The same answer when b and x are one vector, and for a second call (no state carried over).
  Eigen::VectorXd w = u;
  s.solve(w, w);
  EXPECT_EQ(w, mu);
}

TEST(SupernodalSolve, DeclinesAFactorBeyondFloatsRangeAndAnyOtherKindOfFactor) {
  SpMat lower = grid_matrix(10, 1.5, 2);
  lower *= 1e80;  // L ~ 1e40: beyond float
  CholmodLlt f;
  factorise(f, lower);
  SupernodalSolve s;
  EXPECT_FALSE(s.bind(*f.factor()));
  EXPECT_FALSE(s.bound());
  CholmodLlt simplicial;
  simplicial.setMode(Eigen::CholmodSimplicialLLt);
  simplicial.compute(grid_matrix(10, 1.5, 2));
  ASSERT_EQ(simplicial.info(), Eigen::Success);
  EXPECT_THROW(s.bind(*simplicial.factor()), Error);
}

}  // namespace
}  // namespace erythro::detail
