#include "lbfgs_passes.hpp"

#include <algorithm>
#include <type_traits>

#include "erythro/core/parallel.hpp"
#include "../core/lanes4.hpp"

namespace erythro::detail {

LbfgsPasses::LbfgsPasses(std::ptrdiff_t n)
    : n_(n),
      block_(n <= kSingleBlock ? std::max<std::ptrdiff_t>(n, 1) : kBlock),
      blocks_(static_cast<int>((n + block_ - 1) / block_)),
      partial_(static_cast<std::size_t>(std::max(blocks_, 1))) {}

namespace {

using Kind = LbfgsPasses::Kind;
using Args = LbfgsPasses::Args;

// Entry i as T: four lanes from i (D4) or the one value (double).
template <class T>
ERYTHRO_INLINE T ld(const double* q) {
  if constexpr (std::is_same_v<T, D4>) return load(q);
  else return *q;
}
ERYTHRO_INLINE void st(double* q, D4 v) { store(q, v); }
ERYTHRO_INLINE void st(double* q, double v) { *q = v; }

// The dot products a pass returns.
template <Kind K>
constexpr int dots() {
  if constexpr (K == Kind::Correction) return 3;
  if constexpr (K == Kind::Negate) return 2;
  if constexpr (K == Kind::Step || K == Kind::Copy) return 0;
  return 1;
}

// The pass's element operation on entries [i, i + 4) (T = D4) or on entry i (T = double): writes
// its outputs and stores its products (the terms of its dot products) in p.
template <Kind K, class T>
ERYTHRO_INLINE void element(const Args& g, std::ptrdiff_t i, T* p) {
  T a, b;
  if constexpr (std::is_same_v<T, D4>) {
    a = splat(g.a);
    b = splat(g.b);
  } else {
    a = g.a;
    b = g.b;
  }
  if constexpr (K == Kind::ScaleDot) {
    const T o = a * ld<T>(g.u + i);
    st(g.out + i, o);
    p[0] = ld<T>(g.w + i) * o;
  } else if constexpr (K == Kind::SubDot) {
    const T o = ld<T>(g.out + i) - a * ld<T>(g.u + i);
    st(g.out + i, o);
    p[0] = ld<T>(g.w + i) * o;
  } else if constexpr (K == Kind::SubDivDot) {
    const T o = (ld<T>(g.out + i) - a * ld<T>(g.u + i)) / b;
    st(g.out + i, o);
    p[0] = ld<T>(g.w + i) * o;
  } else if constexpr (K == Kind::AddDot) {
    const T o = ld<T>(g.out + i) + a * ld<T>(g.u + i);
    st(g.out + i, o);
    p[0] = ld<T>(g.w + i) * o;
  } else if constexpr (K == Kind::Correction) {
    const T s = ld<T>(g.u + i) - ld<T>(g.v + i), g1 = ld<T>(g.w + i), y = g1 - ld<T>(g.z + i);
    st(g.out + i, s);
    st(g.out2 + i, y);
    p[0] = s * y;
    p[1] = y * y;
    p[2] = g1 * g1;
  } else if constexpr (K == Kind::Negate) {
    const T gi = ld<T>(g.u + i), d = -gi;
    st(g.out + i, d);
    p[0] = d * d;
    p[1] = gi * d;
  } else if constexpr (K == Kind::Dot) {
    p[0] = ld<T>(g.u + i) * ld<T>(g.v + i);
  } else if constexpr (K == Kind::Step) {
    st(g.out + i, ld<T>(g.u + i) + a * ld<T>(g.v + i));
  } else {
    static_assert(K == Kind::Copy);
    st(g.out + i, ld<T>(g.u + i));
  }
}

// Entries [lo, hi) as one block: the element operation on each, and each dot product summed as
// Eigen 3.4 sums a vectorised reduction on SSE2 (Redux.h, LinearVectorizedTraversal, a start that
// needs no peeling): packets P0 = (t0, t1) and P1 = (t2, t3), then P0 += (t_4k, t_4k+1) and
// P1 += (t_4k+2, t_4k+3) while four entries are left, P0 += P1, one more P0 += (t, t') if two are
// left, the sum P0[0] + P0[1], then the last entry if one is left; one or no entry: t0 or 0.
template <Kind K>
ERYTHRO_INLINE std::array<double, 3> block(const Args& g, std::ptrdiff_t lo, std::ptrdiff_t hi) {
  constexpr int nd = dots<K>();
  std::array<double, 3> r{0.0, 0.0, 0.0};
  const std::ptrdiff_t len = hi - lo;
  if constexpr (nd == 0) {
    std::ptrdiff_t i = lo;
    for (; i + 4 <= hi; i += 4) element<K, D4>(g, i, nullptr);
    for (; i < hi; ++i) element<K, double>(g, i, nullptr);
    return r;
  } else {
    double p[nd], q[nd];
    if (len <= 0) return r;
    if (len == 1) {
      element<K, double>(g, lo, p);
      for (int d = 0; d < nd; ++d) r[static_cast<std::size_t>(d)] = p[d];
      return r;
    }
    const std::ptrdiff_t len4 = len / 4 * 4, len2 = len / 2 * 2;
    if (len4 == 0) {
      element<K, double>(g, lo, p);
      element<K, double>(g, lo + 1, q);
      for (int d = 0; d < nd; ++d) r[static_cast<std::size_t>(d)] = p[d] + q[d];
    } else {
      D4 acc[nd], t[nd];
      element<K, D4>(g, lo, acc);
      for (std::ptrdiff_t k = 4; k < len4; k += 4) {
        element<K, D4>(g, lo + k, t);
        for (int d = 0; d < nd; ++d) acc[d] += t[d];
      }
      double l0[nd], l1[nd];
      for (int d = 0; d < nd; ++d) {
        l0[d] = acc[d][0] + acc[d][2];
        l1[d] = acc[d][1] + acc[d][3];
      }
      if (len2 > len4) {
        element<K, double>(g, lo + len4, p);
        element<K, double>(g, lo + len4 + 1, q);
        for (int d = 0; d < nd; ++d) {
          l0[d] += p[d];
          l1[d] += q[d];
        }
      }
      for (int d = 0; d < nd; ++d) r[static_cast<std::size_t>(d)] = l0[d] + l1[d];
    }
    if (len > len2) {
      element<K, double>(g, lo + len2, p);
      for (int d = 0; d < nd; ++d) r[static_cast<std::size_t>(d)] += p[d];
    }
    return r;
  }
}

using BlockFn = std::array<double, 3> (*)(const Args&, std::ptrdiff_t, std::ptrdiff_t);

// One clone set per kind (target_clones takes functions, not templates).
#define ERYTHRO_PASS_BLOCK(name, kind) \
  ERYTHRO_ISA_CLONES std::array<double, 3> name(const Args& g, std::ptrdiff_t lo, std::ptrdiff_t hi) { return block<kind>(g, lo, hi); }
ERYTHRO_PASS_BLOCK(block_scale_dot, Kind::ScaleDot)
ERYTHRO_PASS_BLOCK(block_sub_dot, Kind::SubDot)
ERYTHRO_PASS_BLOCK(block_sub_div_dot, Kind::SubDivDot)
ERYTHRO_PASS_BLOCK(block_add_dot, Kind::AddDot)
ERYTHRO_PASS_BLOCK(block_correction, Kind::Correction)
ERYTHRO_PASS_BLOCK(block_negate, Kind::Negate)
ERYTHRO_PASS_BLOCK(block_dot, Kind::Dot)
ERYTHRO_PASS_BLOCK(block_step, Kind::Step)
ERYTHRO_PASS_BLOCK(block_copy, Kind::Copy)
#undef ERYTHRO_PASS_BLOCK

BlockFn block_fn(Kind k) {
  switch (k) {
    case Kind::ScaleDot: return block_scale_dot;
    case Kind::SubDot: return block_sub_dot;
    case Kind::SubDivDot: return block_sub_div_dot;
    case Kind::AddDot: return block_add_dot;
    case Kind::Correction: return block_correction;
    case Kind::Negate: return block_negate;
    case Kind::Dot: return block_dot;
    case Kind::Step: return block_step;
    case Kind::Copy: return block_copy;
  }
  return block_copy;
}

}  // namespace

std::array<double, 3> LbfgsPasses::run(Kind kind, const Args& args) {
  const BlockFn fn = block_fn(kind);
  if (blocks_ <= 1) return fn(args, 0, n_);
  // Contiguous shares of the blocks (a team of one: all of them); each block's sum is the same
  // whoever computes it.
  auto body = [&](int me, int size) {
    for (int b = me * blocks_ / size; b < (me + 1) * blocks_ / size; ++b) {
      const std::ptrdiff_t lo = static_cast<std::ptrdiff_t>(b) * block_;
      partial_[static_cast<std::size_t>(b)] = fn(args, lo, std::min(n_, lo + block_));
    }
  };
  run_team(std::min(num_threads(), blocks_), body);
  std::array<double, 3> r = partial_[0];
  for (int b = 1; b < blocks_; ++b)
    for (std::size_t d = 0; d < 3; ++d) r[d] += partial_[static_cast<std::size_t>(b)][d];
  return r;
}

double LbfgsPasses::scale_dot(double* out, double a, const double* u, const double* w) {
  return run(Kind::ScaleDot, Args{.out = out, .u = u, .w = w, .a = a})[0];
}
double LbfgsPasses::sub_dot(double* out, double a, const double* u, const double* w) {
  return run(Kind::SubDot, Args{.out = out, .u = u, .w = w, .a = a})[0];
}
double LbfgsPasses::sub_div_dot(double* out, double a, const double* u, double theta, const double* w) {
  return run(Kind::SubDivDot, Args{.out = out, .u = u, .w = w, .a = a, .b = theta})[0];
}
double LbfgsPasses::add_dot(double* out, double a, const double* u, const double* w) {
  return run(Kind::AddDot, Args{.out = out, .u = u, .w = w, .a = a})[0];
}
std::array<double, 3> LbfgsPasses::correction(double* s, double* y, const double* x1, const double* x0,
                                              const double* g1, const double* g0) {
  return run(Kind::Correction, Args{.out = s, .out2 = y, .u = x1, .v = x0, .w = g1, .z = g0});
}
std::array<double, 2> LbfgsPasses::negate(double* d, const double* g) {
  const auto r = run(Kind::Negate, Args{.out = d, .u = g});
  return {r[0], r[1]};
}
double LbfgsPasses::dot(const double* a, const double* b) { return run(Kind::Dot, Args{.u = a, .v = b})[0]; }
void LbfgsPasses::step(double* x, const double* x0, double t, const double* d) {
  run(Kind::Step, Args{.out = x, .u = x0, .v = d, .a = t});
}
void LbfgsPasses::copy(double* dst, const double* src) { run(Kind::Copy, Args{.out = dst, .u = src}); }

LbfgsHistory::LbfgsHistory(std::ptrdiff_t n, int m)
    : n_(n), m_(m), s_(n, m), y_(n, m), ys_(static_cast<std::size_t>(m)), alpha_(static_cast<std::size_t>(m)) {
  clear();
}

void LbfgsHistory::clear() {
  ncorr_ = 0;
  ptr_ = m_;  // so that ptr % m == 0 at the first pair
  theta_ = 1.0;
}

double LbfgsHistory::add(LbfgsPasses& passes, const double* x1, const double* x0, const double* g1, const double* g0) {
  const int loc = ptr_ % m_;
  const auto [sy, yy, gg] = passes.correction(s(loc), y(loc), x1, x0, g1, g0);
  ys_[static_cast<std::size_t>(loc)] = sy;
  theta_ = yy / sy;
  if (ncorr_ < m_) ++ncorr_;
  ptr_ = loc + 1;
  return gg;
}

double LbfgsHistory::direction(LbfgsPasses& passes, double* drt, const double* g) {
  // Loop 1 from the newest pair to the oldest, then loop 2 back; each pass's dot product is the
  // next pass's coefficient (the last one: g . drt).
  int j = (ptr_ % m_ + m_ - 1) % m_;
  double d = passes.scale_dot(drt, -1.0, g, s(j));
  for (int i = 0; i < ncorr_; ++i) {
    const double a = alpha_[static_cast<std::size_t>(j)] = d / ys_[static_cast<std::size_t>(j)];
    if (i + 1 < ncorr_) {
      const int jn = (j + m_ - 1) % m_;
      d = passes.sub_dot(drt, a, y(j), s(jn));
      j = jn;
    } else {
      d = passes.sub_div_dot(drt, a, y(j), theta_, y(j));
    }
  }
  for (int i = 0; i < ncorr_; ++i) {
    const double beta = d / ys_[static_cast<std::size_t>(j)];
    const int jn = (j + 1) % m_;
    d = passes.add_dot(drt, alpha_[static_cast<std::size_t>(j)] - beta, s(j), i + 1 < ncorr_ ? y(jn) : g);
    j = jn;
  }
  return d;
}

}  // namespace erythro::detail
