// erythro validate: the thesis's validation cases against the experiments, one table and one
// report; the exit code says whether every check passed.
#include <cstdio>
#include <unistd.h>

#include <fmt/format.h>

#include "commands.hpp"
#include "study_flags.hpp"
#include "erythro/study/validation.hpp"
#include "erythro/io/output_path.hpp"

namespace erythro::cli {
namespace {

struct ValidateArgs {
  std::string out = "out/validate";
  int jobs = 0;
  double timeout_s = 900;
  std::vector<std::string> cases;
  bool list = false, quiet = false;
};

int run_validate_command(const ValidateArgs& a) {
  if (a.list) {
    for (const ValidationCase& c : validation_cases()) {
      std::printf("%s\t%s\t%s\n", c.name.c_str(), c.title.c_str(), command_line(case_arguments(c.scenario, c.parameters)).c_str());
    }
    return kExitOk;
  }
  check_output_directory(a.out, "--out");
  ValidationOptions o;
  o.executable = own_executable();
  o.out = a.out;
  o.jobs = a.jobs;
  o.timeout_s = a.timeout_s;
  o.cases = a.cases;
  if (!a.quiet)
    o.progress = [](const ValidationCaseOutcome& c, int done, int total) {
      std::fprintf(stderr, "erythro validate: [%d/%d] %s: %s in %.1f s%s%s\n", done, total, c.name.c_str(), c.status.c_str(), c.wall_s,
                   c.message.empty() || c.status == "ok" ? "" : ": ", c.status == "ok" ? "" : c.message.c_str());
    };
  const ValidationResult r = run_validation(o);
  write_validation_outputs(r, o);
  std::printf("%-16s %-40s %12s %12s %12s %9s %-12s %s\n", "case", "quantity", "experiment", "erythro", "deviation", "dev (%)", "tolerance",
              "result");
  for (const ValidationRow& v : r.rows)
    std::printf("%-16s %-40s %12.4g %12.4g %12.4g %9.1f %-12s %s\n", v.case_name.c_str(), (v.quantity + " (" + v.unit + ")").c_str(),
                v.experiment, v.erythro, v.deviation(), 100 * v.relative_deviation(), v.tolerance.c_str(), v.status.c_str());
  std::fprintf(stderr, "erythro validate: %d of %zu checks pass, %d fail (%.1f s); report %s\n", r.passed(), r.rows.size(), r.failed(),
               r.wall_s, (o.out / "report.html").string().c_str());
  return r.all_passed() ? kExitOk : kExitNotConverged;
}

}  // namespace

Runner add_validate_command(CLI::App& app) {
  auto a = std::make_shared<ValidateArgs>();
  CLI::App* sub = app.add_subcommand(
      "validate", "Run the thesis's validation cases (rest 2D/3D, adhesion + indentation 2D/3D, stretching, echinocyte stages) and compare "
                  "them with the experiments: a table (quantity, experiment, thesis, erythro, deviation, tolerance, pass/fail), "
                  "validation.csv and report.html; exit 0 only when every check passes (3 otherwise)");
  sub->add_option("--out", a->out, "output directory (the cases' own outputs go to OUT/cases/<case>)")->capture_default_str();
  sub->add_option("--jobs", a->jobs, "cases at once (0 = the machine's cores)")->capture_default_str();
  sub->add_option("--timeout", a->timeout_s, "seconds per case before it is killed")->capture_default_str();
  sub->add_option("--cases", a->cases, "run only these cases (see --list)");
  sub->add_flag("--list", a->list, "print the cases and their command lines, and stop");
  sub->add_flag("--quiet", a->quiet, "no progress lines");
  return [a] { return run_validate_command(*a); };
}

}  // namespace erythro::cli
