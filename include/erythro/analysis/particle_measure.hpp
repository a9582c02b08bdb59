#pragma once
#include <Eigen/Core>

#include "erythro/mesh/membrane.hpp"

namespace erythro {

// Each particle's share of the membrane's measure at positions x (size dim*N, um; the membrane
// gives the connectivity): 3D the barycentric area, a third of each incident triangle's area
// (um^2); 2D half of each of its two links (um). The shares sum to the surface's area (ring's
// length). out is resized to N.
void particle_measure(const Membrane& membrane, const Eigen::VectorXd& x, Eigen::VectorXd& out);

}  // namespace erythro
