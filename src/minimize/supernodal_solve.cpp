#include "supernodal_solve.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>

#include <cholmod.h>

#include "erythro/core/error.hpp"
#include "../core/lanes4.hpp"

namespace erythro::detail {

bool SupernodalSolve::bind(const cholmod_factor_struct& f) {
  n_ = 0;
  if (!f.is_super || !f.is_ll || f.itype != CHOLMOD_INT || f.xtype != CHOLMOD_REAL || f.dtype != CHOLMOD_DOUBLE ||
      f.minor != f.n)
    throw Error("supernodal solve: the factor is not a complete real supernodal LL^T factor with int indices");
  nsuper_ = static_cast<int>(f.nsuper);
  super_ = static_cast<const int*>(f.super);
  pi_ = static_cast<const int*>(f.pi);
  px_ = static_cast<const int*>(f.px);
  s_ = static_cast<const int*>(f.s);
  perm_ = static_cast<const int*>(f.Perm);
  const double* xd = static_cast<const double*>(f.x);
  lf_.resize(f.xsize);
  bool fits = true;
  for (std::size_t i = 0; i < f.xsize; ++i) {
    lf_[i] = static_cast<float>(xd[i]);
    fits = fits && std::isfinite(lf_[i]);
  }
  int rows = 0;
  for (int k = 0; k < static_cast<int>(f.nsuper) && fits; ++k) {
    rows = std::max(rows, pi_[k + 1] - pi_[k]);
    const float* blk = lf_.data() + px_[k];
    for (int j = 0; j < super_[k + 1] - super_[k]; ++j)
      fits = fits && blk[static_cast<std::ptrdiff_t>(j) * (pi_[k + 1] - pi_[k]) + j] > 0;
  }
  if (!fits) return false;
  y_.resize(f.n);
  t_.resize(std::max(rows, 1));
  n_ = static_cast<int>(f.n);
  return true;
}

namespace {

// A load of four floats widened to four lanes of doubles (core/lanes4.hpp).
using F4 = float __attribute__((vector_size(16)));
ERYTHRO_INLINE D4 widen(const float* p) {
  F4 v;
  std::memcpy(&v, p, sizeof v);
  return __builtin_convertvector(v, D4);
}

// w[i] -= (s0 c0[i] + s1 c1[i]) + (s2 c2[i] + s3 c3[i]) for i in [0, n): four columns of a
// supernode at once (a missing column: scale 0).
ERYTHRO_INLINE void sub4(const float* const* c, const double* s, int n, double* __restrict w) {
  const D4 s0 = splat(s[0]), s1 = splat(s[1]), s2 = splat(s[2]), s3 = splat(s[3]);
  int i = 0;
  for (; i + 4 <= n; i += 4)
    store(w + i, load(w + i) - ((s0 * widen(c[0] + i) + s1 * widen(c[1] + i)) + (s2 * widen(c[2] + i) + s3 * widen(c[3] + i))));
  for (; i < n; ++i)
    w[i] -= (s[0] * static_cast<double>(c[0][i]) + s[1] * static_cast<double>(c[1][i])) +
            (s[2] * static_cast<double>(c[2][i]) + s[3] * static_cast<double>(c[3][i]));
}

// out[l] = c_l[0..n) . w[0..n) for four columns, each in four interleaved partial sums added in a
// fixed order.
ERYTHRO_INLINE void dot4(const float* const* c, const double* __restrict w, int n, double* out) {
  D4 a0 = {0, 0, 0, 0}, a1 = a0, a2 = a0, a3 = a0;
  int i = 0;
  for (; i + 4 <= n; i += 4) {
    const D4 wi = load(w + i);
    a0 += widen(c[0] + i) * wi;
    a1 += widen(c[1] + i) * wi;
    a2 += widen(c[2] + i) * wi;
    a3 += widen(c[3] + i) * wi;
  }
  const D4* acc[4] = {&a0, &a1, &a2, &a3};
  for (int l = 0; l < 4; ++l) {
    const D4& a = *acc[l];
    double tail = 0;
    for (int k = i; k < n; ++k) tail += static_cast<double>(c[l][k]) * w[k];
    out[l] = ((a[0] + a[1]) + (a[2] + a[3])) + tail;
  }
}

struct Layout {
  int nsuper;
  const int *super, *pi, *px, *s;
  const float* x;
};

// y = L^-1 y: per supernode, its columns four at a time: the four divided by their diagonal
// entries within the block's triangle, then subtracted, scaled, from every row below it at once
// (w: workspace of the largest supernode's rows).
ERYTHRO_ISA_CLONES void forward(const Layout& f, double* __restrict y, double* __restrict w) {
  for (int k = 0; k < f.nsuper; ++k) {
    const int c0 = f.super[k], nc = f.super[k + 1] - c0, rows = f.pi[k + 1] - f.pi[k];
    const float* blk = f.x + f.px[k];
    const int* idx = f.s + f.pi[k];
    for (int i = 0; i < nc; ++i) w[i] = y[c0 + i];
    for (int i = nc; i < rows; ++i) w[i] = 0;
    for (int j0 = 0; j0 < nc; j0 += 4) {
      const int jn = std::min(4, nc - j0), j1 = j0 + jn;
      const float* col[4];
      double sc[4] = {0, 0, 0, 0};
      for (int l = 0; l < 4; ++l) col[l] = blk + static_cast<std::ptrdiff_t>(j0 + std::min(l, jn - 1)) * rows;
      for (int l = 0; l < jn; ++l) {
        const int j = j0 + l;
        w[j] /= static_cast<double>(col[l][j]);
        sc[l] = w[j];
        for (int i = j + 1; i < j1; ++i) w[i] -= w[j] * static_cast<double>(col[l][i]);
      }
      const float* tail[4] = {col[0] + j1, col[1] + j1, col[2] + j1, col[3] + j1};
      sub4(tail, sc, rows - j1, w + j1);
    }
    for (int i = 0; i < nc; ++i) y[c0 + i] = w[i];
    for (int i = nc; i < rows; ++i) y[idx[i]] += w[i];
  }
}

// y = L^-T y: the supernodes in reverse order, their columns four at a time from the last: the
// four dot products with the rows below the block at once, then the block's triangle.
ERYTHRO_ISA_CLONES void backward(const Layout& f, double* __restrict y, double* __restrict w) {
  for (int k = f.nsuper - 1; k >= 0; --k) {
    const int c0 = f.super[k], nc = f.super[k + 1] - c0, rows = f.pi[k + 1] - f.pi[k];
    const float* blk = f.x + f.px[k];
    const int* idx = f.s + f.pi[k];
    for (int i = 0; i < nc; ++i) w[i] = y[c0 + i];
    for (int i = nc; i < rows; ++i) w[i] = y[idx[i]];
    for (int j1 = nc; j1 > 0; j1 -= 4) {
      const int jn = std::min(4, j1), j0 = j1 - jn;
      const float* col[4];
      for (int l = 0; l < 4; ++l) col[l] = blk + static_cast<std::ptrdiff_t>(j0 + std::min(l, jn - 1)) * rows;
      const float* tail[4] = {col[0] + j1, col[1] + j1, col[2] + j1, col[3] + j1};
      double d[4];
      dot4(tail, w + j1, rows - j1, d);
      for (int l = jn - 1; l >= 0; --l) {
        const int j = j0 + l;
        double v = w[j] - d[l];
        for (int i = j + 1; i < j1; ++i) v -= static_cast<double>(col[l][i]) * w[i];
        w[j] = v / static_cast<double>(col[l][j]);
      }
    }
    for (int i = 0; i < nc; ++i) y[c0 + i] = w[i];
  }
}

}  // namespace

void SupernodalSolve::solve(const Eigen::Ref<const Eigen::VectorXd>& b, Eigen::Ref<Eigen::VectorXd> x) {
  const Layout f{nsuper_, super_, pi_, px_, s_, lf_.data()};
  for (int k = 0; k < n_; ++k) y_[k] = b[perm_[k]];
  forward(f, y_.data(), t_.data());
  backward(f, y_.data(), t_.data());
  for (int k = 0; k < n_; ++k) x[perm_[k]] = y_[k];
}

}  // namespace erythro::detail
