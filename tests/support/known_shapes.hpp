#pragma once
// Meshes of known shapes for the analysis tests: a mesh's vertices mapped by a function, and the
// Evans-Fung discocyte (thesis Eq. 2.1) made from the unit geodesic sphere.
#include <cmath>
#include <functional>

#include <Eigen/Core>

#include "erythro/mesh/discocyte_reference.hpp"
#include "erythro/mesh/generators.hpp"
#include "erythro/mesh/membrane.hpp"

namespace erythro::test {

inline Membrane map_vertices(Membrane m, const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& f) {
  for (int i = 0; i < m.num_particles(); ++i) m.positions.segment<3>(3 * i) = f(m.positions.segment<3>(3 * i));
  return m;
}

// Unit sphere point (sin t cos p, sin t sin p, cos t) -> (R0 sin t cos p, R0 sin t sin p,
// sign(cos t) z(R0 sin t)) with z of Eq. 2.1; n: the geodesic class II subdivision.
inline Membrane discocyte_mesh(const DiscocyteProfile& prof, int n) {
  return map_vertices(make_icosphere(GeodesicClass::II, n, 1.0), [&](const Eigen::Vector3d& u) {
    const double r = prof.R0_um * std::hypot(u.x(), u.y());
    return Eigen::Vector3d(prof.R0_um * u.x(), prof.R0_um * u.y(), std::copysign(prof.half_thickness(r), u.z()));
  });
}

}  // namespace erythro::test
