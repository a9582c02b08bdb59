// erythro stretch: rest -> beads attached -> rest with beads -> optical-tweezer stretch (thesis Ch. 6).
#include <cstdio>
#include <unistd.h>

#include <fmt/format.h>

#include "commands.hpp"
#include "console.hpp"
#include "loading_flags.hpp"
#include "rest_flags.hpp"
#include "erythro/config/quantity.hpp"
#include "erythro/config/scenario_registry.hpp"
#include "erythro/core/error.hpp"
#include "erythro/core/limits.hpp"
#include "erythro/scenario/loading.hpp"
#include "erythro/scenario/stretch_outputs.hpp"
#include "erythro/io/output_path.hpp"

namespace erythro::cli {
namespace {

struct StretchArgs {
  RestFlags rest;
  LoadingFlags loading;
  std::string out = "out/stretch", bead_diameter = "4.12um", contact_diameter = "1um:2um";
  std::string stretch_max, stretch_step, rest_scan_step;  // empty: 7um, 0.5um
  std::vector<std::string> stretches;
  bool quiet = false, no_shapes = false;
};

// "L" (the ring count nearest L) or "MIN:MAX" (the fewest rings reaching MIN, at most MAX).
void parse_contact_diameter(const std::string& text, StretchOptions& o) {
  const auto colon = text.find(':');
  if (colon == std::string::npos) {
    o.contact_diameter_min_um = o.contact_diameter_max_um = parse_quantity(text, QuantityKind::Length, "--contact-diameter");
  } else {
    o.contact_diameter_min_um = parse_quantity(text.substr(0, colon), QuantityKind::Length, "--contact-diameter");
    o.contact_diameter_max_um = parse_quantity(text.substr(colon + 1), QuantityKind::Length, "--contact-diameter");
  }
  if (!(o.contact_diameter_min_um > 0) || !(o.contact_diameter_max_um >= o.contact_diameter_min_um))
    throw InputError("--contact-diameter", text, "a diameter > 0 (e.g. 1.5um) or a range MIN:MAX with 0 < MIN <= MAX (e.g. 1um:2um)");
}

int run_stretch_command(const StretchArgs& a) {
  check_output_directory(a.out, "--out");
  RestSetup setup = rest_setup_from(a.rest);
  RestOptions& rest = setup.rest;
  rest.snapshot_every = 0;
  require_stretch_dimension(rest.params.dim);  // before the rest run
  StretchOptions so;
  so.bead_diameter_um = parse_quantity(a.bead_diameter, QuantityKind::Length, "--bead-diameter");
  if (!(so.bead_diameter_um > 0)) throw InputError("--bead-diameter", a.bead_diameter, "a diameter > 0, e.g. 4.12um");
  parse_contact_diameter(a.contact_diameter, so);
  if (!a.stretches.empty()) {
    if (!a.stretch_max.empty() || !a.stretch_step.empty())
      throw InputError("--stretches", "given with --stretch-max/--stretch-step", "either a list or a maximum and step");
    if (a.stretches.size() > static_cast<std::size_t>(limits::kMaxLoadSteps))
      throw InputError("--stretches", fmt::format("{} stretches", a.stretches.size()),
                       fmt::format("at most {} stretches", limits::kMaxLoadSteps));
    for (const std::string& s : a.stretches) so.stretches_um.push_back(parse_quantity(s, QuantityKind::Length, "--stretches"));
  } else {
    const std::string max_text = a.stretch_max.empty() ? "7um" : a.stretch_max;
    const double max = parse_quantity(max_text, QuantityKind::Length, "--stretch-max");
    const double step = parse_quantity(a.stretch_step.empty() ? "0.5um" : a.stretch_step, QuantityKind::Length, "--stretch-step");
    so.stretches_um = evenly_spaced_steps(max, step, "--stretch-max", "--stretch-step");
  }
  if (!a.rest_scan_step.empty()) {
    so.rest.scan_step_um = parse_quantity(a.rest_scan_step, QuantityKind::Length, "--rest-scan-step");
    if (!(so.rest.scan_step_um > 0)) throw InputError("--rest-scan-step", a.rest_scan_step, "a distance > 0, e.g. 0.1um");
  }
  const LoadingSettings ls = loading_settings_from(a.loading, loading_minimizer_default(3), stretch_minimizer_defaults());
  so.minimizer = ls.minimizer;
  so.minimizer_options = ls.options;
  so.contact_stiffness = ls.contact_stiffness;
  so.contact_factor = ls.contact_factor;
  so.keep_shapes = !a.no_shapes;
  so.validate();  // refuse bad settings before the rest run

  const bool tty = progress_lines(a.quiet);
  say("erythro stretch: preset %s, N=%d, %d refinement(s), %s, start %s; %.2f um beads, contact %s, %zu stretches to %.2f um\n",
               rest.preset.c_str(), rest.params.n, rest.refine, coefficients_text(rest.params).c_str(), start_text(setup).c_str(), so.bead_diameter_um, a.contact_diameter.c_str(),
               so.stretches_um.size(), so.stretches_um.back());
  const RestResult r = run_rest_branches(rest, setup.branches);
  print_rest_start("erythro stretch", r);
  say("  rest: %s in %.2f s, N=%d, D %.3f um, %s %s\n", r.termination.c_str(), r.wall_s,
               r.membrane.num_particles(), r.metrics.diameter_um, r.metrics.branch.c_str(), r.metrics.concavity.c_str());
  if (tty) {
    so.progress = [](const StretchProgress& p) {
      if (p.steps > 0)
        say("\r  %s %d/%d: separation %7.3f um, force %9.3f pN, %s      ", p.phase.c_str(), p.step, p.steps,
                     p.separation_um, p.force_pN, to_string(p.summary->termination).c_str());
      else
        say("\r  %s (%d): separation %7.4f um, load %9.4f pN, %s      ", p.phase.c_str(), p.step,
                     p.separation_um, p.force_pN, to_string(p.summary->termination).c_str());
      say_flush();
    };
  }
  const StretchResult res = run_stretch(r.membrane, rest.params, so);
  if (tty) say("\r%100s\r", "");
  say("  rest with beads: axial %.3f um, transverse %.3f um (Dao et al.: 7.617, 6.780), load %.2g pN, %zu minimisations in %.2f s\n",
               res.rest.axial_um, res.rest.transverse_um, res.rest.load_pN, res.rest_curve.size(), res.rest_wall_s);
  if (!res.rest_found) say("  NO UNLOADED STATE: %s\n", res.rest_method.c_str());
  const StretchRecord rec{rest.preset, r.start && r.start->used.kind == StartSpec::Kind::Preset ? r.start->used.value : "",
                          rest.params, r, so, res};
  write_stretch_outputs(rec, a.out);
  print_out(stretch_summary_json(rec).c_str());
  if (!res.steps.empty()) {
    const StretchStep& s = res.steps.back();
    say(
                 "erythro stretch: %zu stretches in %.2f s; at %.2f um: force %.1f pN per bead, axial %.3f um, transverse %.3f um "
                 "(Dao et al. at this force: %.3f, %.3f um)\n",
                 res.steps.size(), res.stretch_wall_s, s.stretch_um, s.force_pN, s.axial_um, s.transverse_um,
                 dao_axial_diameter(s.force_pN), dao_transverse_diameter(s.force_pN));
  }
  say("erythro stretch: files in %s (report.html, summary.json, curve.csv, force_diameter.svg/.png, shapes.pvd)\n", a.out.c_str());
  if (res.diverged) return kExitDiverged;
  if (!res.converged || !r.converged) return kExitNotConverged;
  return kExitOk;
}

}  // namespace

Runner add_stretch_command(CLI::App& app) {
  auto a = std::make_shared<StretchArgs>();
  CLI::App* sub = app.add_subcommand("stretch", std::string(find_scenario("stretch")->description));
  add_rest_flags(sub, a->rest, "rest shape: ");
  sub->add_option("--bead-diameter", a->bead_diameter, "bead diameter (default 4.12um, Dao et al. 2003)");
  sub->add_option("--contact-diameter", a->contact_diameter,
                  "bead-membrane contact: MIN:MAX (the fewest rings of neighbours reaching MIN; default 1um:2um) or one "
                  "diameter (the nearest ring count)");
  sub->add_option("--stretch-max", a->stretch_max, "largest stretch beyond the rest with beads (default 7um)");
  sub->add_option("--stretch-step", a->stretch_step, "stretch step (default 0.5um)");
  sub->add_option("--stretches", a->stretches, "explicit stretch list instead, e.g. --stretches 0um 3.5um 7um")->expected(1, -1);
  sub->add_option("--rest-scan-step", a->rest_scan_step, "separation step of the rest-with-beads scan (default 0.1um)");
  add_loading_flags(sub, a->loading, "rest-with-beads and stretch steps", kDefaultStretchContactFactor);
  sub->add_option("--out", a->out, "output directory")->capture_default_str();
  sub->add_flag("--no-shapes", a->no_shapes, "do not write a VTK shape per stretch");
  sub->add_flag("--quiet", a->quiet, "no progress line");
  return [a] { return run_stretch_command(*a); };
}

}  // namespace erythro::cli
