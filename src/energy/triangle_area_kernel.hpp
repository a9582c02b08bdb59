#pragma once
// The local-area triangle's kernel (thesis Eq. 3.11; header-private to src/energy): written once on
// its scalar type, used by SurfaceLocalArea (evaluate, the AD element Hessian) and by the fused
// triangle pass (surface_passes.cpp).
#include <array>
#include <cmath>

#include "point3.hpp"

namespace erythro::detail {

// One triangle's E = k/2 (A - A0)^2 and its gradient (g[m] = dE/dp_m), for any scalar type.
template <class T>
[[gnu::always_inline]] inline T triangle_area_energy(const P3<T>& p0, const P3<T>& p1, const P3<T>& p2,
                                                     double k, double a0, std::array<P3<T>, 3>* g) {
  using std::sqrt;
  const P3<T> n = (p1 - p0).cross(p2 - p0);
  const T twice_area = sqrt(n.squaredNorm());
  const T da = 0.5 * twice_area - a0;
  if (g) {
    // dA/dx_i = 1/2 nhat x (edge opposite i, counter-clockwise).
    const P3<T> c = T((0.5 * k) * da / twice_area) * n;
    (*g)[0] = c.cross(p2 - p1);
    (*g)[1] = c.cross(p0 - p2);
    (*g)[2] = c.cross(p1 - p0);
  }
  return (0.5 * k) * da * da;
}

}  // namespace erythro::detail
