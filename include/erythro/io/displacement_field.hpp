#pragma once
#include <Eigen/Core>

#include "erythro/io/mesh_io.hpp"

namespace erythro {

// The VTK point array "displacement_um": positions minus reference, 3 components per particle
// (2D rings: z = 0). Both vectors dim * N, um.
VtkField displacement_field(int dim, const Eigen::VectorXd& positions, const Eigen::VectorXd& reference);

}  // namespace erythro
