// erythro rest: sphere/circle -> resting shape.
#include <cstdio>
#include <optional>
#include <unistd.h>

#include <fmt/format.h>

#include "commands.hpp"
#include "console.hpp"
#include "rest_flags.hpp"
#include "erythro/config/scenario_registry.hpp"
#include "erythro/core/error.hpp"
#include "erythro/scenario/rest_branches.hpp"
#include "erythro/io/output_path.hpp"

namespace erythro::cli {
namespace {

struct RestArgs {
  RestFlags rest;
  std::string out = "out/rest";
  bool quiet = false;
};

int run_rest_command(const RestArgs& a) {
  check_output_directory(a.out, "--out");
  RestSetup setup = rest_setup_from(a.rest);
  RestOptions& o = setup.rest;
  const bool tty = progress_lines(a.quiet);
  o.progress = rest_progress_line(tty);
  say("erythro rest: preset %s, %dD, N=%d, %d refinement(s), %s, minimiser %s, start %s\n", o.preset.c_str(),
               o.params.dim, o.params.n, o.refine, coefficients_text(o.params).c_str(), to_string(o.minimizer).c_str(), start_text(setup).c_str());
  const RestResult r = run_rest_branches(o, setup.branches);
  if (tty) say("\r%120s\r", "");
  print_rest_start("erythro rest", r);
  write_rest_outputs(r, o, a.out);
  print_out(rest_summary_json(r, o).c_str());
  say("erythro rest: %s after %ld iterations in %.2f s; D = %.3f um, thickness %.3f / %.3f um (max / centre), %s %s\n",
               r.termination.c_str(), r.iterations, r.wall_s, r.metrics.diameter_um, r.metrics.thickness_max_um,
               r.metrics.thickness_min_um, r.metrics.branch.c_str(), r.metrics.concavity.c_str());
  say("erythro rest: files in %s (report.html, summary.json, profile.csv/.svg/.png, energy.csv, shape.vtp, shapes.pvd)\n", a.out.c_str());
  if (r.converged) return kExitOk;
  for (const RestStage& s : r.stages)
    if (s.summary.termination == Termination::Diverged) return kExitDiverged;
  return kExitNotConverged;
}

}  // namespace

Runner add_rest_command(CLI::App& app) {
  auto args = std::make_shared<RestArgs>();
  CLI::App* sub = app.add_subcommand("rest", std::string(find_scenario("rest")->description));
  add_rest_flags(sub, args->rest, "");
  sub->add_option("--out", args->out, "output directory")->capture_default_str();
  sub->add_flag("--quiet", args->quiet, "no progress line");
  return [args] { return run_rest_command(*args); };
}

}  // namespace erythro::cli
