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
  std::string sets = "thesis";
  bool list = false, quiet = false;
};

int run_validate_command(const ValidateArgs& a) {
  if (a.list) {
    for (const ValidationCase& c : validation_cases()) {
      std::printf("%s\t%s\t%s\n", c.name.c_str(), c.title.c_str(), command_line(case_arguments(c.scenario, c.parameters)).c_str());
      if (c.erythro_parameters.empty())
        std::printf("%s-erythro\t(none: %s)\n", c.name.c_str(), c.erythro_missing.c_str());
      else
        std::printf("%s-erythro\twith erythro's set\t%s\n", c.name.c_str(),
                    command_line(case_arguments(c.scenario, c.erythro_parameters)).c_str());
    }
    return kExitOk;
  }
  const ValidationSets sets = parse_validation_sets(a.sets);
  check_output_directory(a.out, "--out");
  ValidationOptions o;
  o.executable = own_executable();
  o.out = a.out;
  o.jobs = a.jobs;
  o.timeout_s = a.timeout_s;
  o.cases = a.cases;
  o.sets = sets;
  if (!a.quiet)
    o.progress = [](const ValidationCaseOutcome& c, int done, int total) {
      std::fprintf(stderr, "erythro validate: [%d/%d] %s: %s in %.1f s%s%s\n", done, total, c.name.c_str(), c.status.c_str(), c.wall_s,
                   c.message.empty() || c.status == "ok" ? "" : ": ", c.status == "ok" ? "" : c.message.c_str());
    };
  const ValidationResult r = run_validation(o);
  write_validation_outputs(r, o);
  // One line per check; a column group (value, deviation, result) per set that ran.
  const std::vector<std::string> present = validation_sets_present(r);
  // The experiment's value per set: where it is read at the run's own force (Dao et al.'s trend at
  // the force the 7 um stretch takes) it differs between the sets.
  std::printf("%-16s %-46s %-11s", "case", "quantity", "tolerance");
  for (const std::string& set : present)
    std::printf(" | %-12s %10s %10s %7s %-14s%s", set == "thesis" ? "thesis set" : "erythro set", "value", "experiment", "dev (%)", "result",
                set == "erythro" ? " fitted/held back" : "");
  std::printf("\n");
  for (std::size_t i = 0; i < r.rows.size(); ++i) {
    const ValidationRow& first = r.rows[i];
    if (!opens_check(r, i)) continue;
    std::printf("%-16s %-46s %-11s", first.case_name.c_str(), (first.quantity + " (" + first.unit + ")").c_str(), first.tolerance.c_str());
    for (const std::string& set : present) {
      const ValidationRow* v = check_row(r, i, set);
      if (v == nullptr) continue;
      std::printf(" | %-12s %10.4g %10.4g %7.1f %-14s", v->preset.empty() ? "-" : v->preset.c_str(), v->erythro, v->experiment,
                  100 * v->relative_deviation(), v->status.c_str());
      if (set == "erythro") std::printf(" %s", v->role.c_str());
    }
    std::printf("\n");
  }
  for (const std::string& set : present)
    std::fprintf(stderr, "erythro validate: %s: %d of %d checks pass\n", set == "thesis" ? "the thesis's tables" : "erythro's sets",
                 r.passed(set), r.checks(set));
  std::fprintf(stderr, "erythro validate: the exit code follows %s: %d of %d pass, %d fail (%.1f s); report %s\n",
               r.deciding_set == "thesis" ? "the thesis's tables" : "erythro's sets", r.passed(), r.checks(), r.failed(), r.wall_s,
               (o.out / "report.html").string().c_str());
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
  sub->add_option("--sets", a->sets,
                  "whose parameters: thesis (the thesis's tables, as the cases name them), erythro (erythro's fitted sets, "
                  "erythro presets; rows without one say so and fail) or both side by side; the exit code follows the set asked "
                  "for, erythro's with both")
      ->capture_default_str();
  sub->add_flag("--list", a->list, "print the cases and their command lines, and stop");
  sub->add_flag("--quiet", a->quiet, "no progress lines");
  return [a] { return run_validate_command(*a); };
}

}  // namespace erythro::cli
