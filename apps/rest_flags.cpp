#include "rest_flags.hpp"

#include "commands.hpp"
#include "console.hpp"

#include <charconv>
#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "erythro/config/case_file.hpp"
#include "erythro/config/presets.hpp"
#include "erythro/config/quantity.hpp"
#include "erythro/config/scenario_registry.hpp"
#include "erythro/core/error.hpp"
#include "erythro/io/mesh_io.hpp"

namespace erythro::cli {

void add_rest_flags(CLI::App* sub, RestFlags& f, const std::string& scope) {
  f.command = sub->get_name();
  sub->add_option("--preset", f.preset, "parameter set (erythro presets lists them)");
  sub->add_option("--start", f.start,
                  "rest shape: start from sphere (the perturbed circle/sphere), preset:NAME (minimise first with that "
                  "preset's coefficients, then with the run's: a continuation to another branch) or a mesh FILE (.vtp, "
                  ".off); default: the preset's own start (erythro presets), which gives the thesis's shape, e.g. "
                  "preset:T3.3 for T4.1-3D and T6.1. A start given is kept, with a warning when it rests off the "
                  "thesis's shape class");
  sub->add_flag("--compare-starts", f.compare_starts,
                "rest shape: run every candidate start (the one asked for, the preset's default, the sphere) and list "
                "them in summary.json's start block (the one kept is chosen as without the flag)");
  sub->add_option("--branch", f.branch,
                  "rest shape: which state to keep: first-expected (default: the first start that rests as the preset's "
                  "expected class, in the order asked for, preset default, sphere) or lowest (every start and three more "
                  "paths from the sphere run, and the lowest-energy converged state is kept, whatever its class: an answer "
                  "that does not depend on the path; ~4x the time); default: the preset's own rule (erythro presets --show)");
  sub->add_option("--start-preset", f.start_preset, "rest shape: the same as --start preset:NAME");
  sub->add_option("--case", f.case_file, "TOML case file with [case], [model], [run] (flags override it)");
  sub->add_option("--n", f.n, "particles of the first rest stage (3D: a geodesic count, e.g. 122, 482, 1922)");
  sub->add_option("--refine", f.refine, "adaptive refinements of the resting shape (0-4)");
  sub->add_option("--set", f.sets,
                  "model value KEY=VALUE with its unit, e.g. k_B=5.3e-15J/rad, or a physical modulus in place of a term's "
                  "coefficient: 3D mu, K, K_A, nu, kappa, beta_V (e.g. mu=6uN/m); 2D K_l, B, beta_A (repeatable)");
  sub->add_option("--scale", f.scales, "multiply a coefficient, KEY=FACTOR, e.g. k_B=0.1 (repeatable)");
  sub->add_option("--scaling", f.scaling, "k/N convention: none (default), multiply_by_n, divide_by_n");
  sub->add_option("--coefficients", f.coefficients,
                  "how the preset's coefficients meet the run's N: moduli (default: its physical moduli at its table's N, "
                  "the same at any N), literal (per interaction at any N), thesis_transfer (local ones times N/N_table)");
  sub->add_option("--minimizer", f.minimizer,
                  scope + "lbfgs (the 3D default), fire, damped (the thesis's damped dynamics), newton (trust-region Newton on exact "
                           "Hessians; the 2D default) or lbfgs-newton (L-BFGS to 1e-4, then Newton; the default of 3D spicule stages)");
  sub->add_option("--force-tolerance", f.force_tolerance, scope + "max particle force / force scale (default 1e-6)");
  sub->add_option("--max-iterations", f.max_iterations, scope + "iteration limit per stage");
  sub->add_option("--stage", f.stage,
                  "morphology stage: stomatocyte-III, -II, -I, discocyte, echinocyte-I, -II, -III (spicule regions of "
                  "thesis Table 7.2; stomatocytes: one concave region)");
  sub->add_option("--morphology", f.morphology,
                  "morphology value KEY=VALUE with its unit, e.g. N_spic=12, r_spic=0.55um, L_spic=1.42um, N_web=3; "
                  "2D leaflet term N_sec, d0, k_d, dP_ref, L_i; 3D ADE k_r, da0 (repeatable)");
  sub->add_option("--rest-mesh", f.rest_mesh,
                  "the same as --start FILE: start the rest from this mesh (.vtp, e.g. an earlier run's shape.vtp, or "
                  ".off); it is minimised again with this run's model");
  sub->add_option("--coarse-start", f.coarse_start,
                  fmt::format("rest shape from the sphere (3D): auto (default: solve first on the coarser geodesic spheres "
                              "down to {} particles, each level's shape carried onto the next level's own sphere; off for "
                              "spicule stages), off (the sphere of --n directly), or N (coarse levels down to N particles)",
                              kDefaultCoarseStartMinN));
  sub->add_option("--multilevel", f.multilevel,
                  fmt::format("rest shape from the sphere with L-BFGS (3D, coarse-to-fine start): auto (default: the levels "
                              "of >= {} particles alternate L-BFGS with corrections solved on the coarser levels), off "
                              "(each level by L-BFGS alone), or N (cycles on the levels of >= N particles)",
                              kDefaultMultilevelMinN));
  sub->add_option("--seed", f.seed, "seed of the symmetry-breaking perturbation");
  sub->add_option("--perturbation", f.perturbation, "amplitude of the symmetry-breaking perturbation, e.g. 1nm");
}

namespace {

// A level setting, "auto" (nullopt), "off" (0) or a particle count from 4 to n; InputError naming
// the field otherwise.
std::optional<int> parse_level_setting(const std::string& text, const std::string& field, const std::string& what, int n) {
  if (text == "auto") return std::nullopt;
  if (text == "off") return 0;
  long long v = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (ec != std::errc() || ptr != end || v < 4 || v > n)
    throw InputError(field, text, fmt::format("auto, off, or {}, 4 to --n ({})", what, n));
  return static_cast<int>(v);
}

// The start asked for and where it came from: a flag, the case file's [run] start, else the preset's.
void choose_start(const RestFlags& a, const CaseFile& cf, const Preset& preset, RestBranchOptions& b) {
  std::vector<std::string> given;
  if (!a.start.empty()) given.push_back("--start " + a.start);
  if (!a.start_preset.empty()) given.push_back("--start-preset " + a.start_preset);
  if (!a.rest_mesh.empty()) given.push_back("--rest-mesh " + a.rest_mesh);
  if (given.size() > 1)
    throw InputError("--start", fmt::format("{}", fmt::join(given, " and ")),
                     "one start: --start sphere|preset:NAME|FILE, or one of its aliases --start-preset NAME, --rest-mesh FILE");
  b.preset_start = preset.start;
  b.expected = preset.expected_shape;
  b.compare_starts = a.compare_starts;
  b.keep_lowest = preset.branch_lowest;  // the preset's rule unless --branch says otherwise
  if (a.branch == "first-expected") b.keep_lowest = false;
  if (a.branch == "lowest") {
    b.keep_lowest = true;
  } else if (!a.branch.empty() && a.branch != "first-expected") {
    throw InputError("--branch", a.branch, "first-expected (the default) or lowest");
  }
  b.start = preset.start;
  b.origin = "preset default";
  if (!a.start.empty()) {
    b.start = parse_start(a.start, "--start");
    b.origin = "--start";
  } else if (!a.start_preset.empty()) {
    b.start = StartSpec{StartSpec::Kind::Preset, a.start_preset};
    b.origin = "--start-preset";
  } else if (!a.rest_mesh.empty()) {
    b.start = StartSpec{StartSpec::Kind::File, a.rest_mesh};
    b.origin = "--rest-mesh";
  } else if (cf.run.start) {
    b.start = *cf.run.start;
    b.origin = "case file";
  }
  b.explicit_start = b.origin != "preset default";
}

}  // namespace

RestOptions rest_options_from(const RestFlags& a) { return rest_setup_from(a).rest; }

RestSetup rest_setup_from(const RestFlags& a) {
  CaseFile cf;
  if (!a.case_file.empty()) {
    cf = load_case_file(a.case_file);
    check_case_scenario(a.command, cf.scenario, a.case_file);
  }
  const std::string preset_name = !a.preset.empty() ? a.preset : cf.preset;
  if (preset_name.empty()) throw InputError("--preset", "(none)", "a preset name (erythro presets lists them) or --case FILE");
  const Preset& preset = find_preset(preset_name);
  ModelOverrides ov = cf.model;
  if (a.n) ov.n = *a.n;
  if (!a.scaling.empty()) ov.scaling = parse_coefficient_scaling(a.scaling, "--scaling");
  if (!a.coefficients.empty()) ov.mode = parse_coefficient_mode(a.coefficients, "--coefficients");
  for (const std::string& s : a.sets) parse_model_setting(s, preset.params.dim, ov);
  RestSetup setup;
  RestBranchOptions& b = setup.branches;
  choose_start(a, cf, preset, b);
  RestOptions& o = setup.rest;
  o.preset = preset.name;
  o.params = apply_overrides(preset.params, ov);
  for (const std::string& s : a.scales) scale_coefficient(o.params, s);
  MorphologySettings ms = cf.morphology;
  if (!a.stage.empty()) ms.stage = a.stage;
  for (const std::string& s : a.morphology) parse_morphology_setting(s, ms);
  o.params = apply_morphology(o.params, ms, b.start->kind != StartSpec::Kind::File);
  b.sphere_n = o.params.n;
  set_rest_start(o, *b.start, b.origin);  // the preset found, the file loaded: refused before computing
  b.start.reset();                        // run_rest_branches starts from o's start first
  o.refine = a.refine.value_or(cf.run.refine.value_or(0));
  o.minimizer = !a.minimizer.empty()    ? parse_minimizer(a.minimizer, "--minimizer")
                : cf.run.minimizer      ? parse_minimizer(*cf.run.minimizer, "run.minimizer")
                                        : default_rest_minimizer(o.params);
  if (auto t = a.force_tolerance ? a.force_tolerance : cf.run.force_tolerance) {
    // Looser tolerances stop before the resting shape has formed: T3.2 at 1e-2 "converged" on a
    // round ring of D = 4.5 um (its rest: 8.2 um), at 1 after 5 iterations on the start circle.
    if (!(*t > 0 && *t <= kMaxForceTolerance))
      throw InputError(a.force_tolerance ? "--force-tolerance" : "run.force_tolerance", fmt::format("{}", *t),
                       fmt::format("a tolerance in (0, {:g}] (max particle force / force scale; default 1e-6): a looser "
                                   "one stops before the resting shape has formed", kMaxForceTolerance));
    o.minimizer_options.force_tolerance = *t;
  }
  if (auto m = a.max_iterations ? a.max_iterations : cf.run.max_iterations) o.minimizer_options.max_iterations = *m;
  if (auto s = a.seed ? a.seed : cf.run.seed) o.seed = *s;
  if (!a.perturbation.empty()) o.perturbation_um = parse_quantity(a.perturbation, QuantityKind::Length, "--perturbation");
  else if (cf.run.perturbation_um) o.perturbation_um = *cf.run.perturbation_um;
  if (cf.run.snapshot_every) o.snapshot_every = *cf.run.snapshot_every;
  const auto flag_or_case = [](const std::string& flag, const std::optional<std::string>& key) {
    return !flag.empty() ? flag : key.value_or("");
  };
  if (const std::string coarse = flag_or_case(a.coarse_start, cf.run.coarse_start); !coarse.empty()) {
    if (const auto v = parse_level_setting(coarse, !a.coarse_start.empty() ? "--coarse-start" : "run.coarse_start",
                                           "the smallest coarse level's particle count", o.params.n))
      o.coarse_start_min_n = *v;
    else
      o.coarse_start_min_n.reset();
  }
  if (const std::string multilevel = flag_or_case(a.multilevel, cf.run.multilevel); !multilevel.empty())
    o.multilevel_min_n = parse_level_setting(multilevel, !a.multilevel.empty() ? "--multilevel" : "run.multilevel",
                                             "the smallest particle count of a level solved by multilevel cycles", o.params.n)
                             .value_or(kDefaultMultilevelMinN);
  return setup;
}

std::string coefficients_text(const ModelParameters& p) {
  std::string out = "coefficients " + to_string(p.mode);
  if (p.mode != CoefficientMode::Literal) out += " (table N=" + std::to_string(p.coefficient_n()) + ")";
  if (p.moduli.any()) out += ", moduli given";
  return out;
}

std::string start_text(const RestSetup& s) { return start_of(s.rest).label() + " (" + s.branches.origin + ")"; }

void print_rest_start(const char* command, const RestResult& r) {
  if (!r.start) return;
  say("%s: %s\n", command, rest_start_account(*r.start).c_str());
  if (r.start->branches.size() > 1)
    for (const RestBranch& b : r.start->branches)
      say("%s:   %-14s %s %s, E %.6e J, D %.3f um, centre %.3f um%s%s\n", command, b.start.c_str(), b.concavity.c_str(),
                   b.branch.c_str(), b.energy_J, b.diameter_um, b.thickness_min_um, b.converged ? "" : ", NOT CONVERGED",
                   b.kept ? "  (kept)" : "");
  if (!r.start->warning.empty()) say("%s: WARNING: %s\n", command, r.start->warning.c_str());
}

std::function<void(const RestProgress&)> rest_progress_line(bool show) {
  if (!show) return {};
  auto last = std::make_shared<std::chrono::steady_clock::time_point>(std::chrono::steady_clock::now());
  return [last](const RestProgress& p) {
    const auto now = std::chrono::steady_clock::now();
    if (now - *last < std::chrono::milliseconds(250)) return;
    *last = now;
    say("\r  stage %d  N=%d  iteration %7ld  energy %.6e J  max force %.3e pN (tolerance %.1e)   ",
                 p.stage, p.n, p.iteration, p.energy * 1e-18, p.max_force, p.force_tolerance);
    say_flush();
  };
}

}  // namespace erythro::cli
