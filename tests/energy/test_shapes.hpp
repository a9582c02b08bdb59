#pragma once
// Perturbed 2D and 3D test shapes with both convex and concave regions.
#include <cmath>
#include <random>

#include "erythro/mesh/generators.hpp"

namespace erythro::testing_support {

// Ring of n particles on r(theta) = r0 + 0.3 r0 cos(4 theta) (concave between the lobes), plus
// random jitter of `noise` um.
inline Membrane lobed_ring(int n, double r0, double noise, unsigned seed) {
  Membrane m = make_ring(n, r0);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-noise, noise);
  for (int i = 0; i < n; ++i) {
    const double th = 2 * M_PI * i / n;
    const double r = r0 * (1 + 0.3 * std::cos(4 * th));
    m.positions[2 * i] = r * std::cos(th) + u(rng);
    m.positions[2 * i + 1] = r * std::sin(th) + u(rng);
  }
  return m;
}

// Sphere squashed into a biconcave-like shape: z scaled by 0.25 + 0.75 (rho/r)^2 (dimpled
// centre), plus random jitter of `noise` um in every coordinate.
inline Membrane dimpled_sphere(int count, double r0, double noise, unsigned seed) {
  Membrane m = make_sphere_with_count(count, r0);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-noise, noise);
  for (int i = 0; i < m.num_particles(); ++i) {
    double* p = m.positions.data() + 3 * i;
    const double rho2 = (p[0] * p[0] + p[1] * p[1]) / (r0 * r0);
    p[2] *= 0.25 + 0.75 * rho2;
    for (int d = 0; d < 3; ++d) p[d] += u(rng);
  }
  return m;
}

}  // namespace erythro::testing_support
