#pragma once
// A study: one scenario run over many parameter values (thesis Ch. 4-6's parametric and
// sensitivity studies). Parsed from a TOML study file and expanded into cases, each keyed by a
// hash of its complete inputs.
//
//   [study]
//   name = "indent-parametric-3d"   # optional; default: the file's stem
//   scenario = "indent"             # rest | shape | indent | stretch
//   combine = "one-at-a-time"       # grid (default: every combination), zip (the i-th value of
//                                   # every list together), one-at-a-time (each [vary] parameter
//                                   # over its values, the others at their [fixed] value or default)
//   include_base = true             # one-at-a-time: also run the [fixed] case alone (label "base")
//   database = "results.sqlite"     # optional (default "<name>.sqlite"); relative to the study file's directory
//   timeout = "900 s"               # optional: a case running longer is killed (status "timeout")
//   keep_outputs = true             # optional: false removes a case's directory once stored
//   [fixed]                         # given to every case
//   preset = "T4.1-3D"
//   n = 482
//   no-shapes = true                # a flag without value: true gives it, false leaves it out
//   depths = ["0nm", "100nm", "200nm"]   # a multi-value option
//   [vary]
//   "scale.k_B" = [0.1, 0.5, 1, 2, 10]                                  # a list
//   "set.k_L" = { from = "1e-6 N/m", to = "1e-4 N/m", count = 5, spacing = "log" }   # a range
//
// A parameter is a command-line option of the scenario's command without its dashes
// ("probe-diameter" -> --probe-diameter) or one of the KEY=VALUE families: "set.KEY" (--set
// KEY=VALUE, a model value with units), "scale.KEY" (--scale KEY=FACTOR) and "morphology.KEY"
// (--morphology KEY=VALUE). Ranges: `from`, `to` (numbers, or strings with one unit), `count`
// >= 1, `spacing` "linear" (default) or "log" (both ends of one sign, neither zero); values are
// printed with 10 significant digits and the unit of `from`.
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace erythro {

// One parameter's value: the option's arguments as text (one for most options, several for a
// multi-value option, none for a flag).
struct StudyValue {
  std::vector<std::string> args;
  bool operator==(const StudyValue&) const = default;
};

struct StudyParameter {
  std::string key;                 // "preset", "scale.k_B", ...
  std::vector<StudyValue> values;  // one for [fixed], >= 1 for [vary]
};

enum class StudyCombine { Grid, Zip, OneAtATime };

// One case of a study: its parameters (fixed then varied, in file order), the command line that
// runs it (after the program name, without --out) and its key.
struct StudyCase {
  std::vector<std::pair<std::string, StudyValue>> parameters;
  std::vector<std::string> args;   // e.g. {"indent", "--preset", "T4.1-3D", "--scale", "k_B=0.1"}
  std::string hash;                // 16 hex digits, case_hash(scenario, parameters)
  // The varied parameters' values, "key=value" joined by ", " (for listings).
  std::string label;
};

struct StudySpec {
  std::string name;
  std::string scenario;
  StudyCombine combine = StudyCombine::Grid;
  std::filesystem::path directory;  // where the study file is; outputs go below it
  std::filesystem::path database;   // absolute or relative to directory
  double timeout_s = 0;             // 0 = none
  bool keep_outputs = true;         // keep each case's output directory (VTK, SVG) after storing it
  bool include_base = true;         // one-at-a-time: also the case of the [fixed] values alone ("base")
  std::vector<StudyParameter> fixed, varied;
  std::string source_text;          // the study file as read (stored with the results)

  // The cases, in a deterministic order (grid: the last [vary] parameter fastest), duplicates
  // (equal hashes, e.g. the base case of a one-at-a-time study) removed.
  std::vector<StudyCase> expand() const;
  std::filesystem::path database_path() const;  // directory / database (default <name>.sqlite)
  std::filesystem::path runs_directory() const;  // directory / <name>.runs
};

// Says whether `option` (without dashes) is an option of `scenario`'s command; flags of the
// KEY=VALUE families are checked by their family. Supplied by the command-line layer.
using OptionValidator = std::function<bool(std::string_view scenario, std::string_view option)>;

// Parses a study file's text. Refuses with InputError naming "<source>: <table>.<key>": unknown
// tables and keys, an unknown scenario or parameter (validator), a parameter given both fixed and
// varied, --out or the bookkeeping flags (--quiet), an empty list or range, count < 1, a log range
// through or touching zero, mixed units, zip lists of different lengths, no [vary] table.
StudySpec parse_study_toml(std::string_view text, std::string_view source_name, const std::filesystem::path& directory,
                           const OptionValidator& validator);
StudySpec load_study_file(const std::filesystem::path& path, const OptionValidator& validator);

// The key of a case: FNV-1a (64 bit) of the scenario and its parameters sorted by key, each value's
// arguments separated by unit separators — so the order of the file's tables does not matter and
// any change of any input gives another key. 16 lower-case hex digits.
std::string case_hash(std::string_view scenario, const std::vector<std::pair<std::string, StudyValue>>& parameters);

// The command line of a case (after the program name, without --out): the scenario, then each
// parameter as its option (KEY=VALUE families as "--set KEY=VALUE", flags alone, false left out).
std::vector<std::string> case_arguments(std::string_view scenario,
                                        const std::vector<std::pair<std::string, StudyValue>>& parameters);

// The scenarios a study may run.
const std::vector<std::string>& study_scenarios();

}  // namespace erythro
