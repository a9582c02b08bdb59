#include "rest_flags.hpp"

#include "erythro/config/case_file.hpp"
#include "erythro/config/presets.hpp"
#include "erythro/config/quantity.hpp"
#include "erythro/core/error.hpp"

namespace erythro::cli {

void add_rest_flags(CLI::App* sub, RestFlags& f, const std::string& scope) {
  sub->add_option("--preset", f.preset, "parameter set (erythro presets lists them)");
  sub->add_option("--start-preset", f.start_preset,
                  "rest shape: minimise first with this preset's coefficients, then with the run's (continuation to "
                  "another branch, e.g. --preset T6.1 --start-preset T3.3 for T6.1's biconcave discocyte)");
  sub->add_option("--case", f.case_file, "TOML case file with [case], [model], [run] (flags override it)");
  sub->add_option("--n", f.n, "particles of the first rest stage (3D: a geodesic count, e.g. 122, 482, 1922)");
  sub->add_option("--refine", f.refine, "adaptive refinements of the resting shape (0-4)");
  sub->add_option("--set", f.sets, "model value KEY=VALUE with its unit, e.g. k_B=5.3e-15J/rad (repeatable)");
  sub->add_option("--scale", f.scales, "multiply a coefficient, KEY=FACTOR, e.g. k_B=0.1 (repeatable)");
  sub->add_option("--scaling", f.scaling, "k/N convention: none (default), multiply_by_n, divide_by_n");
  sub->add_option("--minimizer", f.minimizer,
                  scope + "lbfgs (default), fire, damped (the thesis's damped dynamics) or newton (truncated Newton)");
  sub->add_option("--force-tolerance", f.force_tolerance, scope + "max particle force / force scale (default 1e-6)");
  sub->add_option("--max-iterations", f.max_iterations, scope + "iteration limit per stage");
  sub->add_option("--seed", f.seed, "seed of the symmetry-breaking perturbation");
  sub->add_option("--perturbation", f.perturbation, "amplitude of the symmetry-breaking perturbation, e.g. 1nm");
}

RestOptions rest_options_from(const RestFlags& a) {
  CaseFile cf;
  if (!a.case_file.empty()) cf = load_case_file(a.case_file);
  const std::string preset_name = !a.preset.empty() ? a.preset : cf.preset;
  if (preset_name.empty()) throw InputError("--preset", "(none)", "a preset name (erythro presets lists them) or --case FILE");
  const Preset& preset = find_preset(preset_name);
  ModelOverrides ov = cf.model;
  if (a.n) ov.n = *a.n;
  if (!a.scaling.empty()) ov.scaling = parse_coefficient_scaling(a.scaling, "--scaling");
  for (const std::string& s : a.sets) parse_model_setting(s, preset.params.dim, ov);
  RestOptions o;
  o.preset = preset.name;
  o.params = apply_overrides(preset.params, ov);
  for (const std::string& s : a.scales) scale_coefficient(o.params, s);
  o.refine = a.refine.value_or(cf.run.refine.value_or(0));
  if (!a.start_preset.empty()) {
    const Preset& start = find_preset(a.start_preset);
    o.start_preset = start.name;
    o.start_params = start.params;
    o.start_params->n = o.params.n;  // the same mesh
    o.start_params->scaling = o.params.scaling;
  }
  o.minimizer = parse_minimizer(!a.minimizer.empty() ? a.minimizer : cf.run.minimizer.value_or("lbfgs"), "--minimizer");
  if (auto t = a.force_tolerance ? a.force_tolerance : cf.run.force_tolerance) o.minimizer_options.force_tolerance = *t;
  if (auto m = a.max_iterations ? a.max_iterations : cf.run.max_iterations) o.minimizer_options.max_iterations = *m;
  if (auto s = a.seed ? a.seed : cf.run.seed) o.seed = *s;
  if (!a.perturbation.empty()) o.perturbation_um = parse_quantity(a.perturbation, QuantityKind::Length, "--perturbation");
  else if (cf.run.perturbation_um) o.perturbation_um = *cf.run.perturbation_um;
  if (cf.run.snapshot_every) o.snapshot_every = *cf.run.snapshot_every;
  return o;
}

}  // namespace erythro::cli
