#pragma once
// erythro validate: the thesis's validation cases, run as erythro's own scenarios, each quantity
// set beside the experiment's value (and the thesis's, where it gives one) with a stated
// tolerance and its basis. Implementation: src/study/validation.cpp; the cases and checks are
// listed there, with the provenance of every reference value.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "erythro/study/study_spec.hpp"

namespace erythro {

// One run of an erythro scenario (e.g. "indent" with --preset T4.1-3D --n 482 --refine 1).
struct ValidationCase {
  std::string name;      // e.g. "indent-3d"; also its output directory under cases/
  std::string title;     // e.g. "AFM indentation, 3D (thesis Ch. 4, Fig. 4.6)"
  std::string scenario;  // a scenario of the registry (config/scenario_registry.hpp)
  std::vector<std::pair<std::string, StudyValue>> parameters;  // options, as in a study file
  // The same case with erythro's own fitted set (issue 18; data/presets.toml, docs/studies/fitted-sets.md):
  // its options (preset = an erythro set, at the N it was fitted at), run into cases/<name>-erythro.
  // Empty when erythro has no set for this loading yet; erythro_missing then says why.
  std::vector<std::pair<std::string, StudyValue>> erythro_parameters = {};
  std::string erythro_missing = {};
  // What the case took (s, wall, one evaluation thread: two cases side by side on the CI machine
  // kind, release, 2026-12-25), with the thesis's set and with erythro's. Only the order the cases
  // start in depends on them: the costliest first, so that the last to finish is a short one and
  // no slot idles at the end (docs/performance.md, issue 17); the results do not.
  double cost_s = 1, erythro_cost_s = 1;
};

// The order to start jobs of these costs on parallel slots: the costliest first (longest
// processing time first), equal costs in their given order. Returns indices into cost.
std::vector<std::size_t> costliest_first(const std::vector<double>& cost);

// The parameter sets `erythro validate --sets` runs: the thesis's tables as the cases give them,
// erythro's fitted sets, or both side by side.
enum class ValidationSets { Thesis, Erythro, Both };
// "thesis", "erythro", "both"; parse throws InputError("--sets", text, "thesis, erythro or both").
ValidationSets parse_validation_sets(const std::string& text);
std::string to_string(ValidationSets s);

// The cases erythro validate runs, in order.
const std::vector<ValidationCase>& validation_cases();

// One row of the table. Tolerance: |erythro - experiment| <= tolerance_abs.
struct ValidationRow {
  std::string case_name, quantity, unit;
  std::string set = "thesis";      // whose parameters ran: "thesis" or "erythro"
  std::string preset;              // the preset that ran, e.g. "T3.3" or "E-rest-3D" ("" when none did)
  // erythro's sets: "fitted" when the set was fitted to this quantity's data, "held back" when not
  // (data the set never saw), with the reason; "" for the thesis's tables.
  std::string role;
  double experiment = 0;           // in unit
  std::string experiment_source;   // where the value comes from
  std::string thesis;              // the thesis's own result, as it states it ("-" if none)
  double erythro = 0;              // in unit; NaN when the case failed to run or lacks it
  double tolerance_abs = 0;        // in unit
  std::string tolerance;           // e.g. "10%", "43% (E spread, n = 26)"
  std::string tolerance_basis;     // why that tolerance (measured spread, or "assumed: ...")
  std::string status;              // "pass", "fail", "not run", "no erythro set"
  double deviation() const { return erythro - experiment; }          // unit
  double relative_deviation() const { return experiment != 0 ? deviation() / experiment : 0.0; }
  double deviation_in_tolerances() const { return tolerance_abs > 0 ? deviation() / tolerance_abs : 0.0; }
};

struct ValidationCaseOutcome {
  std::string name, title, status, message;  // status: the case's (ok, failed, error, timeout); name: <case> or <case>-erythro
  int exit_code = 0;
  double wall_s = 0;
  std::filesystem::path directory;  // its outputs (report.html, summary.json, ...)
  std::string set = "thesis";       // whose parameters ran: "thesis" or "erythro"
};

struct ValidationOptions {
  std::filesystem::path executable;  // the erythro binary that runs each case (required)
  std::filesystem::path out = "out/validate";
  int jobs = 0;                      // cases at once; 0 = the machine's cores
  std::vector<std::string> cases;    // names to run (empty = all)
  double timeout_s = 900;            // per case
  ValidationSets sets = ValidationSets::Thesis;
  std::function<void(const ValidationCaseOutcome&, int done, int total)> progress;
  void validate() const;             // throws InputError naming the field
};

struct ValidationResult {
  std::vector<ValidationCaseOutcome> cases;
  std::vector<ValidationRow> rows;     // per check, the thesis's row then erythro's (as the sets asked)
  double wall_s = 0;
  // The set the verdict (and the exit code) follows: the one asked for; erythro's when both ran
  // (the thesis's column is then the comparison).
  std::string deciding_set = "thesis";
  int passed() const;  // rows of the deciding set
  int failed() const;  // of the deciding set: "fail", "not run", "no erythro set"
  int checks() const;  // rows of the deciding set
  int passed(const std::string& set) const;
  int checks(const std::string& set) const;
  bool all_passed() const { return failed() == 0 && checks() > 0; }
};

// The sets that have rows in r, in the order thesis, erythro.
std::vector<std::string> validation_sets_present(const ValidationResult& r);
// A check's rows are consecutive in r.rows (one per set). opens_check: rows[i] is its check's first
// row; check_row: the row of `set` in the check rows[i] belongs to (nullptr when that set has none).
bool opens_check(const ValidationResult& r, std::size_t i);
const ValidationRow* check_row(const ValidationResult& r, std::size_t i, const std::string& set);

// Runs the cases (child processes, `jobs` at once) into options.out/cases/<name> and checks them.
ValidationResult run_validation(const ValidationOptions& options);

// Writes validation.csv, summary.json, the figures (.svg, .png) and report.html into options.out
// (atomically, summary.json last).
void write_validation_outputs(const ValidationResult& result, const ValidationOptions& options);

}  // namespace erythro
