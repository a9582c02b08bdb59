// erythro calibrate: fit coefficients to experimental targets through the sweep machinery.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <fmt/format.h>

#include "commands.hpp"
#include "study_flags.hpp"
#include "erythro/io/atomic_file.hpp"
#include "erythro/study/calibration.hpp"
#include "erythro/io/output_path.hpp"

namespace erythro::cli {
namespace {

struct CalibrateArgs {
  std::string file, out;
  SweepFlags flags;
  bool list = false;
};

// --list: what the file fits and the cases its start point runs; nothing is run.
int list_calibration(const CalibrationSpec& spec) {
  std::printf("# calibration %s: %zu coefficients, %zu loadings, %zu targets, database %s\n", spec.name.c_str(),
              spec.coefficients.size(), spec.loadings.size(), spec.targets.size(), spec.database_path().string().c_str());
  std::vector<double> start;
  for (const CalibrationCoefficient& k : spec.coefficients) {
    std::printf("coefficient\t%s\tstart %g %s\tbounds [%g, %g] %s\n", k.key.c_str(), k.start, k.unit.c_str(), k.lower, k.upper,
                k.unit.c_str());
    start.push_back(k.start);
  }
  for (const CalibrationTarget& t : spec.targets) {
    std::string error = t.sigma > 0 ? fmt::format("sigma {:g}", t.sigma) : fmt::format("relative sigma {:g}", t.relative_sigma);
    if (!t.data.empty() && t.sigma == 0 && t.relative_sigma == 0) error = "its own error per measured point";
    if (!t.data.empty()) {
      int used = 0;
      for (const CalibrationTarget::DataPoint& d : t.data_points) used += d.x >= t.x_min && d.x <= t.x_max;
      error += fmt::format("; {} of the {} measured points of {}", used, t.data_points.size(), t.data);
    }
    std::printf("target\t%s\tloading %s\t%s%s\n", t.name.c_str(), t.loading.c_str(), error.c_str(),
                t.held_back ? "\theld back (reported, not fitted)" : "");
  }
  for (std::size_t l = 0; l < spec.loadings.size(); ++l) {
    const StudyCase c = calibration_case(spec, l, start);
    std::printf("start case\t%s\t%s\t%s\n", spec.loading_names[l].c_str(), c.hash.c_str(), command_line(c.args).c_str());
  }
  return kExitOk;
}

int run_calibrate_command(const CalibrateArgs& a) {
  const CalibrationSpec spec = load_calibration_file(a.file, scenario_has_option);
  if (a.list) return list_calibration(spec);
  const std::filesystem::path out = a.out.empty() ? spec.directory / (spec.name + ".out") : std::filesystem::path(a.out);
  check_output_directory(out, a.out.empty() ? "calibration output directory" : "--out");
  CalibrationOptions o;
  o.sweep = sweep_options_from(a.flags);
  if (!a.flags.quiet)
    o.log = [&spec](const std::string& line) {
      std::fprintf(stderr, "erythro calibrate %s: %s\n", spec.name.c_str(), line.c_str());
      std::fflush(stderr);
    };
  const auto r = run_calibration(spec, o);
  if (!r) return kExitOk;  // an MPI rank other than 0
  std::string csv = "target,x,model,reference,sigma,residual,held_back\n";
  for (const TargetResidual& t : r->points)
    csv += fmt::format("\"{}\",{:.10g},{:.10g},{:.10g},{:.10g},{:.6g},{}\n", t.target, t.x, t.model, t.reference, t.sigma, t.residual,
                       t.held_back ? 1 : 0);
  write_file_atomic(out / "residuals.csv", csv);
  const std::string json = calibration_json(spec, *r);
  write_file_atomic(out / "summary.json", json);
  std::fputs(json.c_str(), stdout);
  const std::string fitted = coefficient_list(spec, r->fitted);
  std::fprintf(stderr, "erythro calibrate %s: %s after %d iterations (%ld cases run, %ld reused, %.1f s): %s; cost %.4g -> %.4g, chi2/dof %.3g; %s\n",
               spec.name.c_str(), r->converged ? "converged" : "NOT converged", r->iterations, r->cases_run, r->cases_reused,
               r->wall_s, fitted.c_str(), r->cost_start, r->cost, r->chi2_per_dof,
               r->all_within_error ? "every target within its error" : "some target outside its error");
  if (std::any_of(spec.targets.begin(), spec.targets.end(), [](const CalibrationTarget& g) { return g.held_back; }))
    std::fprintf(stderr, "erythro calibrate %s: held-back targets (not fitted): chi2 per point %.3g; %s\n", spec.name.c_str(),
                 r->held_back_chi2_per_point, r->held_back_within_error ? "every one within its error" : "some outside its error");
  std::fprintf(stderr, "erythro calibrate %s: files in %s (summary.json, residuals.csv)\n", spec.name.c_str(), out.string().c_str());
  return r->converged ? kExitOk : kExitNotConverged;
}

}  // namespace

Runner add_calibrate_command(CLI::App& app) {
  auto a = std::make_shared<CalibrateArgs>();
  CLI::App* sub = app.add_subcommand(
      "calibrate", "Fit coefficients (log space, bounds; Ceres Levenberg-Marquardt) to experimental targets; evaluations run and resume as a sweep");
  sub->add_option("file", a->file, "the calibration file (TOML)")->required();
  sub->add_option("--out", a->out, "output directory (default: <file dir>/<name>.out)");
  sub->add_flag("--list", a->list, "print the coefficients, targets and the start point's cases (command lines), and stop");
  add_sweep_flags(sub, a->flags);
  return [a] { return run_calibrate_command(*a); };
}

}  // namespace erythro::cli
