// erythro validate (see study/validation.hpp). Every reference value below carries its source;
// every tolerance its basis. Where the thesis or the experiment gives no spread, the tolerance
// is an assumption and says so.
#include "erythro/study/validation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "erythro/mesh/discocyte_reference.hpp"
#include "erythro/config/scenario_registry.hpp"
#include "erythro/core/error.hpp"
#include "erythro/core/units.hpp"
#include "erythro/io/atomic_file.hpp"
#include "erythro/io/run_json.hpp"
#include "erythro/io/csv_table.hpp"
#include "erythro/report/run_report.hpp"
#include "erythro/scenario/indent_outputs.hpp"
#include "erythro/scenario/stretch.hpp"
#include "erythro/study/case_pool.hpp"

namespace erythro {
namespace {

using nlohmann::json;
using nlohmann::ordered_json;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::pair<std::string, StudyValue> opt(std::string key, std::vector<std::string> args) { return {std::move(key), StudyValue{std::move(args)}}; }

// Experimental references.
// Evans & Fung 1972 (thesis Table 2.1, Eq. 2.1): the formula's own dimensions (evans_fung_1972()).
// Indentation (thesis Sec. 4.2.1): n = 26 cells, E = 7.57 +- 3.25 kPa (Dimitriadis fit), mean
// adhered height 2.1 um, contact area 54.7 um^2; reference curve Eq. 4.1.
constexpr double kIndentE_kPa = 7.57, kIndentE_sd_kPa = 3.25;
constexpr double kAdheredHeight_um = 2.1, kContactArea_um2 = 54.7;
// Dao et al. 2003 (thesis Eqs. 6.1, 6.2): linear fits of axial/transverse diameter against force.
// Table 7.2 (thesis p. 130, from three SEM images per stage): mean spicule number (3D) and tip radius
// (data/targets/barns_2018_spicules.csv).
struct StageReference {
  const char* stage;
  double count, radius_um;
  double cost_s;  // ValidationCase::cost_s
};
constexpr StageReference kStages[] = {
    {"echinocyte-I", 12, 0.55, 0.92}, {"echinocyte-II", 17, 0.25, 1.14}, {"echinocyte-III", 30, 0.16, 0.97}};

// The tolerances' bases.
const char* const kAssumedShape = "assumed: the thesis gives no spread for Evans-Fung's dimensions; 10% is a typical cell-to-cell spread";
const char* const kAssumedAdhered = "assumed (as in calibrations/indentation-3d.toml): the thesis gives no spread";
const char* const kForceSpread = "the spread of E over the 26 cells (3.25 / 7.57 kPa = 43%); F is proportional to E";
const char* const kAssumedDao = "assumed (as in calibrations/stretching-3d.toml): Dao et al.'s scatter, read off their figure, ~0.5 um";
const char* const kAssumedCount = "assumed: Table 7.2 gives means only; +-2 spicules";
const char* const kAssumedRadius = "assumed: Table 7.2 gives means only; 50%";

double at(const json& j, const std::string& pointer) {
  const json::json_pointer p(pointer);
  if (!j.contains(p) || !j.at(p).is_number()) return kNaN;
  return j.at(p).get<double>();
}

struct CheckSpec {
  std::string case_name, quantity, unit;
  std::function<double(const json&)> erythro;     // from the case's summary.json
  std::function<double(const json&)> experiment;  // usually a constant
  std::string experiment_source, thesis;
  double tolerance_rel = 0, tolerance_abs = 0;    // one of them
  std::string tolerance_basis;
  // For erythro's set of the case: whether it was fitted to this quantity's data ("fitted ...") or
  // not ("held back ..."), from its calibration file (calibrations/erythro/); null: no set.
  std::function<std::string(const json&)> erythro_role = nullptr;
  // Set: the value is the case's curve (cases/<run>/<file>, column y against column x) at x = at,
  // by linear interpolation (NaN where the curve does not reach it), not a summary number.
  struct CurvePoint {
    std::string file, x, y;
    double at = 0;
  };
  std::optional<CurvePoint> curve = std::nullopt;
};

// Columns of a case's curve.csv by name (empty series when missing).
PlotSeries curve(const std::filesystem::path& file, const std::string& xcol, const std::string& ycol, std::string label, std::string color,
                 bool dashed = false) {
  PlotSeries s{std::move(label), {}, {}, std::move(color), dashed};
  if (!std::filesystem::exists(file)) return s;
  const CsvTable t = read_csv(file);
  const auto& cols = t.columns();
  const auto xi = std::find(cols.begin(), cols.end(), xcol), yi = std::find(cols.begin(), cols.end(), ycol);
  if (xi == cols.end() || yi == cols.end()) return s;
  for (std::size_t i = 0; i < t.num_rows(); ++i) {
    s.x.push_back(t.row(i)[static_cast<std::size_t>(xi - cols.begin())]);
    s.y.push_back(t.row(i)[static_cast<std::size_t>(yi - cols.begin())]);
  }
  return s;
}

// A case's curve file, column y at x = at (linear interpolation between the rows around it, x
// increasing or decreasing); NaN when the file, a column or a bracketing pair of rows is missing.
double curve_value(const std::filesystem::path& dir, const CheckSpec::CurvePoint& c) {
  const PlotSeries s = curve(dir / c.file, c.x, c.y, "", "");
  for (std::size_t i = 1; i < s.x.size(); ++i) {
    const double x0 = s.x[i - 1], x1 = s.x[i];
    if ((c.at >= x0 && c.at <= x1) || (c.at <= x0 && c.at >= x1))
      return x1 == x0 ? s.y[i] : s.y[i - 1] + (c.at - x0) / (x1 - x0) * (s.y[i] - s.y[i - 1]);
  }
  return kNaN;
}

std::function<std::string(const json&)> role(std::string text) {
  return [t = std::move(text)](const json&) { return t; };
}

// The stretching set was fitted to Dao et al.'s trends up to 100 pN (calibrations/erythro/stretching-3d.toml).
constexpr double kStretchFitMaxForce_pN = 100;
// The range over which the trends are the targets (data/targets/dao_2003_stretching.csv).
constexpr double kDaoTargetMaxForce_pN = 190;

std::function<double(const json&)> value_at(std::string pointer) {
  return [p = std::move(pointer)](const json& j) { return at(j, p); };
}
std::function<double(const json&)> constant(double v) {
  return [v](const json&) { return v; };
}

std::vector<CheckSpec> checks() {
  std::vector<CheckSpec> c;
  const DiscocyteProfile& ef = evans_fung_1972();
  const std::string ef_source = "Evans & Fung 1972 (thesis Eq. 2.1, Table 2.1)";
  for (const std::string name : {"rest-2d", "rest-3d"}) {
    // The thesis compares the shapes by eye: "compares well with both Ponder and Evans and Fung" (3D).
    const std::string thesis = name == "rest-2d" ? "compared by eye (Fig. 3.7c)" : "\"compares well\" (Fig. 3.9a)";
    c.push_back({name, "diameter", "um", value_at("/diameter_um"), constant(ef.diameter_um()), ef_source, thesis, 0.10, 0, kAssumedShape});
    c.push_back({name, "maximum thickness", "um", value_at("/thickness_max_um"), constant(ef.thickness_max_um()), ef_source, "-", 0.10, 0,
                 kAssumedShape});
    c.push_back({name, "thickness at the centre", "um", value_at("/thickness_min_um"), constant(ef.thickness_at_centre_um()), ef_source,
                 "-", 0.10, 0, kAssumedShape});
    if (name == "rest-3d") {
      // The whole profile: the quantity erythro's rest set was fitted to.
      for (std::size_t i = c.size() - 3; i < c.size(); ++i) c[i].erythro_role = role("fitted (the thickness profile, 0-3.75 um)");
      c.push_back({name, "thickness rms against Evans-Fung (0-3.75 um)", "um", value_at("/evans_fung/thickness_rms_um"), constant(0.0),
                   ef_source + ": 2 z(r) every 0.25 um", "-", 0, 0.26,
                   "assumed: 10% of Evans-Fung's maximum thickness at every radius (data/targets/README.md)",
                   role("fitted (the thickness profile, 0-3.75 um)")});
    }
  }
  const std::string indent_source = "thesis Sec. 4.2.1 (Barns et al. 2017, n = 26 cells)";
  const std::string eq41 = "thesis Eq. 4.1 (E 7.57 kPa, R 2.5 um, h 2.1 um)";
  for (const std::string name : {"indent-3d", "indent-2d"}) {
    // erythro's indentation set was fitted to the Dimitriadis E at the centre and the adhered height
    // (calibrations/erythro/indentation-3d.toml); the contact area and the forces are held back.
    const bool three = name == "indent-3d";
    auto r = [&](const char* text) { return three ? role(text) : nullptr; };
    c.push_back({name, "adhered height", "um", value_at("/height_um"), constant(kAdheredHeight_um), indent_source, "within 5%", 0.10, 0,
                 kAssumedAdhered, r("fitted (the adhered height)")});
    if (three)
      c.push_back({name, "contact area", "um^2", value_at("/contact_area_um2"), constant(kContactArea_um2), indent_source, "within 5%", 0.10,
                   0, kAssumedAdhered, r("held back (not fitted)")});
    c.push_back({name, "force at 100 nm", "nN", value_at("/force_100nm_nN"),
                 constant(units::to_nanonewton(reference_indentation_force(0.1))), eq41, "good agreement (Fig. 4.6)",
                 kIndentE_sd_kPa / kIndentE_kPa, 0, kForceSpread, r("held back (the curve was not fitted, its E was)")});
    c.push_back({name, "force at 200 nm", "nN", value_at("/force_200nm_nN"),
                 constant(units::to_nanonewton(reference_indentation_force(0.2))), eq41, "good agreement (Fig. 4.6)",
                 kIndentE_sd_kPa / kIndentE_kPa, 0, kForceSpread, r("held back (the curve was not fitted, its E was)")});
    c.push_back({name, "E, Dimitriadis fit 0-200 nm", "kPa", value_at("/hertz/dimitriadis/E_kPa"), constant(kIndentE_kPa), indent_source, "-",
                 0, kIndentE_sd_kPa, "the measured standard deviation over the 26 cells (3.25 kPa)", r("fitted")});
  }
  const std::string dao = "Dao et al. 2003 (thesis Eqs. 6.1, 6.2)";
  // erythro's stretching set was fitted to the trends at 0-100 pN: a row at a larger force is held back.
  const auto stretch_role = [](const json& j) {
    const double f = at(j, "/force_at_max_pN");
    if (!std::isfinite(f)) return std::string("-");
    if (f <= kStretchFitMaxForce_pN) return fmt::format("fitted (0-100 pN; here {:.0f} pN)", f);
    if (f <= kDaoTargetMaxForce_pN) return fmt::format("held back (fitted to 0-100 pN; here {:.0f} pN)", f);
    return fmt::format("held back; here {:.0f} pN, beyond the 0-190 pN of the targets: Dao et al.'s trend extrapolated", f);
  };
  c.push_back({"stretch-3d", "axial diameter, rest with beads", "um", value_at("/rest_axial_um"), constant(dao_axial_diameter(0)),
               dao + " at 0 pN", "7.6", 0, 0.5, kAssumedDao, role("fitted (0-100 pN; here 0 pN)")});
  c.push_back({"stretch-3d", "transverse diameter, rest with beads", "um", value_at("/rest_transverse_um"), constant(dao_transverse_diameter(0)),
               dao + " at 0 pN", "-", 0, 0.5, kAssumedDao, role("fitted (0-100 pN; here 0 pN)")});
  // At fixed forces within Dao et al.'s range (up to 193 pN): 50 pN inside erythro's stretching
  // set's fitted range, 150 pN beyond it (held back).
  for (const double f : {50.0, 150.0}) {
    const std::string r = f <= kStretchFitMaxForce_pN ? "fitted (0-100 pN)" : "held back (fitted to 0-100 pN)";
    CheckSpec ax{"stretch-3d", fmt::format("axial diameter at {:g} pN", f), "um", nullptr, constant(dao_axial_diameter(f)),
                 dao + fmt::format(" at {:g} pN", f), "-", 0, 0.5, kAssumedDao, role(r)};
    ax.curve = CheckSpec::CurvePoint{"curve.csv", "force_pN", "axial_um", f};
    c.push_back(ax);
    CheckSpec tr{"stretch-3d", fmt::format("transverse diameter at {:g} pN", f), "um", nullptr, constant(dao_transverse_diameter(f)),
                 dao + fmt::format(" at {:g} pN", f), "-", 0, 0.5, kAssumedDao, role(r)};
    tr.curve = CheckSpec::CurvePoint{"curve.csv", "force_pN", "transverse_um", f};
    c.push_back(tr);
  }
  c.push_back({"stretch-3d", "axial diameter at the 7 um stretch", "um", value_at("/axial_at_max_um"),
               [](const json& j) { return dao_axial_diameter(at(j, "/force_at_max_pN")); }, dao + " at erythro's force there", "14.6 (Fig. 6.5)",
               0, 0.5, kAssumedDao, stretch_role});
  c.push_back({"stretch-3d", "transverse diameter at the 7 um stretch", "um", value_at("/transverse_at_max_um"),
               [](const json& j) { return dao_transverse_diameter(at(j, "/force_at_max_pN")); }, dao + " at erythro's force there", "-", 0,
               0.5, kAssumedDao, stretch_role});
  for (const StageReference& s : kStages) {
    const std::string name = std::string(s.stage) + "-3d";
    c.push_back({name, "spicules", "1", value_at("/morphology/spicules_detected"), constant(s.count), "thesis Table 7.2 (3D, mean)",
                 "Fig. 7.4", 0, 2, kAssumedCount});
    c.push_back({name, "spicule tip radius (mean)", "um", value_at("/morphology/spicule_tip_radius_um/mean"), constant(s.radius_um),
                 "thesis Table 7.2 (r_spic, mean)", "-", 0.5, 0, kAssumedRadius});
  }
  return c;
}

std::string tolerance_text(const CheckSpec& s, const std::string& unit) {
  if (s.tolerance_rel > 0) return fmt::format("{:.0f}%", 100 * s.tolerance_rel);
  return unit == "1" ? fmt::format("{:g}", s.tolerance_abs) : fmt::format("{:g} {}", s.tolerance_abs, unit);
}

}  // namespace

std::vector<std::size_t> costliest_first(const std::vector<double>& cost) {
  std::vector<std::size_t> order(cost.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return cost[a] > cost[b]; });
  return order;
}

const std::vector<ValidationCase>& validation_cases() {
  static const std::vector<ValidationCase> cases = [] {
    std::vector<ValidationCase> v = {
        {"rest-2d", "Resting shape, 2D (thesis Ch. 3, T3.2)", "rest", {opt("preset", {"T3.2"})}, {}, {}, 0.12},
        {"rest-3d", "Resting shape, 3D (thesis Ch. 3, T3.3, N 482 refined once)", "rest",
         {opt("preset", {"T3.3"}), opt("n", {"482"}), opt("refine", {"1"})}, {}, {}, 0.20},
        {"indent-3d", "Adhesion and AFM indentation, 3D (thesis Ch. 4, T4.1-3D from T3.3's discocyte, N 482 refined once)", "indent",
         {opt("preset", {"T4.1-3D"}), opt("n", {"482"}), opt("refine", {"1"})}, {}, {}, 1.19},
        {"indent-2d", "Adhesion and AFM indentation, 2D (thesis Ch. 4, T4.1-2D)", "indent", {opt("preset", {"T4.1-2D"})}, {}, {}, 0.33},
        // T6.1's (and T4.1-3D's) preset start is T3.3's discocyte (data/presets.toml): the default.
        {"stretch-3d", "Optical-tweezer stretching, 3D (thesis Ch. 6, T6.1 from T3.3's discocyte, its preset start, N 482)", "stretch",
         {opt("preset", {"T6.1"}), opt("n", {"482"})}, {}, {}, 0.68},
    };
    for (const StageReference& s : kStages)
      v.push_back({std::string(s.stage) + "-3d", fmt::format("{}, 3D (thesis Ch. 7, T7.1-3D, Table 7.2)", s.stage), "shape",
                   {opt("preset", {"T7.1-3D"}), opt("stage", {s.stage})}, {}, {}, s.cost_s});
    // erythro's own sets (data/presets.toml, fitted by calibrations/erythro/*.toml), each at the N it
    // was fitted at, with its own preset start.
    for (ValidationCase& c : v) {
      if (c.name == "rest-3d") {
        c.erythro_parameters = {opt("preset", {"E-rest-3D"}), opt("n", {"1922"})};
        c.erythro_cost_s = 1.27;
      } else if (c.name == "stretch-3d") {
        c.erythro_parameters = {opt("preset", {"E-stretch-3D"}), opt("n", {"1922"})};
        c.erythro_cost_s = 3.15;
      } else if (c.name == "indent-3d") {
        c.erythro_parameters = {opt("preset", {"E-indent-3D"}), opt("n", {"1922"})};
        c.erythro_cost_s = 1.15;
      } else if (c.name.ends_with("-2d")) {
        c.erythro_missing = "erythro's fitted sets are 3D";
      } else {
        c.erythro_missing = "no erythro morphology set: no (mu, kappa) at N 1922 reaches Table 7.2's tips (docs/studies/fitted-sets.md §8)";
      }
    }
    // Each case runs a scenario of the registry (its command and its study cases).
    for (const ValidationCase& c : v)
      if (find_scenario(c.scenario) == nullptr)
        throw Error(fmt::format("validation case {}: scenario {} is not one of: {}", c.name, c.scenario, join_names(scenario_names())));
    return v;
  }();
  return cases;
}

void ValidationOptions::validate() const {
  if (executable.empty()) throw InputError("executable", "(empty)", "the erythro binary that runs the cases");
  if (jobs < 0) throw InputError("--jobs", std::to_string(jobs), "0 (the machine's cores) or more");
  if (!(timeout_s > 0)) throw InputError("--timeout", fmt::format("{:g}", timeout_s), "seconds > 0");
  for (const std::string& name : cases) {
    bool known = false;
    std::string names;
    for (const ValidationCase& c : validation_cases()) {
      known = known || c.name == name;
      names += (names.empty() ? "" : ", ") + c.name;
    }
    if (!known) throw InputError("--cases", name, "one of " + names);
  }
}

ValidationSets parse_validation_sets(const std::string& text) {
  if (text == "thesis") return ValidationSets::Thesis;
  if (text == "erythro") return ValidationSets::Erythro;
  if (text == "both") return ValidationSets::Both;
  throw InputError("--sets", text, "thesis (the thesis's tables), erythro (erythro's fitted sets) or both");
}

std::string to_string(ValidationSets s) {
  switch (s) {
    case ValidationSets::Thesis: return "thesis";
    case ValidationSets::Erythro: return "erythro";
    case ValidationSets::Both: return "both";
  }
  return "thesis";
}

int ValidationResult::passed(const std::string& set) const {
  int n = 0;
  for (const ValidationRow& r : rows) n += r.set == set && r.status == "pass";
  return n;
}

int ValidationResult::checks(const std::string& set) const {
  int n = 0;
  for (const ValidationRow& r : rows) n += r.set == set;
  return n;
}

int ValidationResult::passed() const { return passed(deciding_set); }
int ValidationResult::checks() const { return checks(deciding_set); }
int ValidationResult::failed() const { return checks() - passed(); }

std::vector<std::string> validation_sets_present(const ValidationResult& r) {
  std::vector<std::string> sets;
  for (const char* set : {"thesis", "erythro"})
    if (r.checks(set) > 0) sets.push_back(set);
  return sets;
}

namespace {
bool same_check(const ValidationRow& a, const ValidationRow& b) { return a.case_name == b.case_name && a.quantity == b.quantity; }
}  // namespace

bool opens_check(const ValidationResult& r, std::size_t i) { return i == 0 || !same_check(r.rows[i - 1], r.rows[i]); }

const ValidationRow* check_row(const ValidationResult& r, std::size_t i, const std::string& set) {
  std::size_t k = i;
  while (k > 0 && same_check(r.rows[k - 1], r.rows[i])) --k;
  for (; k < r.rows.size() && same_check(r.rows[k], r.rows[i]); ++k)
    if (r.rows[k].set == set) return &r.rows[k];
  return nullptr;
}

namespace {

std::string preset_of(const std::vector<std::pair<std::string, StudyValue>>& parameters) {
  for (const auto& [key, value] : parameters)
    if (key == "preset" && !value.args.empty()) return value.args.front();
  return "";
}

// One run of the pool: a case with one set's parameters.
struct ValidationRun {
  const ValidationCase* c = nullptr;
  std::string set;   // "thesis" or "erythro"
  std::string name;  // <case> or <case>-erythro: its outcome's name and directory
  const std::vector<std::pair<std::string, StudyValue>>* parameters = nullptr;
};

}  // namespace

ValidationResult run_validation(const ValidationOptions& o) {
  o.validate();
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<const ValidationCase*> todo;
  for (const ValidationCase& c : validation_cases())
    if (o.cases.empty() || std::find(o.cases.begin(), o.cases.end(), c.name) != o.cases.end()) todo.push_back(&c);
  std::vector<std::string> sets;
  if (o.sets != ValidationSets::Erythro) sets.push_back("thesis");
  if (o.sets != ValidationSets::Thesis) sets.push_back("erythro");
  std::vector<ValidationRun> runs;
  for (const ValidationCase* c : todo)
    for (const std::string& set : sets) {
      if (set == "thesis") runs.push_back({c, set, c->name, &c->parameters});
      else if (!c->erythro_parameters.empty()) runs.push_back({c, set, c->name + "-erythro", &c->erythro_parameters});
    }
  std::filesystem::create_directories(o.out / "cases");
  std::filesystem::remove(o.out / "summary.json");  // a stale summary must not vouch for this run's cases
  std::vector<StudySpec> specs(runs.size());
  std::vector<StudyCase> study_cases(runs.size());
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const ValidationRun& run = runs[i];
    specs[i].name = "validate-" + run.name;
    specs[i].scenario = run.c->scenario;
    specs[i].directory = o.out;
    specs[i].timeout_s = o.timeout_s;
    specs[i].keep_outputs = true;
    study_cases[i].parameters = *run.parameters;
    study_cases[i].args = case_arguments(run.c->scenario, *run.parameters);
    study_cases[i].hash = case_hash(run.c->scenario, *run.parameters);
    study_cases[i].label = run.name;
  }
  const int slots = o.jobs > 0 ? o.jobs : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  CasePool pool(o.executable, slots, "local");
  std::vector<double> cost;
  for (const ValidationRun& run : runs) cost.push_back(run.set == "thesis" ? run.c->cost_s : run.c->erythro_cost_s);
  const std::vector<std::size_t> order = costliest_first(cost);  // the start order; outcomes go back to the table's
  std::map<std::string, CaseRecord> records;  // by run name
  std::size_t next = 0;
  ValidationResult result;
  result.deciding_set = o.sets == ValidationSets::Thesis ? "thesis" : "erythro";
  while (records.size() < runs.size()) {
    while (next < runs.size() && pool.has_free_slot()) {
      const std::size_t i = order[next];
      const std::filesystem::path dir = o.out / "cases" / runs[i].name;
      std::filesystem::remove_all(dir);  // a stale case must not be read as this run's
      pool.start(specs[i], study_cases[i], static_cast<long>(i), dir);
      ++next;
    }
    for (CaseRecord& r : pool.collect(500)) {
      const ValidationRun& run = runs[static_cast<std::size_t>(r.position)];
      const std::string title = run.set == "thesis" ? run.c->title
                                                    : fmt::format("{}, with erythro's set {}", run.c->title, preset_of(*run.parameters));
      ValidationCaseOutcome out{run.name, title, to_string(r.status), r.message, r.exit_code, r.wall_s, o.out / "cases" / run.name, run.set};
      result.cases.push_back(out);
      if (o.progress) o.progress(out, static_cast<int>(records.size()) + 1, static_cast<int>(runs.size()));
      records.emplace(run.name, std::move(r));
    }
  }
  // Cases in the table's order.
  std::vector<ValidationCaseOutcome> ordered;
  for (const ValidationRun& run : runs)
    for (const ValidationCaseOutcome& oc : result.cases)
      if (oc.name == run.name) ordered.push_back(oc);
  result.cases = std::move(ordered);
  const auto asked = [&](const std::string& name) {
    return std::any_of(todo.begin(), todo.end(), [&](const ValidationCase* c) { return c->name == name; });
  };
  for (const CheckSpec& s : checks()) {
    if (!asked(s.case_name)) continue;
    const ValidationCase& vc = **std::find_if(todo.begin(), todo.end(), [&](const ValidationCase* c) { return c->name == s.case_name; });
    for (const std::string& set : sets) {
      ValidationRow row;
      row.case_name = s.case_name;
      row.quantity = s.quantity;
      row.unit = s.unit;
      row.set = set;
      row.experiment_source = s.experiment_source;
      row.thesis = s.thesis;
      row.tolerance = tolerance_text(s, s.unit);
      row.tolerance_basis = s.tolerance_basis;
      const bool erythro_set = set == "erythro";
      row.preset = preset_of(erythro_set ? vc.erythro_parameters : vc.parameters);
      if (erythro_set && (vc.erythro_parameters.empty() || !s.erythro_role)) {
        row.erythro = kNaN;
        row.experiment = s.experiment(json::object());
        row.tolerance_abs = s.tolerance_rel > 0 ? s.tolerance_rel * std::abs(row.experiment) : s.tolerance_abs;
        row.status = "no erythro set";
        row.role = vc.erythro_missing.empty() ? "no erythro set for this quantity" : vc.erythro_missing;
        result.rows.push_back(std::move(row));
        continue;
      }
      const auto it = records.find(erythro_set ? s.case_name + "-erythro" : s.case_name);
      json summary;
      const bool have = it != records.end() && !it->second.summary_json.empty();
      if (have) summary = json::parse(it->second.summary_json);
      const std::string run_name = erythro_set ? s.case_name + "-erythro" : s.case_name;
      row.erythro = !have ? kNaN : s.curve ? curve_value(o.out / "cases" / run_name, *s.curve) : s.erythro(summary);
      row.experiment = s.experiment(have ? summary : json::object());
      row.tolerance_abs = s.tolerance_rel > 0 ? s.tolerance_rel * std::abs(row.experiment) : s.tolerance_abs;
      if (erythro_set) row.role = s.erythro_role(have ? summary : json::object());
      const CaseStatus st = it != records.end() ? it->second.status : CaseStatus::Error;
      if (!have || !std::isfinite(row.erythro) || !std::isfinite(row.experiment))
        row.status = "not run";
      else if (st != CaseStatus::Ok)
        row.status = "fail (" + to_string(st) + ")";  // an unconverged run does not validate anything
      else
        row.status = std::abs(row.deviation()) <= row.tolerance_abs ? "pass" : "fail";
      result.rows.push_back(std::move(row));
    }
  }
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

namespace {

// A closed outline from a case's x/z CSV (e.g. profile.csv), or empty when the file is missing.
PlotSeries outline(const std::filesystem::path& file, std::string label, std::string color, bool dashed) {
  PlotSeries s{std::move(label), {}, {}, std::move(color), dashed};
  if (!std::filesystem::exists(file)) return s;
  const CsvTable t = read_csv(file);
  for (std::size_t i = 0; i < t.num_rows(); ++i) {
    s.x.push_back(t.row(i)[0]);
    s.y.push_back(t.row(i)[1]);
  }
  if (!s.x.empty()) {
    s.x.push_back(s.x.front());
    s.y.push_back(s.y.front());
  }
  return s;
}

// A set's name in the table's column groups and the figures' categories.
std::string set_label(const std::string& set) { return set == "thesis" ? "thesis's table" : "erythro's set"; }

// The figure of check rows[i]: one bar per set with its value, the experiment (a level per set: read
// at a run's own force it differs between sets) and the tolerance band about it.
ReportFigure check_figure(const ValidationResult& r, std::size_t i, const std::vector<std::string>& sets) {
  const ValidationRow& first = r.rows[i];
  const std::string unit = first.unit == "1" ? "" : " (" + first.unit + ")";
  ReportFigure f;
  f.spec = {first.case_name + ": " + first.quantity, "parameter set", first.quantity + unit, false, false, 640, 440};
  PlotSeries value{"value", {}, {}, "#1f77b4"}, measured{"experiment", {}, {}, "#d62728"}, lo{"- tolerance", {}, {}, "#f4a3a3", true},
      hi{"+ tolerance", {}, {}, "#f4a3a3", true};
  measured.level = lo.level = hi.level = true;
  std::string results;
  for (const std::string& set : sets) {
    const ValidationRow* v = check_row(r, i, set);
    const std::string who = set_label(set);
    f.categories.push_back(fmt::format("{} ({})", who, v && !v->preset.empty() ? v->preset : "none"));
    const bool have = v && std::isfinite(v->erythro);
    value.y.push_back(have ? v->erythro : kNaN);
    measured.y.push_back(v ? v->experiment : kNaN);
    lo.y.push_back(v ? v->experiment - v->tolerance_abs : kNaN);
    hi.y.push_back(v ? v->experiment + v->tolerance_abs : kNaN);
    results += fmt::format("{}{}: {}{}", results.empty() ? "" : "; ", who, v ? v->status : "no row",
                           v && !v->role.empty() ? " (" + v->role + ")" : "");
  }
  f.series = {value, measured, lo, hi};
  f.caption = fmt::format("{}. Experiment: {}; tolerance {} ({}). A missing bar: no value (see the table).", results, first.experiment_source,
                          first.tolerance, first.tolerance_basis);
  return f;
}

}  // namespace

void write_validation_outputs(const ValidationResult& r, const ValidationOptions& o) {
  DeferredFlush batch;  // the files reach the disk at once, before the summary.json that vouches for them
  const std::filesystem::path& dir = o.out;
  std::filesystem::create_directories(dir);
  std::filesystem::remove(dir / "summary.json");
  // validation.csv: one row per check (text columns quoted).
  {
    std::string csv = "case,quantity,unit,set,preset,role,experiment,experiment_source,thesis,erythro,deviation,relative_deviation,tolerance,"
                      "tolerance_abs,tolerance_basis,status\n";
    auto q = [](const std::string& s) {
      std::string out = "\"";
      for (char ch : s) out += ch == '"' ? std::string("\"\"") : std::string(1, ch);
      return out + "\"";
    };
    for (const ValidationRow& v : r.rows)
      csv += fmt::format("{},{},{},{},{},{},{:.10g},{},{},{:.10g},{:.6g},{:.6g},{},{:.6g},{},{}\n", q(v.case_name), q(v.quantity), q(v.unit),
                         q(v.set), q(v.preset), q(v.role), v.experiment,
                         q(v.experiment_source), q(v.thesis), v.erythro, v.deviation(), v.relative_deviation(), q(v.tolerance),
                         v.tolerance_abs, q(v.tolerance_basis), q(v.status));
    write_file_atomic(dir / "validation.csv", csv);
  }
  const std::vector<std::string> sets = validation_sets_present(r);
  RunReport report;
  report.title = "erythro validate: the validation cases against the experiments";
  std::string counts;
  for (const std::string& set : sets)
    counts += fmt::format("{}{}: {} of {} checks pass", counts.empty() ? "" : "; ", set == "thesis" ? "the thesis's tables" : "erythro's sets",
                          r.passed(set), r.checks(set));
  report.subtitle = fmt::format("{} (the verdict follows {}); {} cases in {:.1f} s. Tolerances and their bases are in the table; "
                                "'assumed' marks a tolerance the experiment gives no spread for.",
                                counts, r.deciding_set == "thesis" ? "the thesis's tables" : "erythro's sets", r.cases.size(), r.wall_s);
  {
    // One row per check, a column group per set (its preset, value, deviation, result; erythro's
    // also whether the set was fitted to that quantity or it was held back).
    // The experiment per set: read at the run's own force (Dao et al. at the 7 um stretch) it differs.
    std::vector<std::string> cols = {"case", "quantity", "unit", "thesis (text)"};
    for (const std::string& set : sets) {
      const std::string who = set_label(set);
      cols.insert(cols.end(), {who + ": preset", who + ": value", who + ": experiment", who + ": deviation (%)", who + ": result"});
      if (set == "erythro") cols.push_back("erythro's set: fitted / held back");
    }
    cols.insert(cols.end(), {"tolerance", "experiment's source", "tolerance's basis"});
    // The deciding set's result column is the table's status column.
    int status_column = 4;
    for (const std::string& set : sets) {
      if (set == r.deciding_set) {
        status_column += 4;
        break;
      }
      status_column += set == "erythro" ? 6 : 5;
    }
    ReportTable t{"Validation", "deviation = value - experiment; pass when |deviation| <= tolerance (and the run converged)", cols, {},
                  status_column, 2};
    for (std::size_t i = 0; i < r.rows.size(); ++i) {
      const ValidationRow& first = r.rows[i];
      if (!opens_check(r, i)) continue;
      std::vector<ordered_json> row = {first.case_name, first.quantity, first.unit, first.thesis};
      for (const std::string& set : sets) {
        const ValidationRow* v = check_row(r, i, set);
        if (v == nullptr) {
          row.insert(row.end(), {"-", nullptr, nullptr, nullptr, "-"});
          if (set == "erythro") row.push_back("-");
          continue;
        }
        row.insert(row.end(), {v->preset.empty() ? "-" : v->preset, number_or_null(v->erythro), number_or_null(v->experiment),
                               number_or_null(100 * v->relative_deviation()), v->status});
        if (set == "erythro") row.push_back(v->role);
      }
      row.insert(row.end(), {first.tolerance, first.experiment_source, first.tolerance_basis});
      t.rows.push_back(std::move(row));
    }
    report.tables.push_back(std::move(t));
  }
  ReportTable ct{"Cases", "each case's own report: cases/<case>/report.html", {"case", "what", "status", "exit code", "wall (s)", "message"}, {}, -1};
  for (const ValidationCaseOutcome& c : r.cases)
    ct.rows.push_back({c.name, c.title, c.status, c.exit_code, c.wall_s, c.message});
  report.tables.push_back(std::move(ct));

  // Figures: each against its reference, with the thesis figure to compare named in the caption;
  // drawn side by side on the cores, which the cases have left (write_figures).
  std::vector<ReportFigure> figures;
  {
    // One bar per check and set (a set without a value there: no bar).
    std::vector<std::string> cats;
    std::vector<PlotSeries> devs;
    for (const std::string& set : sets)
      devs.push_back({set == "thesis" ? "thesis's tables" : "erythro's sets", {}, {}, set == "thesis" ? "#1f77b4" : "#2ca02c"});
    for (std::size_t i = 0; i < r.rows.size(); ++i) {
      const ValidationRow& v = r.rows[i];
      if (!opens_check(r, i)) continue;
      cats.push_back(v.case_name + ": " + v.quantity);
      for (std::size_t k = 0; k < sets.size(); ++k) {
        const ValidationRow* w = check_row(r, i, sets[k]);
        const double y = w && std::isfinite(w->erythro) ? w->deviation_in_tolerances() : kNaN;
        devs[k].y.push_back(std::isfinite(y) ? y : 0.0);
      }
    }
    if (!cats.empty())
      figures.push_back(ReportFigure{"deviations", {"Deviation from the experiment in units of the tolerance", "check", "deviation / tolerance", false, false, 980, 560},
          devs, cats, "A check passes when its bar lies within -1 .. +1 (a missing value is drawn as 0: see the table).", {}});
  }
  const std::filesystem::path cases = dir / "cases";
  if (std::filesystem::exists(cases / "rest-3d" / "profile.csv") || std::filesystem::exists(cases / "rest-2d" / "profile.csv") ||
      std::filesystem::exists(cases / "rest-3d-erythro" / "profile.csv")) {
    std::vector<PlotSeries> s = {outline(cases / "rest-3d" / "profile.csv", "erythro 3D (T3.3)", "#1f77b4", false),
                                 outline(cases / "rest-2d" / "profile.csv", "erythro 2D (T3.2)", "#ff7f0e", false),
                                 outline(cases / "rest-3d-erythro" / "profile.csv", "erythro 3D, erythro's set (E-rest-3D)", "#2ca02c", false),
                                 outline(cases / "rest-3d" / "evans_fung.csv", "Evans-Fung 1972", "#d62728", true)};
    figures.push_back(ReportFigure{"rest_sections", {"Resting cross-sections against Evans-Fung", "x (um)", "z (um)", false, true},
        s, {}, "Compare with the thesis's Figs. 3.7c (2D) and 3.9a (3D).", {}});
  }
  if (std::filesystem::exists(cases / "indent-3d" / "curve.csv") || std::filesystem::exists(cases / "indent-2d" / "curve.csv") ||
      std::filesystem::exists(cases / "indent-3d-erythro" / "curve.csv")) {
    std::vector<PlotSeries> s = {curve(cases / "indent-3d" / "curve.csv", "depth_nm", "resultant_force_nN", "erythro 3D (T4.1-3D)", "#1f77b4"),
                                 curve(cases / "indent-2d" / "curve.csv", "depth_nm", "resultant_force_nN", "erythro 2D (T4.1-2D)", "#ff7f0e"),
                                 curve(cases / "indent-3d-erythro" / "curve.csv", "depth_nm", "resultant_force_nN",
                                       "erythro 3D, erythro's set (E-indent-3D)", "#2ca02c")};
    PlotSeries ref{"Eq. 4.1, 7.57 kPa", {}, {}, "#d62728", true}, lo{"Eq. 4.1, 7.57 - 3.25 kPa", {}, {}, "#d62728", true},
        hi{"Eq. 4.1, 7.57 + 3.25 kPa", {}, {}, "#d62728", true};
    for (int k = 0; k <= 20; ++k) {
      const double d = 0.01 * k, f = units::to_nanonewton(reference_indentation_force(d));
      for (PlotSeries* p : {&ref, &lo, &hi}) p->x.push_back(10.0 * k);
      ref.y.push_back(f);
      lo.y.push_back(f * (kIndentE_kPa - kIndentE_sd_kPa) / kIndentE_kPa);
      hi.y.push_back(f * (kIndentE_kPa + kIndentE_sd_kPa) / kIndentE_kPa);
    }
    lo.color = hi.color = "#f4a3a3";
    s.insert(s.end(), {ref, lo, hi});
    figures.push_back(ReportFigure{"indentation", {"Force against depth, 5 um bead at the centre", "depth (nm)", "force (nN)"}, s,
        {}, "The band is the experiment's spread of E (n = 26). Compare with the thesis's Fig. 4.6.", {}});
  }
  if (std::filesystem::exists(cases / "stretch-3d" / "curve.csv") || std::filesystem::exists(cases / "stretch-3d-erythro" / "curve.csv")) {
    const std::filesystem::path f = cases / "stretch-3d" / "curve.csv", fe = cases / "stretch-3d-erythro" / "curve.csv";
    PlotSeries ax = curve(f, "force_pN", "axial_um", "axial (T6.1)", "#1f77b4"), tr = curve(f, "force_pN", "transverse_um", "transverse (T6.1)", "#ff7f0e");
    PlotSeries axe = curve(fe, "force_pN", "axial_um", "axial (erythro's set E-stretch-3D)", "#1f77b4"),
               tre = curve(fe, "force_pN", "transverse_um", "transverse (erythro's set E-stretch-3D)", "#ff7f0e");
    ax.points = tr.points = axe.points = tre.points = true;
    axe.color = "#2ca02c";
    tre.color = "#9467bd";
    PlotSeries dax{"axial, Dao et al.", {0, kDaoMaxForce_pN}, {dao_axial_diameter(0), dao_axial_diameter(kDaoMaxForce_pN)}, "#1f77b4", true};
    PlotSeries dtr{"transverse, Dao et al.", {0, kDaoMaxForce_pN}, {dao_transverse_diameter(0), dao_transverse_diameter(kDaoMaxForce_pN)},
                   "#ff7f0e", true};
    figures.push_back(ReportFigure{"stretching", {"Diameters against the force per bead (T6.1)", "force per bead (pN)", "diameter (um)"},
        {ax, tr, axe, tre, dax, dtr}, {},
        "erythro's set was fitted to the trends at 0-100 pN (larger forces: held back). Compare with the "
        "thesis's Fig. 6.7.",
        {}});
  }
  {
    std::vector<std::string> cats;
    std::vector<PlotSeries> s;
    for (const std::string& set : sets)
      s.push_back({set == "thesis" ? "T7.1-3D (thesis)" : "erythro's set", {}, {}, set == "thesis" ? "#1f77b4" : "#2ca02c"});
    PlotSeries table{"Table 7.2", {}, {}, "#d62728"};
    for (std::size_t i = 0; i < r.rows.size(); ++i) {
      if (r.rows[i].quantity != "spicules" || !opens_check(r, i)) continue;
      cats.push_back(r.rows[i].case_name);
      for (std::size_t k = 0; k < sets.size(); ++k) {
        const ValidationRow* w = check_row(r, i, sets[k]);
        s[k].y.push_back(w ? w->erythro : kNaN);
      }
      table.y.push_back(r.rows[i].experiment);
    }
    // A set with no value at any stage (erythro has no morphology set) gets no series.
    std::erase_if(s, [](const PlotSeries& p) { return std::none_of(p.y.begin(), p.y.end(), [](double y) { return std::isfinite(y); }); });
    s.push_back(table);
    if (!cats.empty())
      figures.push_back(ReportFigure{"spicules", {"Spicules per cell, echinocyte stages (3D)", "stage", "spicules"}, s, cats,
          "Compare with the thesis's Fig. 7.4.", {}});
  }
  // A figure per check: each set's value beside the experiment and its tolerance band.
  for (std::size_t i = 0, n = 0; i < r.rows.size(); ++i) {
    if (!opens_check(r, i)) continue;
    ++n;
    const ValidationRow& first = r.rows[i];
    ReportFigure f = check_figure(r, i, sets);
    f.name = fmt::format("check_{:02d}_{}", n, first.case_name);
    figures.push_back(std::move(f));
  }
  for (ReportFigure& f : write_figures(dir, std::move(figures))) report.figures.push_back(std::move(f));
  ordered_json summary;
  summary["erythro_version"] = ERYTHRO_VERSION;
  summary["command"] = "validate";
  summary["sets"] = to_string(o.sets);
  summary["deciding_set"] = r.deciding_set;
  summary["checks"] = r.checks();
  summary["passed"] = r.passed();
  summary["failed"] = r.failed();
  summary["all_passed"] = r.all_passed();
  ordered_json per_set = ordered_json::object();
  for (const std::string& set : sets) per_set[set] = {{"checks", r.checks(set)}, {"passed", r.passed(set)}};
  summary["per_set"] = per_set;
  summary["wall_s"] = r.wall_s;
  ordered_json cj = ordered_json::array();
  for (const ValidationCaseOutcome& c : r.cases)
    cj.push_back({{"name", c.name}, {"set", c.set}, {"title", c.title}, {"status", c.status}, {"exit_code", c.exit_code}, {"wall_s", c.wall_s},
                  {"message", c.message}});
  summary["cases"] = cj;
  ordered_json rows = ordered_json::array();
  for (const ValidationRow& v : r.rows)
    rows.push_back({{"case", v.case_name}, {"quantity", v.quantity}, {"unit", v.unit}, {"set", v.set}, {"preset", v.preset}, {"role", v.role},
                    {"experiment", number_or_null(v.experiment)},
                    {"experiment_source", v.experiment_source}, {"thesis", v.thesis}, {"erythro", number_or_null(v.erythro)},
                    {"deviation", number_or_null(v.deviation())}, {"tolerance", v.tolerance}, {"tolerance_abs", v.tolerance_abs},
                    {"tolerance_basis", v.tolerance_basis}, {"status", v.status}});
  summary["rows"] = rows;
  report.summary = summary;
  ordered_json settings;
  settings["cases"] = ordered_json::array();
  for (const ValidationCaseOutcome& c : r.cases) {
    for (const ValidationCase& vc : validation_cases()) {
      const bool erythro_set = c.set == "erythro";
      if ((erythro_set ? vc.name + "-erythro" : vc.name) != c.name) continue;
      std::string line = "erythro";
      for (const std::string& a : case_arguments(vc.scenario, erythro_set ? vc.erythro_parameters : vc.parameters)) line += " " + a;
      settings["cases"].push_back(c.name + ": " + line);
    }
  }
  settings["sets"] = to_string(o.sets);
  settings["jobs"] = o.jobs;
  settings["timeout_s"] = o.timeout_s;
  report.settings = settings;
  write_report_html(dir / "report.html", report);
  batch.write_last(dir / "summary.json", summary.dump(2) + "\n");
}

}  // namespace erythro
