#pragma once
// The bending hinge's kernel (thesis Eq. 3.12; header-private to src/energy): written once on its
// scalar type, used by SurfaceBending (evaluate, energy_per_particle, the AD element Hessian) and
// by the fused hinge pass (surface_passes.cpp).
#include <array>
#include <cmath>

#include "point3.hpp"

namespace erythro::detail {

// One hinge's E = k/2 tan^2((alpha - alpha0)/2) (t0 = tan((pi - alpha0)/2)) and, when g is set,
// its gradient in the order a, b, v0, v1, for any scalar type (double: evaluate(); Dual: the
// element Hessian).
template <class T>
[[gnu::always_inline]] inline T hinge_energy(const P3<T>& p0, const P3<T>& p1, const P3<T>& pa,
                                             const P3<T>& pb, double k, double t0, std::array<P3<T>, 4>* g) {
  using std::sqrt;
  using V = P3<T>;
  const V e = p1 - p0;
  const T le = sqrt(e.squaredNorm());
  const T il = 1.0 / le;
  const V n0 = e.cross(pa - p0), n1 = (-e).cross(pb - p1);
  const T iq0 = 1.0 / n0.squaredNorm(), iq1 = 1.0 / n1.squaredNorm();
  const T inv = sqrt(iq0 * iq1);
  // beta (signed, convex > 0): cos = n0.n1/|n0||n1|, sin = (n0 x n1).ehat/|n0||n1|.
  const T c = n0.dot(n1) * inv;
  const T sn = n0.cross(n1).dot(e) * (inv * il);
  // tau = tan(beta/2); alpha = pi - beta, so (alpha - alpha0)/2 = (pi - alpha0)/2 - beta/2 and
  // t = tan((alpha - alpha0)/2) = (T0 - tau)/(1 + T0 tau), T0 = tan((pi - alpha0)/2).
  // tau = sin/(1 + cos) near beta = 0, (1 - cos)/sin near |beta| = pi: the numerator and
  // denominator selected, then one division (no branch: the batched loop vectorises).
  const bool near = c > -0.5;
  const T tau = (near ? sn : T(1.0 - c)) / (near ? T(1.0 + c) : sn);
  const T t = (t0 - tau) / (1.0 + t0 * tau);
  if (g) {
    const T de_dalpha = 0.5 * k * t * (1.0 + t * t);
    // Gradient of the dihedral angle (Bridson et al. 2003), in terms of alpha.
    const V m0 = iq0 * n0, m1 = iq1 * n1;
    const V ga = le * m0;
    const V gb = le * m1;
    const V g0 = ((pa - p1).dot(e) * il) * m0 + ((pb - p1).dot(e) * il) * m1;
    const V g1 = -(ga + gb + g0);  // translation invariance: the four gradients sum to zero
    (*g)[0] = de_dalpha * ga;
    (*g)[1] = de_dalpha * gb;
    (*g)[2] = de_dalpha * g0;
    (*g)[3] = de_dalpha * g1;
  }
  return 0.5 * k * t * t;
}


}  // namespace erythro::detail
