// erythro rest: sphere/circle -> resting shape.
#include <chrono>
#include <cstdio>
#include <optional>
#include <unistd.h>

#include <fmt/format.h>

#include "commands.hpp"
#include "erythro/core/error.hpp"
#include "erythro/config/case_file.hpp"
#include "erythro/config/presets.hpp"
#include "erythro/config/quantity.hpp"
#include "erythro/scenario/rest.hpp"

namespace erythro::cli {
namespace {

struct RestArgs {
  std::string preset, case_file, out = "out/rest", minimizer, scaling, perturbation;
  std::optional<int> n, refine;
  std::optional<double> force_tolerance;
  std::optional<long> max_iterations;
  std::optional<std::uint64_t> seed;
  bool quiet = false;
};

int run_rest_command(const RestArgs& a) {
  CaseFile cf;
  if (!a.case_file.empty()) cf = load_case_file(a.case_file);
  const std::string preset_name = !a.preset.empty() ? a.preset : cf.preset;
  if (preset_name.empty()) throw InputError("--preset", "(none)", "a preset name (erythro presets lists them) or --case FILE");
  const Preset& preset = find_preset(preset_name);
  ModelOverrides ov = cf.model;
  if (a.n) ov.n = *a.n;
  if (!a.scaling.empty()) ov.scaling = parse_coefficient_scaling(a.scaling, "--scaling");
  RestOptions o;
  o.preset = preset.name;
  o.params = apply_overrides(preset.params, ov);
  o.refine = a.refine.value_or(cf.run.refine.value_or(0));
  o.minimizer = parse_minimizer(!a.minimizer.empty() ? a.minimizer : cf.run.minimizer.value_or("lbfgs"), "--minimizer");
  if (auto t = a.force_tolerance ? a.force_tolerance : cf.run.force_tolerance) o.minimizer_options.force_tolerance = *t;
  if (auto m = a.max_iterations ? a.max_iterations : cf.run.max_iterations) o.minimizer_options.max_iterations = *m;
  if (auto s = a.seed ? a.seed : cf.run.seed) o.seed = *s;
  if (!a.perturbation.empty()) o.perturbation_um = parse_quantity(a.perturbation, QuantityKind::Length, "--perturbation");
  else if (cf.run.perturbation_um) o.perturbation_um = *cf.run.perturbation_um;
  if (cf.run.snapshot_every) o.snapshot_every = *cf.run.snapshot_every;
  const bool tty = !a.quiet && isatty(STDERR_FILENO);
  auto last = std::chrono::steady_clock::now();
  if (tty) {
    o.progress = [&](const RestProgress& p) {
      const auto now = std::chrono::steady_clock::now();
      if (now - last < std::chrono::milliseconds(250)) return;
      last = now;
      std::fprintf(stderr, "\r  stage %d  N=%d  iteration %7ld  energy %.6e J  max force %.3e pN (tolerance %.1e)   ",
                   p.stage, p.n, p.iteration, p.energy * 1e-18, p.max_force, p.force_tolerance);
      std::fflush(stderr);
    };
  }
  std::fprintf(stderr, "erythro rest: preset %s, %dD, N=%d, %d refinement(s), minimiser %s\n", o.preset.c_str(),
               o.params.dim, o.params.n, o.refine, to_string(o.minimizer).c_str());
  const RestResult r = run_rest(o);
  if (tty) std::fprintf(stderr, "\r%120s\r", "");
  write_rest_outputs(r, o, a.out);
  std::fputs(rest_summary_json(r, o).c_str(), stdout);
  std::fprintf(stderr, "erythro rest: %s after %ld iterations in %.2f s; D = %.3f um, thickness %.3f / %.3f um (max / centre), %s %s\n",
               r.termination.c_str(), r.iterations, r.wall_s, r.metrics.diameter_um, r.metrics.thickness_max_um,
               r.metrics.thickness_min_um, r.metrics.branch.c_str(), r.metrics.concavity.c_str());
  std::fprintf(stderr, "erythro rest: files in %s (summary.json, profile.csv, energy.csv, shape.vtp, shapes.pvd)\n", a.out.c_str());
  if (r.converged) return kExitOk;
  for (const RestStage& s : r.stages)
    if (s.summary.termination == Termination::Diverged) return kExitDiverged;
  return kExitNotConverged;
}

}  // namespace

Runner add_rest_command(CLI::App& app) {
  auto args = std::make_shared<RestArgs>();
  CLI::App* sub = app.add_subcommand("rest", "Resting shape: circle/sphere -> discocyte (thesis Ch. 3)");
  sub->add_option("--preset", args->preset, "parameter set (erythro presets lists them)");
  sub->add_option("--case", args->case_file, "TOML case file (flags override it)");
  sub->add_option("--n", args->n, "particles of the first stage (3D: a geodesic count, e.g. 122, 482, 1922)");
  sub->add_option("--refine", args->refine, "adaptive refinements after the first stage (0-4)");
  sub->add_option("--minimizer", args->minimizer, "lbfgs (default), fire, damped (the thesis's damped dynamics) or newton (truncated Newton)");
  sub->add_option("--force-tolerance", args->force_tolerance, "convergence: max particle force / force scale (default 1e-6)");
  sub->add_option("--max-iterations", args->max_iterations, "iteration limit per stage");
  sub->add_option("--seed", args->seed, "seed of the symmetry-breaking perturbation");
  sub->add_option("--perturbation", args->perturbation, "amplitude of the symmetry-breaking perturbation, e.g. 1nm");
  sub->add_option("--scaling", args->scaling, "k/N convention: none (default), multiply_by_n, divide_by_n");
  sub->add_option("--out", args->out, "output directory")->capture_default_str();
  sub->add_flag("--quiet", args->quiet, "no progress line");
  return [args] { return run_rest_command(*args); };
}

}  // namespace erythro::cli
