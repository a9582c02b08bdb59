#pragma once
// A plain 3-vector for the element kernels written once on their scalar type (header-private to
// src/energy): double in the batched loops of evaluate() (element_batch.hpp), a Dual for the
// element Hessians (element_hessian.hpp). Eigen's fixed-size vectors carry SSE intrinsics that
// stop the compiler from vectorising a loop across elements; this carries plain arithmetic, in
// the order written: x, y, z; a.b = (ax bx + ay by) + az bz.
#include <array>
#include <span>

namespace erythro::detail {

template <class T>
struct P3 {
  T x, y, z;

  P3 operator+(const P3& o) const { return {x + o.x, y + o.y, z + o.z}; }
  P3 operator-(const P3& o) const { return {x - o.x, y - o.y, z - o.z}; }
  P3 operator-() const { return {-x, -y, -z}; }
  T dot(const P3& o) const { return x * o.x + y * o.y + z * o.z; }
  P3 cross(const P3& o) const { return {y * o.z - z * o.y, z * o.x - x * o.z, x * o.y - y * o.x}; }
  T squaredNorm() const { return dot(*this); }
  const T& operator[](int c) const { return c == 0 ? x : (c == 1 ? y : z); }
};

// s p for a scalar s (double or T).
template <class S, class T>
P3<T> operator*(const S& s, const P3<T>& p) {
  return {T(s * p.x), T(s * p.y), T(s * p.z)};
}

// Particle i of flat positions x (size 3N, um).
inline P3<double> load_p3(std::span<const double> x, int i) {
  const std::size_t b = 3 * static_cast<std::size_t>(i);
  return {x[b], x[b + 1], x[b + 2]};
}

}  // namespace erythro::detail
