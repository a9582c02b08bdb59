#pragma once
#include <Eigen/Core>

namespace erythro {

// Extents of a 3D point set (x: size 3N, um) along the frame's axes, and across the x axis: the
// largest and smallest extent of its projection on the y-z plane over directions in that plane
// 0.5 deg apart (a cell pulled along x may turn about that axis, which exchanges the y and z
// extents without changing the load). All in um.
struct AxisExtents {
  double x = 0, y = 0, z = 0;
  double width_max = 0, width_min = 0;  // across the x axis
};
AxisExtents axis_extents(const Eigen::VectorXd& x);

// Turns x (size 3N, um) about the x axis so that the major axis of its y-z second moments (about
// their centroid) lies along y. The points' x coordinates are unchanged.
void align_major_axis_with_y(Eigen::VectorXd& x);

}  // namespace erythro
