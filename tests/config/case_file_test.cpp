#include "erythro/config/case_file.hpp"

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "support/input_error.hpp"
#include "erythro/config/presets.hpp"

namespace erythro {
namespace {

using test::input_error_message;
using ::testing::HasSubstr;

const std::string kFull3D = R"(
[case]
scenario = "rest"
preset = "T3.3"

[model]
n = 1922
radius = "3.3 um"
R_V = 0.6
k_L = "2.1e-4 N/m"
k_B = "5.3e-15 J/rad"
k_A = "1.4e11 J/m^4"
k_V = "7e-10 J"
alpha0 = "180 deg"
scaling = "none"

[run]
refine = 1
minimizer = "fire"
force_tolerance = 1e-6
max_iterations = 200000
seed = 1
perturbation = "1 nm"
snapshot_every = 500
)";

std::string case_error(const std::string& text) {
  return input_error_message([&] { parse_case_toml(text, "case.toml"); });
}

// A case on preset `preset` with the given [model] and [run] lines.
std::string make_case(const std::string& preset, const std::string& model, const std::string& run = "") {
  return "[case]\nscenario = \"rest\"\npreset = \"" + preset + "\"\n[model]\n" + model + "\n[run]\n" + run + "\n";
}

TEST(CaseFile, FullThreeDimensionalCaseParses) {
  const CaseFile c = parse_case_toml(kFull3D, "case.toml");
  EXPECT_EQ(c.scenario, "rest");
  EXPECT_EQ(c.preset, "T3.3");
  EXPECT_EQ(c.model.n, 1922);
  EXPECT_DOUBLE_EQ(*c.model.radius_um, 3.3);
  EXPECT_DOUBLE_EQ(*c.model.reduction, 0.6);
  EXPECT_DOUBLE_EQ(c.model.coefficients.at("k_L"), 210.0);  // 2.1e-4 N/m
  EXPECT_DOUBLE_EQ(c.model.coefficients.at("k_B"), 5300.0);    // 5.3e-15 J/rad
  EXPECT_DOUBLE_EQ(c.model.coefficients.at("k_A"), 1.4e5);     // 1.4e11 J/m^4
  EXPECT_DOUBLE_EQ(c.model.coefficients.at("k_V"), 7e8);     // 7e-10 J
  EXPECT_DOUBLE_EQ(*c.model.alpha0_deg, 180.0);
  EXPECT_EQ(c.model.scaling, CoefficientScaling::None);
  EXPECT_EQ(c.run.refine, 1);
  EXPECT_EQ(c.run.minimizer, "fire");
  EXPECT_DOUBLE_EQ(*c.run.force_tolerance, 1e-6);
  EXPECT_EQ(c.run.max_iterations, 200000L);
  EXPECT_EQ(c.run.seed, 1u);
  EXPECT_DOUBLE_EQ(*c.run.perturbation_um, 0.001);  // 1 nm
  EXPECT_EQ(c.run.snapshot_every, 500);
}

TEST(CaseFile, MinimalCaseLeavesEverythingUnset) {
  const CaseFile c = parse_case_toml("[case]\nscenario = \"rest\"\npreset = \"T3.2\"\n", "min.toml");
  EXPECT_EQ(c.preset, "T3.2");
  EXPECT_FALSE(c.model.n || c.model.radius_um || c.model.reduction || !c.model.coefficients.empty() ||
               c.model.alpha0_deg || c.model.scaling);
  EXPECT_FALSE(c.run.refine || c.run.minimizer || c.run.force_tolerance || c.run.max_iterations || c.run.seed ||
               c.run.perturbation_um || c.run.snapshot_every);
}

TEST(CaseFile, TwoDimensionalKeysForTwoDimensionalPreset) {
  const CaseFile c = parse_case_toml(
      make_case("T3.2", "n = 100\nR_A = 0.5\nk_l = \"30 N/m\"\nk_b = \"4e-15 J/rad\"\nk_a = \"2.3e-10 J\"",
                "minimizer = \"lbfgs\""),
      "c.toml");
  EXPECT_EQ(c.model.n, 100);
  EXPECT_DOUBLE_EQ(*c.model.reduction, 0.5);
  EXPECT_DOUBLE_EQ(c.model.coefficients.at("k_l"), 3e7);  // 30 N/m
  EXPECT_DOUBLE_EQ(c.model.coefficients.at("k_b"), 4000.0);  // 4e-15 J/rad
  EXPECT_DOUBLE_EQ(c.model.coefficients.at("k_a"), 2.3e8);   // 2.3e-10 J
  EXPECT_EQ(c.run.minimizer, "lbfgs");
}

TEST(CaseFile, ApplyOverridesKeepsPresetValuesNotOverridden) {
  ModelOverrides o;
  o.n = 1922;
  o.coefficients["k_L"] = 210.0;
  o.scaling = CoefficientScaling::DivideByN;
  const ModelParameters p = apply_overrides(find_preset("T3.3").params, o);
  EXPECT_EQ(p.dim, 3);
  EXPECT_EQ(p.n, 1922);
  EXPECT_DOUBLE_EQ(p.k_stretch, 210.0);
  EXPECT_DOUBLE_EQ(p.k_bend, 1.8e4);   // T3.3: 1.8e-14 J/rad
  EXPECT_DOUBLE_EQ(p.k_area, 1.8e6);   // T3.3: 1.8e12 J/m^4
  EXPECT_DOUBLE_EQ(p.k_volume, 1e8);   // T3.3: 1e-10 J
  EXPECT_DOUBLE_EQ(p.radius_um, 3.3);
  EXPECT_EQ(p.scaling, CoefficientScaling::DivideByN);

  ModelOverrides bad;
  bad.reduction = 1.2;
  EXPECT_THAT(input_error_message([&] { apply_overrides(find_preset("T3.3").params, bad); }),
              HasSubstr("invalid R_V = 1.2"));
}

TEST(CaseFile, RunStartParsesAndBadStartRefused) {
  const CaseFile c = parse_case_toml(make_case("T6.1", "", "start = \"preset:T3.3\""), "case.toml");
  ASSERT_TRUE(c.run.start);
  EXPECT_EQ(c.run.start->label(), "preset:T3.3");
  EXPECT_EQ(parse_case_toml(make_case("T6.1", "", "start = \"sphere\""), "case.toml").run.start->kind, StartSpec::Kind::Sphere);
  EXPECT_FALSE(parse_case_toml(make_case("T6.1", ""), "case.toml").run.start);
  EXPECT_THAT(case_error(make_case("T6.1", "", "start = \"T3.3\"")), HasSubstr("invalid case.toml: run.start = T3.3"));
}

TEST(CaseFile, UnknownKeysAndTablesRefused) {
  EXPECT_THAT(case_error(make_case("T3.3", "k_X = \"1 J\"")),
              HasSubstr("invalid case.toml: model.k_X = 1 J: unknown key in [model]"));
  EXPECT_THAT(case_error(make_case("T3.3", "", "speed = 3")), HasSubstr("invalid case.toml: run.speed = 3: unknown key"));
  EXPECT_THAT(case_error(kFull3D + "[solver]\nx = 1\n"), HasSubstr("invalid case.toml: solver = (a table): unknown table"));
  EXPECT_THAT(case_error("scenario = \"rest\"\n" + kFull3D), HasSubstr("invalid case.toml: scenario = rest: keys belong"));
  EXPECT_THAT(case_error("[case]\nscenario = \"rest\"\npreset = \"T3.3\"\ncolour = \"red\"\n"),
              HasSubstr("invalid case.toml: case.colour = red: unknown key in [case]"));
}

TEST(CaseFile, WrongAndMissingUnitsRefused) {
  EXPECT_THAT(case_error(make_case("T3.3", "radius = \"3.3 N\"")), HasSubstr("invalid case.toml: model.radius = 3.3 N:"));
  EXPECT_THAT(case_error(make_case("T3.3", "radius = \"3.3\"")),
              HasSubstr("invalid case.toml: model.radius = 3.3: missing unit"));
  EXPECT_THAT(case_error(make_case("T3.3", "k_L = 2.1e-4")), HasSubstr("invalid case.toml: model.k_L = 0.00021: missing unit"));
  EXPECT_THAT(case_error(make_case("T3.3", "k_A = \"1.4e11 N/m^2\"")),
              HasSubstr("invalid case.toml: model.k_A = 1.4e11 N/m^2: the thesis prints"));
  EXPECT_THAT(case_error(make_case("T3.3", "", "perturbation = \"1 N\"")),
              HasSubstr("invalid case.toml: run.perturbation = 1 N:"));
}

TEST(CaseFile, NegativeAndNonFiniteCoefficientsRefused) {
  // -1e-3 N/m = -1000 pN/um.
  EXPECT_THAT(case_error(make_case("T3.3", "k_L = \"-1e-3 N/m\"")),
              HasSubstr("invalid case.toml: model.k_L = -0.001 N/m (-1000 pN/um): a finite coefficient >= 0"));
  EXPECT_THAT(case_error(make_case("T3.2", "k_a = \"-1 J\"")), HasSubstr("invalid case.toml: model.k_a = -1 J"));
  EXPECT_THAT(case_error(make_case("T3.3", "k_B = \"inf J/rad\"")),
              HasSubstr("invalid case.toml: model.k_B = inf J/rad: the number is not finite"));
  EXPECT_THAT(case_error(make_case("T3.3", "R_V = nan")), HasSubstr("invalid case.toml: model.R_V = nan"));
}

TEST(CaseFile, OutOfRangeModelValuesRefused) {
  EXPECT_THAT(case_error(make_case("T3.3", "R_V = 0")), HasSubstr("invalid case.toml: model.R_V = 0: a ratio in (0, 1]"));
  EXPECT_THAT(case_error(make_case("T3.3", "R_V = 1.2")), HasSubstr("invalid case.toml: model.R_V = 1.2:"));
  const std::string msg = case_error(make_case("T3.3", "n = 500"));
  EXPECT_THAT(msg, HasSubstr("invalid case.toml: model.n = 500:"));
  EXPECT_THAT(msg, HasSubstr("1922"));
  EXPECT_THAT(case_error(make_case("T3.3", "n = 482.0")), HasSubstr("model.n = 482: a TOML integer"));
  EXPECT_THAT(case_error(make_case("T3.2", "n = 2")), HasSubstr("invalid case.toml: model.n = 2:"));
  EXPECT_THAT(case_error(make_case("T3.3", "alpha0 = \"0 deg\"")), HasSubstr("invalid case.toml: model.alpha0 = 0 deg"));
  EXPECT_THAT(case_error(make_case("T3.3", "scaling = \"per_n\"")), HasSubstr("invalid case.toml: model.scaling = per_n"));
}

TEST(CaseFile, KeyOfOtherDimensionNamesPresetDimension) {
  EXPECT_THAT(case_error(make_case("T3.2", "k_V = \"7e-10 J\"")),
              HasSubstr("invalid case.toml: model.k_V = 7e-10 J: a key of 3D models, but preset T3.2 is 2D"));
  EXPECT_THAT(case_error(make_case("T3.3", "R_A = 0.5")),
              HasSubstr("invalid case.toml: model.R_A = 0.5: a key of 2D models, but preset T3.3 is 3D"));
  EXPECT_THAT(case_error(make_case("T4.1-3D", "k_b = \"1 J/rad\"")), HasSubstr("model.k_b = 1 J/rad: a key of 2D"));
  EXPECT_THAT(case_error(make_case("T3.3", "dim = 2")),
              HasSubstr("invalid case.toml: model.dim = 2: not settable: the dimension comes from the preset"));
}

TEST(CaseFile, UnknownPresetScenarioAndMinimizerRefused) {
  const std::string preset_msg = case_error("[case]\nscenario = \"rest\"\npreset = \"T9.9\"\n");
  EXPECT_THAT(preset_msg, HasSubstr("invalid case.toml: case.preset = T9.9: one of: "));
  EXPECT_THAT(preset_msg, HasSubstr("T7.1-3D"));
  EXPECT_THAT(case_error("[case]\nscenario = \"indent\"\npreset = \"T3.3\"\n"),
              HasSubstr("invalid case.toml: case.scenario = indent: one of: rest"));
  EXPECT_THAT(case_error(make_case("T3.3", "", "minimizer = \"simplex\"")),
              HasSubstr("invalid case.toml: run.minimizer = simplex: one of: fire, lbfgs, damped, newton"));
  EXPECT_THAT(case_error("[case]\npreset = \"T3.3\"\n"), HasSubstr("invalid case.toml: case.scenario = (missing)"));
  EXPECT_THAT(case_error("[case]\nscenario = \"rest\"\n"), HasSubstr("invalid case.toml: case.preset = (missing)"));
  EXPECT_THAT(case_error("[model]\nn = 482\n"), HasSubstr("invalid case.toml: case = (missing)"));
}

TEST(CaseFile, RunSettingsRangesAndTypesChecked) {
  EXPECT_THAT(case_error(make_case("T3.3", "", "refine = -1")), HasSubstr("invalid case.toml: run.refine = -1: an integer >= 0"));
  EXPECT_THAT(case_error(make_case("T3.3", "", "refine = 1.0")), HasSubstr("invalid case.toml: run.refine = 1: a TOML integer"));
  EXPECT_THAT(case_error(make_case("T3.3", "", "force_tolerance = 0")),
              HasSubstr("invalid case.toml: run.force_tolerance = 0: a finite number > 0"));
  EXPECT_THAT(case_error(make_case("T3.3", "", "force_tolerance = -1e-6")), HasSubstr("run.force_tolerance = -1e-06"));
  EXPECT_THAT(case_error(make_case("T3.3", "", "force_tolerance = inf")), HasSubstr("run.force_tolerance = inf"));
  EXPECT_THAT(case_error(make_case("T3.3", "", "max_iterations = 0")), HasSubstr("run.max_iterations = 0: an integer > 0"));
  EXPECT_THAT(case_error(make_case("T3.3", "", "seed = -1")), HasSubstr("run.seed = -1: an integer >= 0"));
  EXPECT_THAT(case_error(make_case("T3.3", "", "perturbation = \"-1 nm\"")), HasSubstr("run.perturbation = -1 nm: a length >= 0"));
  EXPECT_THAT(case_error(make_case("T3.3", "", "snapshot_every = -5")), HasSubstr("run.snapshot_every = -5"));
  EXPECT_THAT(case_error(make_case("T3.3", "", "minimizer = 3")), HasSubstr("run.minimizer = 3: a TOML string"));
  const CaseFile c = parse_case_toml(make_case("T3.3", "", "force_tolerance = 1\nsnapshot_every = 0\nrefine = 0"), "c.toml");
  EXPECT_DOUBLE_EQ(*c.run.force_tolerance, 1.0);  // a TOML integer is a number too
  EXPECT_EQ(c.run.snapshot_every, 0);
  EXPECT_EQ(c.run.refine, 0);
}

TEST(CaseFile, TomlSyntaxErrorNamesFile) {
  EXPECT_THAT(case_error("[case\n"), HasSubstr("invalid case.toml = TOML syntax at line 1"));
}

TEST(CaseFile, LoadCaseFileReadsFromDisk) {
  const std::filesystem::path dir = std::filesystem::path(testing::TempDir()) / "erythro_case_file_test";
  std::filesystem::create_directories(dir);
  const std::filesystem::path good = dir / "good.toml";
  {
    std::ofstream out(good);
    out << kFull3D;
  }
  const CaseFile c = load_case_file(good);
  EXPECT_EQ(c.preset, "T3.3");
  EXPECT_DOUBLE_EQ(c.model.coefficients.at("k_L"), 210.0);

  const std::filesystem::path bad = dir / "bad.toml";
  {
    std::ofstream out(bad);
    out << make_case("T3.3", "R_V = 1.2");
  }
  EXPECT_THAT(input_error_message([&] { load_case_file(bad); }),
              HasSubstr("invalid " + bad.string() + ": model.R_V = 1.2"));

  const std::filesystem::path missing = dir / "does_not_exist.toml";
  try {
    load_case_file(missing);
    ADD_FAILURE() << "no error for a missing file";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr(missing.string()));
  }
  std::filesystem::remove_all(dir);
}

// Nesting: toml++ builds nested tables recursively, so a key of 30 000 dotted parts or a header
// of 50 000 once overflowed the stack (exit 139). The limit is 32 levels, checked before parsing.
std::string dotted(int parts) {
  std::string key = "a";
  for (int i = 1; i < parts; ++i) key += ".a";
  return key;
}

TEST(CaseFile, DeeplyNestedKeysAndHeadersAreRefusedNotACrash) {
  const std::vector<std::string> texts = {
      fmt::format("{} = 1\n", dotted(30000)), fmt::format("[{}]\nx = 1\n", dotted(50000)),
      fmt::format("x = {}1{}\n", std::string(40, '['), std::string(40, ']')),
      fmt::format("[case]\nx = {{ {} = 1 }}\n", dotted(40))};
  for (const std::string& text : texts) {
    const std::string msg = input_error_message([&] { parse_case_toml(text, "deep.toml"); });
    EXPECT_THAT(msg, HasSubstr("at most 32 levels of nested tables")) << text.substr(0, 80);
    EXPECT_THAT(msg, HasSubstr("deep.toml")) << msg;
  }
}

TEST(CaseFile, NestingLimitIsExact) {
  // 32 levels (a 32-part key) reach the case reader, which refuses the unknown table by name;
  // 33 are refused by the depth check.
  EXPECT_THAT(input_error_message([&] { parse_case_toml(dotted(32) + " = 1\n", "n.toml"); }),
              HasSubstr("unknown table"));
  EXPECT_THAT(input_error_message([&] { parse_case_toml(dotted(33) + " = 1\n", "n.toml"); }),
              HasSubstr("nested 33 levels deep at line 1"));
}

TEST(CaseFile, NestingScanSkipsStringsCommentsAndMultiLineArrays) {
  // Dots and brackets in strings, comments and values are not nesting.
  std::string text = "# " + dotted(40) + " [[[[\n";
  text += "[case]\nscenario = \"rest\"\npreset = \"T3.3\"\n";
  text += "label = \"" + dotted(60) + " " + std::string(40, '[') + "\"\n";
  text += "note = '''\n" + dotted(60) + "\n'''\n";
  text += "list = [\n  \"" + dotted(40) + "\",\n  1.5,\n]\n";
  text += "[model]\nk_L = \"2.1e-4 N/m\" # " + dotted(50) + "\n";
  const std::string msg = input_error_message([&] { parse_case_toml(text, "ok.toml"); });
  EXPECT_THAT(msg, ::testing::Not(HasSubstr("levels of nested"))) << msg;
  EXPECT_THAT(msg, HasSubstr("label")) << msg;  // the case reader's own refusal of the first unknown key
}

}  // namespace
}  // namespace erythro
