#include "erythro/study/validation.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <unistd.h>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "erythro/config/presets.hpp"
#include "erythro/config/scenario_registry.hpp"
#include "erythro/core/error.hpp"

namespace erythro {
namespace {

std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::path(testing::TempDir()) / ("erythro_validation_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  return dir;
}

// Options running one case with the given sets, one case at a time, into a fresh directory.
ValidationOptions one_case(const std::string& dir, const std::string& case_name, ValidationSets sets) {
  ValidationOptions o;
  o.executable = ERYTHRO_CLI_PATH;
  o.out = fresh_dir(dir);
  o.cases = {case_name};
  o.jobs = 1;
  o.sets = sets;
  return o;
}

nlohmann::json read_json(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return nlohmann::json::parse(ss.str());
}

TEST(Validation, CasesHaveUniqueNamesAndKnownScenarios) {
  std::set<std::string> names;
  for (const ValidationCase& c : validation_cases()) {
    EXPECT_TRUE(names.insert(c.name).second) << c.name;
    // A scenario of the registry, run in a dimension it supports (the case's preset's).
    const ScenarioInfo* s = find_scenario(c.scenario);
    ASSERT_NE(s, nullptr) << c.name << ": " << c.scenario;
    std::string preset;
    for (const auto& [key, value] : c.parameters)
      if (key == "preset") preset = value.args.at(0);
    ASSERT_FALSE(preset.empty()) << c.name;
    EXPECT_TRUE(s->supports(find_preset(preset).params.dim)) << c.name << ": " << c.scenario << " with " << preset;
  }
  for (const char* needed : {"rest-2d", "rest-3d", "indent-3d", "indent-2d", "stretch-3d", "echinocyte-I-3d"}) EXPECT_TRUE(names.count(needed)) << needed;
}

// The pool starts the costliest case first (the order does not touch the results); ties keep
// the table's order. Every case carries a positive cost for each set it runs.
TEST(Validation, CasesStartCostliestFirst) {
  EXPECT_EQ(costliest_first({0.1, 1.2, 0.3, 1.2, 0.9}), (std::vector<std::size_t>{1, 3, 4, 2, 0}));
  EXPECT_TRUE(costliest_first({}).empty());
  for (const ValidationCase& c : validation_cases()) {
    EXPECT_GT(c.cost_s, 0) << c.name;
    if (!c.erythro_parameters.empty()) {
      EXPECT_GT(c.erythro_cost_s, 0) << c.name;
    }
  }
}

TEST(Validation, RefusesUnknownCasesAndBadOptions) {
  ValidationOptions o;
  o.executable = ERYTHRO_CLI_PATH;
  o.cases = {"rest-4d"};
  try {
    o.validate();
    FAIL() << "accepted an unknown case";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "--cases");
    EXPECT_NE(std::string(e.what()).find("rest-2d"), std::string::npos);  // says what is allowed
  }
  o.cases = {};
  o.timeout_s = 0;
  EXPECT_THROW(o.validate(), InputError);
  o.timeout_s = 10;
  o.executable.clear();
  EXPECT_THROW(o.validate(), InputError);
}

// The 2D resting shape, run for real: each row's erythro value is the case's summary.json value,
// the experiment value is Evans & Fung's (thesis Table 2.1: D 7.82 um, centre 0.81 um), and pass
// means |deviation| <= 10% of it.
TEST(Validation, RestTwoDRowsComeFromTheCaseAndFollowTheTolerance) {
  const ValidationOptions o = one_case("rest2d", "rest-2d", ValidationSets::Thesis);
  const ValidationResult r = run_validation(o);
  write_validation_outputs(r, o);
  ASSERT_EQ(r.cases.size(), 1u);
  EXPECT_EQ(r.cases[0].status, "ok");
  ASSERT_EQ(r.rows.size(), 3u);
  const auto summary = read_json(o.out / "cases" / "rest-2d" / "summary.json");
  EXPECT_DOUBLE_EQ(r.rows[0].erythro, summary["diameter_um"].get<double>());
  EXPECT_DOUBLE_EQ(r.rows[2].erythro, summary["thickness_min_um"].get<double>());
  EXPECT_NEAR(r.rows[0].experiment, 7.82, 0.01);
  EXPECT_NEAR(r.rows[2].experiment, 0.81, 1e-9);
  for (const ValidationRow& v : r.rows) {
    EXPECT_NEAR(v.tolerance_abs, 0.10 * v.experiment, 1e-12);
    EXPECT_EQ(v.status, std::abs(v.erythro - v.experiment) <= v.tolerance_abs ? "pass" : "fail") << v.quantity;
    EXPECT_FALSE(v.tolerance_basis.empty());
  }
  const auto out = read_json(o.out / "summary.json");
  EXPECT_EQ(out["passed"].get<int>(), r.passed());
  EXPECT_EQ(out["all_passed"].get<bool>(), r.all_passed());
  EXPECT_TRUE(std::filesystem::exists(o.out / "report.html"));
  EXPECT_TRUE(std::filesystem::exists(o.out / "validation.csv"));
  EXPECT_TRUE(std::filesystem::exists(o.out / "rest_sections.png"));
  EXPECT_TRUE(std::filesystem::exists(o.out / "cases" / "rest-2d" / "report.html"));
}

// A case that cannot run gives "not run" rows, never a pass.
TEST(Validation, ACaseThatCannotRunFailsItsRows) {
  ValidationOptions o;
  o.executable = "/bin/false";
  o.out = fresh_dir("broken");
  o.cases = {"rest-2d"};
  const ValidationResult r = run_validation(o);
  ASSERT_EQ(r.rows.size(), 3u);
  for (const ValidationRow& v : r.rows) EXPECT_EQ(v.status, "not run");
  EXPECT_FALSE(r.all_passed());
}

TEST(Validation, SetsParseAndRefuse) {
  EXPECT_EQ(parse_validation_sets("thesis"), ValidationSets::Thesis);
  EXPECT_EQ(parse_validation_sets("erythro"), ValidationSets::Erythro);
  EXPECT_EQ(parse_validation_sets("both"), ValidationSets::Both);
  try {
    parse_validation_sets("mine");
    FAIL() << "accepted an unknown set";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "--sets");
    EXPECT_NE(std::string(e.what()).find("thesis"), std::string::npos);
  }
  // Every erythro set a case names is a preset; a case without one says why.
  for (const ValidationCase& c : validation_cases()) {
    if (c.erythro_parameters.empty()) {
      EXPECT_FALSE(c.erythro_missing.empty()) << c.name;
      continue;
    }
    std::string preset;
    for (const auto& [key, value] : c.erythro_parameters)
      if (key == "preset") preset = value.args.at(0);
    ASSERT_FALSE(preset.empty()) << c.name;
    EXPECT_TRUE(find_preset(preset).fit) << c.name << ": " << preset << " is not one of erythro's fitted sets";
  }
}

// Both sets on a case erythro has no set for: the thesis's rows as before, erythro's rows say so
// and fail, and the verdict follows erythro's.
TEST(Validation, BothSetsWithoutAnErythroSetSayWhyAndFail) {
  const ValidationOptions o = one_case("both2d", "rest-2d", ValidationSets::Both);
  const ValidationResult r = run_validation(o);
  write_validation_outputs(r, o);
  ASSERT_EQ(r.rows.size(), 6u);
  EXPECT_EQ(r.checks("thesis"), 3);
  EXPECT_EQ(r.checks("erythro"), 3);
  EXPECT_EQ(r.deciding_set, "erythro");
  for (const ValidationRow& v : r.rows) {
    if (v.set == "thesis") {
      EXPECT_EQ(v.preset, "T3.2");
      EXPECT_TRUE(v.status == "pass" || v.status == "fail") << v.status;
    } else {
      EXPECT_EQ(v.status, "no erythro set");
      EXPECT_NE(v.role.find("3D"), std::string::npos) << v.role;
      EXPECT_TRUE(std::isnan(v.erythro));
    }
  }
  EXPECT_FALSE(r.all_passed());
  EXPECT_EQ(r.cases.size(), 1u);  // nothing ran for the missing set
  const auto out = read_json(o.out / "summary.json");
  EXPECT_EQ(out["deciding_set"].get<std::string>(), "erythro");
  EXPECT_EQ(out["per_set"]["thesis"]["checks"].get<int>(), 3);
  EXPECT_EQ(out["rows"][1]["set"].get<std::string>(), "erythro");
  // A figure per check, both sets in it: the thesis's value as a bar, none for the missing set.
  for (int k = 1; k <= 3; ++k) {
    const auto svg_path = o.out / fmt::format("check_{:02d}_rest-2d.svg", k);
    ASSERT_TRUE(std::filesystem::exists(svg_path)) << svg_path;
    EXPECT_TRUE(std::filesystem::exists(o.out / fmt::format("check_{:02d}_rest-2d.png", k)));
    std::ifstream in(svg_path);
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string svg = ss.str();
    EXPECT_NE(svg.find("thesis's table (T3.2)"), std::string::npos);
    EXPECT_NE(svg.find("erythro's set (none)"), std::string::npos);
    std::size_t value_fills = 0;
    for (std::size_t p = svg.find("fill=\"#1f77b4\""); p != std::string::npos; p = svg.find("fill=\"#1f77b4\"", p + 1)) ++value_fills;
    EXPECT_EQ(value_fills, 2u);  // the thesis's bar and the legend's swatch
  }
  EXPECT_FALSE(std::filesystem::exists(o.out / "check_04_rest-2d.svg"));
}

// erythro's rest set on the 3D rest: the case runs with E-rest-3D at its fitted N, every row
// names the preset, says it was fitted to that quantity, and takes its value from the case.
TEST(Validation, ErythroSetRunsItsPresetAndMarksFittedRows) {
  const ValidationOptions o = one_case("erythro3d", "rest-3d", ValidationSets::Erythro);
  const ValidationResult r = run_validation(o);
  write_validation_outputs(r, o);
  ASSERT_EQ(r.cases.size(), 1u);
  EXPECT_EQ(r.cases[0].name, "rest-3d-erythro");
  EXPECT_EQ(r.cases[0].status, "ok") << r.cases[0].message;
  const auto summary = read_json(o.out / "cases" / "rest-3d-erythro" / "summary.json");
  EXPECT_EQ(summary["preset"].get<std::string>(), "E-rest-3D");
  EXPECT_EQ(summary["n"].get<int>(), 1922);
  ASSERT_EQ(r.rows.size(), 4u);
  for (const ValidationRow& v : r.rows) {
    EXPECT_EQ(v.set, "erythro");
    EXPECT_EQ(v.preset, "E-rest-3D");
    EXPECT_EQ(v.role.rfind("fitted", 0), 0u) << v.role;
  }
  EXPECT_DOUBLE_EQ(r.rows[0].erythro, summary["diameter_um"].get<double>());
  EXPECT_DOUBLE_EQ(r.rows[3].erythro, summary["evans_fung"]["thickness_rms_um"].get<double>());
  EXPECT_TRUE(std::filesystem::exists(o.out / "rest_sections.png"));
}

// The stretching rows at fixed forces are read off the case's own force-diameter curve: here
// recomputed from its curve.csv by linear interpolation, and compared with Dao et al.'s trend there.
TEST(Validation, StretchRowsAtFixedForcesComeFromTheCasesCurve) {
  const ValidationOptions o = one_case("stretch", "stretch-3d", ValidationSets::Thesis);
  const ValidationResult r = run_validation(o);
  ASSERT_EQ(r.cases.size(), 1u);
  ASSERT_EQ(r.cases[0].status, "ok") << r.cases[0].message;
  std::ifstream in(o.out / "cases" / "stretch-3d" / "curve.csv");
  std::string header, line;
  std::getline(in, header);
  std::vector<std::string> cols;
  {
    std::stringstream h(header);
    std::string c;
    while (std::getline(h, c, ',')) cols.push_back(c);
  }
  const auto col = [&](const std::string& n) { return static_cast<std::size_t>(std::find(cols.begin(), cols.end(), n) - cols.begin()); };
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::stringstream ls(line);
    std::string c;
    while (std::getline(ls, c, ',')) v.push_back(std::strtod(c.c_str(), nullptr));
    rows.push_back(v);
  }
  const auto at = [&](double f, const std::string& y) {
    for (std::size_t i = 1; i < rows.size(); ++i) {
      const double f0 = rows[i - 1][col("force_pN")], f1 = rows[i][col("force_pN")];
      if (f >= f0 && f <= f1) return rows[i - 1][col(y)] + (f - f0) / (f1 - f0) * (rows[i][col(y)] - rows[i - 1][col(y)]);
    }
    return std::nan("");
  };
  int seen = 0;
  for (const ValidationRow& v : r.rows) {
    for (const double f : {50.0, 150.0})
      for (const char* which : {"axial", "transverse"}) {
        if (v.quantity != fmt::format("{} diameter at {:g} pN", which, f)) continue;
        ++seen;
        EXPECT_NEAR(v.erythro, at(f, std::string(which) + "_um"), 1e-9) << v.quantity;
        const double dao = std::string(which) == "axial" ? 0.016 * f + 7.6165 : -0.0059 * f + 6.7801;  // thesis Eqs. 6.1, 6.2
        EXPECT_NEAR(v.experiment, dao, 1e-9) << v.quantity;
      }
  }
  EXPECT_EQ(seen, 4);
}

}  // namespace
}  // namespace erythro
