#pragma once
// Minimiser settings shared by the loading scenarios (adhesion, indentation).
#include "erythro/energy/energy_model.hpp"
#include "erythro/minimize/minimizer.hpp"

namespace erythro {

// Minimiser defaults for the adhesion and loading steps of a dim-dimensional cell, chosen by measurement
// (T4.1, 200 nm; docs/studies/indentation.md): the contact force needs the residual particle
// forces below ~0.003 pN, far below what the rest shape needs. Force scale = the bending term's
// characteristic force (k_b / l).
// - 3D: L-BFGS with a 20-pair history (half the evaluations of 10 at N = 1922) and tolerance 1e-7
//   (0.0035 pN): F(200 nm) within 0.001% of the 1e-8 and FIRE results.
// - 2D: FIRE with tolerance 1e-8 (0.0034 pN). The ring's stiff links make L-BFGS's line searches
//   fail at ~0.02-0.05 pN (round-off), where F(200 nm) is still 2% low (1.282 vs 1.308 nN).
MinimizerKind loading_minimizer_default(int dim);
MinimizerOptions loading_minimizer_defaults(int dim);

// Minimises a loading step. With kind == Fire the step starts with L-BFGS (fast to its round-off
// floor on the stiff 2D ring, ~0.02-0.05 pN) and FIRE, which needs no line search, finishes it;
// other kinds run alone. The summary covers both (evaluations and time summed, the last
// minimiser's termination and message, "lbfgs+fire" in the message when both ran).
MinimizerSummary minimize_loading(MinimizerKind kind, const EnergyModel& model, Eigen::VectorXd& x,
                                  const MinimizerOptions& options);

// options with force_scale_pN set to the characteristic force of the model's bending term
// (unless already set): the scale of the loading tolerances above.
MinimizerOptions with_bending_force_scale(const EnergyModel& model, MinimizerOptions options);

}  // namespace erythro
