#pragma once
#include <array>
#include <span>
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

// The same map as a linear operator P from coarse to fine positions, for the multilevel solver
// (minimize/multilevel.hpp): fine particle i = sum_k weight[i][k] * coarse particle corner[i][k],
// divided by weight_sum[i] (the barycentric coordinates of its coarse triangle, clamped at 0).
// make_prolongation locates the fine references as prolongate_shape does (same errors), and
// prolongate_shape(c, f) == make_prolongation(c, f).apply(c.positions) bit for bit.
struct Prolongation {
  int coarse_n = 0;                            // coarse particles
  std::vector<std::array<int, 3>> corner;      // per fine particle: its coarse triangle's corners
  std::vector<std::array<double, 3>> weight;   // their barycentric weights (>= 0)
  std::vector<double> weight_sum;              // the weights' sum (> 0)
  int fine_n() const { return static_cast<int>(corner.size()); }
  // P x: coarse_x of size 3 * coarse_n (um) to 3 * fine_n. Throws Error on a size mismatch.
  Eigen::VectorXd apply(const Eigen::VectorXd& coarse_x) const;
  // P^T g: a fine gradient (pN, size 3 * fine_n) to the coarse one (overwritten, size 3 *
  // coarse_n), the exact adjoint of apply (so a coarse step d has fine slope g . P d).
  void apply_transpose(std::span<const double> fine_g, std::span<double> coarse_g) const;
};
Prolongation make_prolongation(const Membrane& coarse, const Membrane& fine);

// The chain of geodesic sphere counts from which a sphere start of n particles can be reached by
// solving on coarser meshes first: n = 30 k^2 + 2 (class II) or 10 k^2 + 2 (class I), and each
// coarser count halves k while it stays >= min_n. Coarsest first, n itself last; {n} when k is
// odd or the first halving falls below min_n.
std::vector<int> coarse_sphere_chain(int n, int min_n);

}  // namespace erythro
