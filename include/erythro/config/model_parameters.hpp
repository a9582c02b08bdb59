#pragma once
#include <string>

#include "erythro/config/morphology.hpp"

namespace erythro {

// How the table coefficients of the local terms (2D: k_l, k_b; 3D: k_L, k_A, k_B) are turned
// into per-interaction coefficients (thesis Sec. 3.2.2/3.2.3, "k_base = k/N"; ambiguous, so a
// documented switch). Global terms (k_a, k_V) are never scaled.
//   None        : the value given is the per-interaction coefficient (default).
//   MultiplyByN : the value given is k_base; per-interaction k = k_base * N.
//   DivideByN   : the value given is k; per-interaction k = k / N.
enum class CoefficientScaling { None, MultiplyByN, DivideByN };
std::string to_string(CoefficientScaling s);
// Accepts "none", "multiply_by_n", "divide_by_n"; throws InputError(field, text, allowed).
CoefficientScaling parse_coefficient_scaling(const std::string& text, const std::string& field);

// The physical model of one run, in internal units (core/units.hpp).
struct ModelParameters {
  int dim = 3;                 // 2 (ring) or 3 (surface)
  int n = 482;                 // particle count (3D: must be a geodesic sphere count)
  double radius_um = 3.3;      // r: radius of the initial circle/sphere (um)
  double reduction = 0.6;      // R_A (2D) or R_V (3D): target area/volume over the circle/sphere's, in (0, 1]
  // The coefficients: keys, units, scaling and checks in the coefficient table
  // (config/coefficient_table.hpp), whose rows point at these fields.
  double k_stretch = 0.0;      // k_l (2D) / k_L (3D), pN/um
  double k_bend = 0.0;         // k_b / k_B, pN*um per rad (tan^2 form, dimensionless angle factor)
  double k_area = 0.0;         // 2D: k_a, global area penalty, pN*um; 3D: k_A, local area, pN/um^3
  double k_volume = 0.0;       // 3D: k_V, global volume penalty, pN*um (unused in 2D)
  double alpha0_deg = 180.0;   // spontaneous internal angle, degrees, in (0, 360); 180 = flat
  CoefficientScaling scaling = CoefficientScaling::None;
  Morphology morphology;       // spicule regions, leaflet / area-difference terms (none by default)

  // Throws InputError naming the offending field (with its thesis symbol, e.g. "k_L"), its
  // value and what is allowed: dim not 2/3; n < 3 (2D) or not a geodesic count (3D);
  // radius not positive/finite; reduction outside (0, 1]; a negative or non-finite coefficient;
  // alpha0 outside (0, 360); a bad morphology (Morphology::validate). check_count = false skips
  // the geodesic-count test of n (a mesh read from a file may have any count).
  void validate(bool check_count = true) const;

  // Per-interaction coefficients after `scaling` (what the energy terms use).
  double local_factor() const;  // 1, N, or 1/N
};

}  // namespace erythro
