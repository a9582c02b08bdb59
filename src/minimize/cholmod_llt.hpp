// cholmod_llt.hpp: Eigen's CHOLMOD wrapper with the factor it holds readable, for
// SupernodalSolve (supernodal_solve.hpp), which reads the factor's supernodes. Private to the
// minimisers and their tests and benchmarks (needs CHOLMOD's headers on the include path).
#pragma once

// g++ 12 sees a null outerIndexPtr() in Eigen's CHOLMOD view of a compressed matrix (it never
// is one: the matrices here are compressed and non-empty); a false -Wnull-dereference.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wnull-dereference"
#include <Eigen/CholmodSupport>
#include <Eigen/SparseCore>
#pragma GCC diagnostic pop

namespace erythro::detail {

// CHOLMOD's LL^T of a lower-triangle sparse matrix (double, int indices).
struct CholmodLlt : Eigen::CholmodDecomposition<Eigen::SparseMatrix<double>, Eigen::Lower> {
  const cholmod_factor* factor() const { return m_cholmodFactor; }
};

}  // namespace erythro::detail
