#pragma once
// The signed exterior dihedral angle of a hinge and its gradient (header-private to src/energy).
// Same geometry as SurfaceBending (surface_bending.cpp), written in terms of beta = pi - alpha.
#include <cmath>
#include <span>

#include <Eigen/Dense>

#include "erythro/mesh/surface_topology.hpp"
#include "vec3.hpp"

namespace erythro::detail {

// With e = v1 - v0, n0 = e x (a - v0) (outward normal of t0 = (v0, v1, a)) and
// n1 = (v0 - v1) x (b - v1) (outward normal of t1 = (v1, v0, b)):
// beta = atan2((n0 x n1).ehat, n0.n1), positive on a convex hinge, in (-pi, pi).
// T: double, or a Dual (element_hessian.hpp) to differentiate the gradient once more.
template <class T>
struct HingeGeometryT {
  using V = Eigen::Matrix<T, 3, 1>;
  T beta;    // exterior angle, radians
  T length;  // |e|, um
  V e_hat;   // e / |e|: d|e|/dx_v1 = e_hat = -d|e|/dx_v0
  // dbeta/dx of a, b, v0, v1 (1/um); filled by hinge_geometry(..., true) only. They sum to zero.
  V ga, gb, g0, g1;
};
using HingeGeometry = HingeGeometryT<double>;

template <class T>
HingeGeometryT<T> hinge_geometry(const Eigen::Matrix<T, 3, 1>& p0, const Eigen::Matrix<T, 3, 1>& p1,
                                 const Eigen::Matrix<T, 3, 1>& pa, const Eigen::Matrix<T, 3, 1>& pb, bool want_grad) {
  using std::atan2;
  using std::sqrt;
  using V = Eigen::Matrix<T, 3, 1>;
  const V e = p1 - p0;
  const T le = sqrt(e.squaredNorm());
  const T il = 1.0 / le;
  const V n0 = e.cross(pa - p0), n1 = (-e).cross(pb - p1);
  HingeGeometryT<T> g;
  g.beta = atan2(T(n0.cross(n1).dot(e) * il), T(n0.dot(n1)));
  g.length = le;
  g.e_hat = il * e;
  if (want_grad) {
    // Gradient of the dihedral angle (Bridson et al. 2003), as in SurfaceBending but for
    // beta = pi - alpha: each of the four vectors there changes sign.
    const V m0 = n0 / n0.squaredNorm(), m1 = n1 / n1.squaredNorm();
    g.ga = -le * m0;
    g.gb = -le * m1;
    g.g0 = -(((pa - p1).dot(e) * il) * m0 + ((pb - p1).dot(e) * il) * m1);
    g.g1 = -(g.ga + g.gb + g.g0);
  } else {
    g.ga = g.gb = g.g0 = g.g1 = V::Zero();
  }
  return g;
}

inline HingeGeometry hinge_geometry(std::span<const double> x, const Hinge& h, bool want_grad) {
  return hinge_geometry<double>(load3(x, h.v0), load3(x, h.v1), load3(x, h.a), load3(x, h.b), want_grad);
}

}  // namespace erythro::detail
