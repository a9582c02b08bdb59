#pragma once
// The rest-with-beads search of the stretching scenario (thesis Sec. 6.2.3, Fig. 6.3): the bead
// separation at which the cell, attached to both beads, carries no axial load.
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "erythro/minimize/minimizer.hpp"

namespace erythro {

// A point of the search: the state minimised at one bead separation.
struct RestWithBeadsPoint {
  double separation_um = 0;   // bead centre distance
  double axial_um = 0, transverse_um = 0;
  double energy = 0;          // pN*um, total (membrane + bead contact)
  double load_pN = 0;         // axial force per bead the cell needs (> 0: the cell is stretched)
  bool converged = false;
};

// A minimised state: its point, positions (size 3N, um) and the minimisation's summary.
struct BeadRestState {
  RestWithBeadsPoint point;
  Eigen::VectorXd x;
  MinimizerSummary summary;
};

struct RestSearchOptions {
  double scan_step_um = 0.1;          // the first step from the touching separation, and the
                                      // spacing of the curve points; > 0
  double load_tolerance_pN = 0.01;    // |load| at which the search stops; > 0
  int curve_points = 1;               // extra separations each side of the result, >= 0
  int max_minimisations = 40;         // secant steps before the search gives up
  int max_unbracketed = 8;            // secant steps before the load has changed sign
  double max_secant_jump_um = 1.0;    // longest step while unbracketed, um
  // Throws InputError naming the field.
  void validate() const;
};

struct RestSearchResult {
  bool found = false;       // |load| <= tolerance reached (and no minimisation diverged)
  bool bracketed = false;   // the load changed sign between two separations tried
  bool diverged = false;    // a minimisation diverged (the search stopped there)
  BeadRestState best;       // found: the unloaded state; else (bracketed) the state of least
                            // |load|, or (not bracketed) the touching separation's state
  std::string failure;      // why none was found (empty when found)
  std::vector<RestWithBeadsPoint> curve;  // every separation minimised, by separation
  int minimisations = 0;        // in all, the curve's included
  int curve_minimisations = 0;  // of them for the curve points either side of the result
};

// Minimises the cell at `separation`, starting from `from` (its x at from.point.separation_um):
// the caller's model, predictor and measurement. Throws InputError when the separation cannot be
// taken (e.g. a bead would pass through the cell).
using BeadRestSolver = std::function<BeadRestState(double separation, const BeadRestState& from)>;

// From `start` (the patches on the beads at the touching separation start.point.separation_um)
// the load is found there and one scan step further (inwards when the cell is stretched, else
// outwards); then secant steps on the load L(S) = dE/dS (unbracketed: at most max_secant_jump_um
// each; once the load has changed sign the bracket is kept, Illinois) until |L| <= tolerance.
// It gives up after max_minimisations steps, after max_unbracketed steps without a sign change,
// when the bracket closes on a jump of the load (no state carries none), or when the next
// separation cannot be taken; the failure says which. Then, when found, curve_points separations
// either side (scan_step_um apart, each from its neighbour) for the energy curve. An InputError
// from the solver outside the secant steps (the first two points, the curve) propagates.
RestSearchResult find_rest_with_beads(const BeadRestState& start, const BeadRestSolver& solve,
                                      const RestSearchOptions& options = {});

}  // namespace erythro
