// supernodal_solve.hpp: z = A^-1 r with a supernodal Cholesky factor A = P^T L L^T P computed by
// CHOLMOD, the triangular solves done here, on a copy of L rounded to float, instead of by
// cholmod_solve. For Newton's preconditioner (newton.cpp), not for exact solves.
//
// Why (issue 17, fifth part; docs/performance.md): Newton's truncated CG takes one solve per
// iteration, ~8 per Newton step against one factorisation per ~10 steps, so in a loading run the
// solves were the largest cost (stretch at N = 1922: 2715 solves, 1.87 s of 3.9 s; L has 1.36
// million entries). cholmod_solve runs one BLAS dtrsv and one dgemv per supernode (Debian's ATLAS:
// the reference dtrsv loop; the baseline ISA, two doubles a vector) and allocates its result each
// call. Here: L's entries stored as float (half the bytes streamed), widened to double in the
// arithmetic, so the operator applied is exactly (L_f L_f^T)^-1 up to double round-off: a fixed
// symmetric positive definite preconditioner, within ~1e-7 relative of M^-1 entry by entry; four
// columns of a supernode at a time; the loops compiled for SSE2 and AVX2 (core/isa_clones.hpp,
// the same bits from either); no allocation per solve. Measured at N = 1922: 0.69 -> 0.41 ms a
// solve, with no more CG iterations.
//
// Private to the minimisers (not an installed header).
#pragma once

#include <vector>

#include <Eigen/Core>

struct cholmod_factor_struct;

namespace erythro::detail {

class SupernodalSolve {
 public:
  // Reads the factor's layout (int indices, supernodal, LL^T, real) and copies its values as
  // float; the factor's pattern must stay alive and unchanged while solve() is used (its values
  // are not read again). False (unbound) when a value does not fit a float: one beyond its range,
  // or a diagonal entry that rounds to zero; the caller then solves with cholmod_solve. Throws
  // erythro::Error for any other kind of factor.
  bool bind(const cholmod_factor_struct& factor);
  void unbind() { n_ = 0; }  // keeps the buffers for the next bind
  bool bound() const { return n_ > 0; }

  // x = (P^T L_f L_f^T P)^-1 b, L_f the factor rounded to float; b and x of length n (may be the
  // same vector).
  void solve(const Eigen::Ref<const Eigen::VectorXd>& b, Eigen::Ref<Eigen::VectorXd> x);

 private:
  int n_ = 0, nsuper_ = 0;
  const int *super_ = nullptr, *pi_ = nullptr, *px_ = nullptr, *s_ = nullptr, *perm_ = nullptr;
  std::vector<float> lf_;  // the factor's values rounded to float
  Eigen::VectorXd y_, t_;  // permuted right-hand side (n), one supernode's rows (its largest count)
};

}  // namespace erythro::detail
