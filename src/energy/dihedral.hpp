#pragma once
// The signed exterior dihedral angle of a hinge and its gradient (header-private to src/energy).
// Same geometry as SurfaceBending (surface_bending.cpp), written in terms of beta = pi - alpha.
#include <cmath>
#include <span>

#include "erythro/mesh/surface_topology.hpp"
#include "vec3.hpp"

namespace erythro::detail {

// With e = v1 - v0, n0 = e x (a - v0) (outward normal of t0 = (v0, v1, a)) and
// n1 = (v0 - v1) x (b - v1) (outward normal of t1 = (v1, v0, b)):
// beta = atan2((n0 x n1).ehat, n0.n1), positive on a convex hinge, in (-pi, pi).
struct HingeGeometry {
  double beta;    // exterior angle, radians
  double length;  // |e|, um
  V3 e_hat;       // e / |e|: d|e|/dx_v1 = e_hat = -d|e|/dx_v0
  // dbeta/dx of a, b, v0, v1 (1/um); filled by hinge_geometry(..., true) only. They sum to zero.
  V3 ga, gb, g0, g1;
};

inline HingeGeometry hinge_geometry(std::span<const double> x, const Hinge& h, bool want_grad) {
  const V3 p0 = load3(x, h.v0), p1 = load3(x, h.v1);
  const V3 pa = load3(x, h.a), pb = load3(x, h.b);
  const V3 e = p1 - p0;
  const double le = std::sqrt(e.squaredNorm());
  const double il = 1.0 / le;
  const V3 n0 = e.cross(pa - p0), n1 = (-e).cross(pb - p1);
  HingeGeometry g;
  g.beta = std::atan2(n0.cross(n1).dot(e) * il, n0.dot(n1));
  g.length = le;
  g.e_hat = il * e;
  if (want_grad) {
    // Gradient of the dihedral angle (Bridson et al. 2003), as in SurfaceBending but for
    // beta = pi - alpha: each of the four vectors there changes sign.
    const V3 m0 = n0 / n0.squaredNorm(), m1 = n1 / n1.squaredNorm();
    g.ga = -le * m0;
    g.gb = -le * m1;
    g.g0 = -(((pa - p1).dot(e) * il) * m0 + ((pb - p1).dot(e) * il) * m1);
    g.g1 = -(g.ga + g.gb + g.g0);
  } else {
    g.ga = g.gb = g.g0 = g.g1 = V3::Zero();
  }
  return g;
}

}  // namespace erythro::detail
