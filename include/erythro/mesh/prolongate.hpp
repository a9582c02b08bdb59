#pragma once
#include <vector>

#include <Eigen/Dense>

#include "erythro/mesh/membrane.hpp"

namespace erythro {

// Transfer of a deformed coarse shape onto a finer mesh of the same reference sphere (the
// coarse-to-fine start of run_rest). Both membranes are 3D; their reference configurations are
// spheres of the same radius about the same centre (geodesic spheres of any two counts, or a
// sphere and its refinements). Each fine reference vertex is located in the coarse reference
// triangle that the ray from the centre through it crosses (barycentric coordinates from signed
// volumes), and placed at the same barycentric combination of that triangle's deformed corners:
// the piecewise-linear map of the coarse reference onto the coarse shape, evaluated at the fine
// reference. Returns the fine positions (um, size 3 * fine N); the fine membrane is unchanged.
// Throws Error when the two references are not spheres of one radius and centre (to 1e-6
// relative).
Eigen::VectorXd prolongate_shape(const Membrane& coarse, const Membrane& fine);

// The chain of geodesic sphere counts from which a sphere start of n particles can be reached by
// solving on coarser meshes first: n = 30 k^2 + 2 (class II) or 10 k^2 + 2 (class I), and each
// coarser count halves k while it stays >= min_n. Coarsest first, n itself last; {n} when k is
// odd or the first halving falls below min_n.
std::vector<int> coarse_sphere_chain(int n, int min_n);

}  // namespace erythro
