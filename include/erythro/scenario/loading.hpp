#pragma once
// Minimiser settings shared by the loading scenarios (adhesion, indentation).
#include "erythro/energy/energy_model.hpp"
#include "erythro/minimize/minimizer.hpp"

namespace erythro {

// Minimiser defaults for the adhesion and loading steps of a dim-dimensional cell, chosen by
// measurement (T4.1, 200 nm; docs/studies/indentation.md). The contact force needs the residual
// particle forces far below what a rest shape needs: ~0.003 pN or less. Force scale = the bending
// term's characteristic force (k_b / l); tolerance 1e-8 of it (2D 0.0034 pN, 3D 0.00035 pN).
// Truncated Newton reaches it in 5-40 steps per depth. With the first-order minimisers the 2D
// ring's stiff links stop L-BFGS's line searches at ~0.02-0.05 pN (round-off), where the 2D
// force at 200 nm is still 2% off, and a 20-depth 3D sweep took 14.6 s with L-BFGS against 1.7 s
// with Newton at the same force (2.7612 nN).
MinimizerKind loading_minimizer_default(int dim);
MinimizerOptions loading_minimizer_defaults(int dim);

// Minimises an adhesion or loading step with `kind`. With start_with_lbfgs (a state far from
// equilibrium, e.g. particles just moved onto the substrate) and kind Fire or Newton, L-BFGS runs
// first (cheap far from the minimum; on the stiff 2D ring it stops at its round-off floor) and
// `kind` finishes. A Newton run that does not converge (it stops as Stagnated after
// newton_stagnation_window steps without progress) is finished by FIRE. The summary covers every
// stage (evaluations and time summed, the last minimiser's termination, "a+b: " before its
// message).
MinimizerSummary minimize_loading(MinimizerKind kind, const EnergyModel& model, Eigen::VectorXd& x,
                                  const MinimizerOptions& options, bool start_with_lbfgs = false);

// options with force_scale_pN set to the characteristic force of the model's bending term
// (unless already set): the scale of the loading tolerances above.
MinimizerOptions with_bending_force_scale(const EnergyModel& model, MinimizerOptions options);

}  // namespace erythro
