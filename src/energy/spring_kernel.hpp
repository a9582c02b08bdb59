#pragma once
// The stretching spring's kernel (thesis Eq. 3.10; header-private to src/energy): used by
// SurfaceStretch and by the fused hinge pass (surface_passes.cpp), so both sum the same bits.
#include <array>
#include <cmath>

#include "point3.hpp"

namespace erythro::detail {

// One spring's E = k/2 (l - l0)^2 between pa and pb and, when g is set, its gradient (ends a, b).
[[gnu::always_inline]] inline double spring_energy(const P3<double>& pa, const P3<double>& pb, double k, double l0,
                                                   std::array<P3<double>, 2>* g) {
  const P3<double> d = pb - pa;
  const double l = std::sqrt(d.squaredNorm());
  const double dl = l - l0;
  if (g) {
    const P3<double> f = (k * dl / l) * d;
    (*g)[0] = -f;
    (*g)[1] = f;
  }
  return 0.5 * k * dl * dl;
}

}  // namespace erythro::detail
