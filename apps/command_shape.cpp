// erythro shape: resting shapes of the stomatocyte-discocyte-echinocyte sequence, measured.
#include <cstdio>
#include <unistd.h>

#include "commands.hpp"
#include "console.hpp"
#include "rest_flags.hpp"
#include "erythro/config/quantity.hpp"
#include "erythro/config/scenario_registry.hpp"
#include "erythro/core/error.hpp"
#include "erythro/scenario/shape.hpp"
#include "erythro/io/output_path.hpp"

namespace erythro::cli {
namespace {

struct ShapeArgs {
  RestFlags rest;
  std::string out = "out/shape";
  std::string max_tip_radius, separation, neck_search;
  bool quiet = false, no_shapes = false;
};

int run_shape_command(const ShapeArgs& a) {
  check_output_directory(a.out, "--out");
  ShapeOptions o;
  RestSetup setup = rest_setup_from(a.rest);
  o.rest = setup.rest;
  o.branches = setup.branches;
  if (a.no_shapes) o.rest.snapshot_every = 0;
  if (!a.max_tip_radius.empty()) o.detection.max_tip_radius_um = parse_quantity(a.max_tip_radius, QuantityKind::Length, "--max-tip-radius");
  if (!a.separation.empty()) o.detection.separation_um = parse_quantity(a.separation, QuantityKind::Length, "--tip-separation");
  if (!a.neck_search.empty()) o.detection.neck_search_um = parse_quantity(a.neck_search, QuantityKind::Length, "--neck-search");
  const bool tty = progress_lines(a.quiet);
  o.rest.progress = rest_progress_line(tty);
  const Morphology& mo = o.rest.params.morphology;
  say("erythro shape: preset %s, stage %s, %dD, N=%d, %d refinement(s), %s, minimiser %s\n", o.rest.preset.c_str(),
               mo.stage.empty() ? "(explicit)" : mo.stage.c_str(), o.rest.params.dim, o.rest.params.n, o.rest.refine, coefficients_text(o.rest.params).c_str(),
               to_string(o.rest.minimizer).c_str());
  const ShapeResult r = run_shape(o);
  if (tty) say("\r%120s\r", "");
  print_rest_start("erythro shape", r.rest);
  write_shape_outputs(r, o, a.out);
  print_out(shape_summary_json(r, o).c_str());
  say(
               "erythro shape: %s after %ld iterations in %.2f s; %d spicules detected (N_spic %d), tip radius %.3f +- %.3f um "
               "(r_spic %.3f), height %.3f um, sphericity %.3f, %s %s\n",
               r.rest.termination.c_str(), r.rest.iterations, r.rest.wall_s, r.spicules.count(), mo.spicules.count,
               r.spicules.tip_radius_mean_um, r.spicules.tip_radius_sd_um, mo.spicules.tip_radius_um, r.spicules.height_mean_um,
               r.spicules.sphericity, r.rest.metrics.branch.c_str(), r.rest.metrics.concavity.c_str());
  say("erythro shape: files in %s (report.html, summary.json, shape.svg/.png, spicules.csv, profile.csv, shape.vtp, shapes.pvd)\n",
               a.out.c_str());
  if (r.rest.converged) return kExitOk;
  for (const RestStage& s : r.rest.stages)
    if (s.summary.termination == Termination::Diverged) return kExitDiverged;
  return kExitNotConverged;
}

}  // namespace

Runner add_shape_command(CLI::App& app) {
  auto args = std::make_shared<ShapeArgs>();
  CLI::App* sub = app.add_subcommand("shape", std::string(find_scenario("shape")->description));
  add_rest_flags(sub, args->rest, "");
  sub->add_option("--max-tip-radius", args->max_tip_radius, "spicule detection: tips have a curvature radius below this (default 3D 1um, 2D 0.75um)");
  sub->add_option("--tip-separation", args->separation, "spicule detection: a tip is the curvature maximum within this distance (default L_spic, at least 0.5um)");
  sub->add_option("--neck-search", args->neck_search, "spicule detection: how far from a tip its neck is sought (default 1um)");
  sub->add_option("--out", args->out, "output directory")->capture_default_str();
  sub->add_flag("--quiet", args->quiet, "no progress line");
  sub->add_flag("--no-shapes", args->no_shapes, "VTK snapshots at the stage ends only (shape.vtp is always written)");
  return [args] { return run_shape_command(*args); };
}

}  // namespace erythro::cli
