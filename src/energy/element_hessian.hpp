#pragma once
// Element Hessians by forward-mode differentiation of an element's analytic gradient (header-
// private to src/energy). A kernel written once as a template on its scalar type gives, with
// double, the gradient that evaluate() adds, and, with Dual<K> (K = the element's coordinates), its
// exact Jacobian - the element Hessian, to round-off, without finite differences
// (Eigen's AutoDiffScalar: value and K directional derivatives carried together).
#include <array>

#include <Eigen/Dense>
#include <unsupported/Eigen/AutoDiff>

#include "erythro/energy/block_hessian.hpp"
#include "point3.hpp"

namespace erythro::detail {

template <int K>
using Dual = Eigen::AutoDiffScalar<Eigen::Matrix<double, K, 1>>;

template <class T>
using Vec3 = Eigen::Matrix<T, 3, 1>;

// Particle m of an element (m < K / D) at coordinates [D m, D m + D) of the element vector, seeded
// as independent variables: derivative of coordinate D m + c is the unit vector e_{D m + c}.
template <int K, int D>
Eigen::Matrix<Dual<K>, D, 1> seed_point(const double* p, int m) {
  Eigen::Matrix<Dual<K>, D, 1> v;
  for (int c = 0; c < D; ++c) v[c] = Dual<K>(p[c], K, D * m + c);
  return v;
}

// Adds the element Hessian (K x K, rows = the gradient of particle m's coordinates as Duals, from
// grads[m]) to h, block (particles[m], particles[n]) for every pair: the element couples only
// its own particles, and grads differentiated w.r.t. the element coordinates give both (m, n)
// and (n, m), so the sum over elements stays symmetric to round-off.
// The same seed as a P3 (point3.hpp), for the kernels written on it (D = 3).
template <int K>
P3<Dual<K>> seed_p3(const double* p, int m) {
  return {Dual<K>(p[0], K, 3 * m), Dual<K>(p[1], K, 3 * m + 1), Dual<K>(p[2], K, 3 * m + 2)};
}

// G: a D-vector of Dual<K> indexed by [] (an Eigen vector or a P3).
template <int K, int D, std::size_t M, class G>
void add_element_hessian(const std::array<int, M>& particles, const std::array<G, M>& grads, BlockHessian& h) {
  static_assert(K == D * static_cast<int>(M));
  double b[D * D];
  for (std::size_t m = 0; m < M; ++m)
    for (std::size_t n = 0; n < M; ++n) {
      for (int r = 0; r < D; ++r)
        for (int c = 0; c < D; ++c) b[r * D + c] = grads[m][r].derivatives()[D * static_cast<int>(n) + c];
      h.add(particles[m], particles[n], b);
    }
}

}  // namespace erythro::detail
