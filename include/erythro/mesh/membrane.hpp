#pragma once
#include <memory>

#include <Eigen/Dense>

#include "erythro/mesh/surface_topology.hpp"

namespace erythro {

// A membrane: particle positions plus (3D) the surface connectivity, and the stress-free
// reference configuration (the initial circle or sphere) from which reference lengths,
// areas and the reference volume are taken.
//
// dim == 2: a closed ring, particle i linked to i-1 and i+1 (mod N), counter-clockwise.
// dim == 3: a closed triangulated surface given by `surface` (outward-oriented triangles).
// Positions are flat: particle i occupies [dim*i, dim*i + dim). Units: um.
struct Membrane {
  int dim = 3;
  std::shared_ptr<const SurfaceTopology> surface;  // null in 2D
  Eigen::VectorXd positions;                       // um, size dim*N
  Eigen::VectorXd reference;                       // um, size dim*N (circle/sphere)
  double reference_radius = 0.0;                   // um, radius of the reference circle/sphere

  int num_particles() const { return static_cast<int>(positions.size()) / dim; }
};

}  // namespace erythro
