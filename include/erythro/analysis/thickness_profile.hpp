#pragma once
// The thickness of a resting cell against the distance from its symmetry axis: the Evans-Fung
// comparison as a curve (thickness at every radius), not only three numbers (issue 18).
#include <span>
#include <vector>

#include "erythro/analysis/shape_metrics.hpp"
#include "erythro/mesh/discocyte_reference.hpp"
#include "erythro/mesh/membrane.hpp"

namespace erythro {

// Thickness at radius r (um) from the symmetry axis, in the principal frame of `metrics`
// (measured on the same membrane): along the vertical line at distance r from the axis in each of
// `azimuths` directions (3D: angles 2 pi k / azimuths from the frame's x axis; 2D: the ring's two
// sides, x = +-r), top-most minus bottom-most crossing of the surface (3D: the triangles, their
// points linearly interpolated; 2D: the ring's vertical chord). A line that misses the cell has
// thickness 0 (outside it, as the reference profile beyond R0). Per radius: the mean over the
// directions and the smallest and largest (their spread measures how far the cell is from
// axisymmetric). All lengths um.
struct ThicknessProfile {
  std::vector<double> r_um, mean_um, min_um, max_um;
  int azimuths = 0;
};
// Throws InputError for a negative or non-finite radius or azimuths < 1 (3D).
ThicknessProfile thickness_profile(const Membrane& membrane, const ShapeMetrics& metrics, std::span<const double> radii_um,
                                   int azimuths = 16);

// The radii erythro writes (thickness.csv): 0 to 4.5 um in steps of 0.25 um.
std::vector<double> default_thickness_radii_um();

// RMS of (mean thickness - 2 z_ref(r)) over the profile's radii with r <= r_max_um (um); NaN when
// no radius qualifies.
double thickness_rms_um(const ThicknessProfile& profile, const DiscocyteProfile& reference, double r_max_um);

}  // namespace erythro
