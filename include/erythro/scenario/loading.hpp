#pragma once
// Minimiser settings shared by the loading scenarios (adhesion, indentation, stretching); the
// loading engine (loading_engine.hpp) applies them.
#include <string_view>
#include <vector>

#include "erythro/energy/energy_model.hpp"
#include "erythro/minimize/minimizer.hpp"

namespace erythro {

// Minimiser defaults for the adhesion and loading steps (the same for 2D and 3D cells), chosen by
// measurement (T4.1, 200 nm; docs/studies/indentation.md): truncated Newton, tolerance 1e-8 of
// the bending term's characteristic force k_b / l (2D 0.0034 pN, 3D 0.00035 pN). The contact
// force needs residual forces this small: adhering with the rest shape's tolerance (1e-6 of the
// largest characteristic force, 5.6 pN for the stiff 2D ring) left the 2D force at 200 nm 2% off
// (1.282 against 1.309 nN, which 1e-9 and 1e-10 confirm to 0.01%). L-BFGS's line searches stop at
// ~0.02-0.05 pN on that ring (round-off); Newton reaches 1e-8 in 5-40 steps per depth, and a
// 20-depth 3D sweep took 1.7 s against 14.6 s with L-BFGS at 1e-7 (same force, 2.761 nN).
MinimizerKind loading_minimizer_default(int dim);
MinimizerOptions loading_minimizer_defaults(int dim);

// Minimises an adhesion or loading step with `kind`. With start_with_lbfgs (a state far from
// equilibrium, e.g. particles just moved onto the substrate) and kind Fire or Newton, L-BFGS runs
// first to options.newton_switch_tolerance (1e-4; or the run's, if looser: cheap far from the
// minimum, slow near it) and `kind` finishes to the run's tolerance (lbfgs-newton makes that
// approach itself). A Newton or lbfgs-newton run that does not converge (e.g. Newton stops as
// Stagnated after newton_stagnation_window steps without progress) is finished by FIRE. The summary covers every
// stage (evaluations and time summed, the last minimiser's termination, "a+b: " before its
// message).
MinimizerSummary minimize_loading(MinimizerKind kind, const EnergyModel& model, Eigen::VectorXd& x,
                                  const MinimizerOptions& options, bool start_with_lbfgs = false);

// The load steps 0, step, 2 step, ..., max (um; the last exactly max): indentation depths,
// bead separations. Refuses (InputError naming max_field / step_field) a max that is not finite
// and > 0, a step outside (0, max], and more than limits::kMaxLoadSteps steps - checked before
// any step is made, so a step of 1e-12 nm is refused, not a list of 2e14 depths.
std::vector<double> evenly_spaced_steps(double max_um, double step_um, std::string_view max_field,
                                        std::string_view step_field);

}  // namespace erythro
