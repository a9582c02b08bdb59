#pragma once
#include <string>
#include <vector>

#include <Eigen/Core>

#include "erythro/analysis/discocyte_reference.hpp"
#include "erythro/mesh/membrane.hpp"

namespace erythro {

// Measurements of a resting shape, in the shape's principal frame: origin at the centroid,
// the axis of least gyration as the symmetry axis ("z"; the 2D ring's "y"), the axis of largest
// gyration as "x". All lengths um, areas um^2, volumes um^3.
struct ShapeMetrics {
  int dim = 3;
  double diameter_um = 0;        // extent along x (the largest principal axis)
  double diameter_minor_um = 0;  // 3D: extent along the middle principal axis (= diameter if axisymmetric)
  double thickness_max_um = 0;   // max over the section of (upper - lower) along the symmetry axis
  double thickness_min_um = 0;   // thickness on the symmetry axis, at the centre
  double area_um2 = 0;           // 3D surface area
  double perimeter_um = 0;       // 2D ring length
  double volume_um3 = 0;         // 3D enclosed volume
  double section_area_um2 = 0;   // 2D enclosed area
  double reduced_volume = 0;     // 3D: 6 sqrt(pi) V / A^1.5; 2D: reduced area 4 pi A / P^2
  Eigen::Vector3d gyration_eigenvalues{0, 0, 0};  // um^2, descending (2D: third is 0)
  std::string branch;            // e.g. "oblate-axisymmetric", "triaxial", "prolate", "spherical"
  std::string concavity;         // "biconcave", "convex", "cup" (stomatocyte-like)
  // The cross-section as a closed polyline in the principal frame, points (x, z) in um:
  // 2D: the ring itself; 3D: the intersection with the x-z principal plane.
  std::vector<Eigen::Vector2d> section;
};

ShapeMetrics measure_shape(const Membrane& membrane);

// Deviation of a cross-section (points in the principal frame) from a reference profile.
// Alignment: both centred (ours at the centroid, theirs at r = z = 0), symmetry axes
// coincident, no scaling. rms_um over the closest-point distances from our points to their curve
// and from their curve's points to ours (both directions); max_um is the larger of the two
// one-sided maxima (the Hausdorff distance).
struct ProfileDeviation {
  double rms_um = 0;
  double max_um = 0;
};
ProfileDeviation compare_to_reference(const std::vector<Eigen::Vector2d>& section,
                                      const DiscocyteProfile& reference);

}  // namespace erythro
