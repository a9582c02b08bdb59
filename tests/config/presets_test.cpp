#include "erythro/config/presets.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/input_error.hpp"

namespace erythro {
namespace {

using test::input_error_message;
using ::testing::HasSubstr;

// One preset's values in internal units, converted by hand from the thesis tables
// (1 N/m = 1e6 pN/um, 1 J = 1e18 pN*um, 1 J/m^4 = 1e-6 pN/um^3).
struct Expected {
  const char* name;
  int dim;
  int n;
  double radius_um;
  double reduction;
  double k_stretch;
  double k_bend;
  double k_area;
  double k_volume;
};

const Expected kExpected[] = {
    // Table 3.2: k_l 5.5e5 N/m, k_b 3.3e-10 J/rad (erythro's reading), k_a 1.0e-5 J.
    {"T3.2", 2, 50, 3.0, 0.48, 5.5e11, 3.3e8, 1e13, 0.0},
    // Table 3.2 as printed: k_b 3.3e-5 J/rad.
    {"T3.2-printed", 2, 50, 3.0, 0.48, 5.5e11, 3.3e13, 1e13, 0.0},
    // Table 3.3: k_L 1.8e-3 N/m, k_B 1.8e-14 J/rad, k_A 1.8e12 J/m^4, k_V 1.0e-10 J.
    {"T3.3", 3, 482, 3.3, 0.6, 1800.0, 1.8e4, 1.8e6, 1e8},
    // Table 4.1 2D: k_l 1.2e2 N/m, k_b 1.6e-14 J/rad, k_a 2.3e-10 J.
    {"T4.1-2D", 2, 400, 3.0, 0.48, 1.2e8, 1.6e4, 2.3e8, 0.0},
    // Table 4.1 3D: k_L 2.1e-4 N/m, k_B 5.3e-15 J/rad, k_A 1.4e11 J/m^4, k_V 7.0e-10 J.
    {"T4.1-3D", 3, 1922, 3.3, 0.6, 210.0, 5300.0, 1.4e5, 7e8},
    // Table 6.1: k_L 2.5e-5 N/m, k_B 9.9e-18 J/rad, k_A 2.5e9 J/m^4, k_V 2.4e-13 J.
    {"T6.1", 3, 1922, 3.3, 0.6, 25.0, 9.9, 2500.0, 2.4e5},
    // Table 7.1 2D: k_l 3.0e1 N/m, k_b 4.0e-15 J/rad, k_a 2.3e-10 J.
    {"T7.1-2D", 2, 100, 3.0, 0.48, 3e7, 4000.0, 2.3e8, 0.0},
    // Table 7.1 3D: k_L 2.1e-3 N/m, k_B 5.3e-15 J/rad, k_A 1.4e13 J/m^4, k_V 7.0e-10 J.
    {"T7.1-3D", 3, 1922, 3.3, 0.6, 2100.0, 5300.0, 1.4e7, 7e8},
};

void expect_values(const Preset& p, const Expected& e) {
  SCOPED_TRACE(e.name);
  EXPECT_EQ(p.name, e.name);
  EXPECT_EQ(p.params.dim, e.dim);
  EXPECT_EQ(p.params.n, e.n);
  EXPECT_DOUBLE_EQ(p.params.radius_um, e.radius_um);
  EXPECT_DOUBLE_EQ(p.params.reduction, e.reduction);
  EXPECT_DOUBLE_EQ(p.params.k_stretch, e.k_stretch);
  EXPECT_DOUBLE_EQ(p.params.k_bend, e.k_bend);
  EXPECT_DOUBLE_EQ(p.params.k_area, e.k_area);
  EXPECT_DOUBLE_EQ(p.params.k_volume, e.k_volume);
  EXPECT_DOUBLE_EQ(p.params.alpha0_deg, 180.0);
  EXPECT_EQ(p.params.scaling, CoefficientScaling::None);
  EXPECT_FALSE(p.title.empty());
  EXPECT_THAT(p.provenance, HasSubstr("Table"));
}

// The presets of the field's model families follow the thesis's (issue 21), in document order,
// then erythro's own fitted sets (issue 18).
constexpr const char* kFamilyPresets[] = {"F2010", "L2002"};
constexpr const char* kErythroPresets[] = {"E-rest-3D", "E-stretch-3D", "E-indent-3D", "E-joint-3D"};

void expect_family_presets(const std::vector<Preset>& presets) {
  for (std::size_t i = 0; i < std::size(kFamilyPresets); ++i) {
    const Preset& p = presets[std::size(kExpected) + i];
    EXPECT_EQ(p.name, kFamilyPresets[i]);
    EXPECT_NE(p.params.family, ModelFamily::Cgpm) << p.name;
    EXPECT_EQ(p.params.k_stretch, 0.0) << p.name;  // no CGPM coefficients
    EXPECT_FALSE(p.provenance.empty()) << p.name;
    EXPECT_FALSE(p.fit) << p.name;
  }
  for (std::size_t i = 0; i < std::size(kErythroPresets); ++i) {
    const Preset& p = presets[std::size(kExpected) + std::size(kFamilyPresets) + i];
    EXPECT_EQ(p.name, kErythroPresets[i]);
    ASSERT_TRUE(p.fit) << p.name << ": a fitted set carries its fit's provenance";
    EXPECT_EQ(p.params.family, ModelFamily::Cgpm) << p.name;
    EXPECT_TRUE(p.params.moduli.mu && p.params.moduli.kappa && p.params.moduli.K_A && p.params.moduli.beta_V) << p.name << ": given as moduli";
  }
}

TEST(Presets, EveryBuiltinPresetHasItsTableValues) {
  const std::vector<Preset>& presets = builtin_presets();
  ASSERT_EQ(presets.size(), std::size(kExpected) + std::size(kFamilyPresets) + std::size(kErythroPresets));
  for (std::size_t i = 0; i < std::size(kExpected); ++i) expect_values(presets[i], kExpected[i]);  // document order
  expect_family_presets(presets);
  EXPECT_THAT(find_preset("T3.2").notes, HasSubstr("3.3e-10"));
}

TEST(Presets, DataFileOnDiskMatchesEmbeddedText) {
  std::ifstream in(std::string(ERYTHRO_DATA_DIR) + "/presets.toml");
  ASSERT_TRUE(in) << "cannot open data/presets.toml";
  std::ostringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), embedded_presets_toml());
  const std::vector<Preset> from_disk = parse_presets(text.str(), "data/presets.toml");
  ASSERT_EQ(from_disk.size(), std::size(kExpected) + std::size(kFamilyPresets) + std::size(kErythroPresets));
  for (std::size_t i = 0; i < std::size(kExpected); ++i) expect_values(from_disk[i], kExpected[i]);
  expect_family_presets(from_disk);
}

TEST(Presets, FindPresetByNameAndUnknownNameListsAll) {
  EXPECT_EQ(find_preset("T4.1-3D").params.n, 1922);
  EXPECT_EQ(&find_preset("T3.3"), &builtin_presets()[2]);  // parsed once, same object
  const std::string msg = input_error_message([] { find_preset("T9.9"); });
  EXPECT_THAT(msg, HasSubstr("invalid preset = T9.9: one of: "));
  for (const Expected& e : kExpected) EXPECT_THAT(msg, HasSubstr(e.name));
}

// A valid 3D preset "P" and a valid 2D preset "Q" to break one line at a time.
const std::string kValid3D = R"(["P"]
title = "test 3D"
provenance = "Table X"
notes = ""
dim = 3
n = 482
radius = "3.3 um"
R_V = 0.6
k_L = "1.8e-3 N/m"
k_B = "1.8e-14 J/rad"
k_A = "1.8e12 J/m^4"
k_V = "1.0e-10 J"
alpha0 = "180 deg"
)";

const std::string kValid2D = R"([Q]
title = "test 2D"
provenance = "Table Y"
notes = "n"
dim = 2
n = 50
radius = "3.0 um"
R_A = 0.48
k_l = "5.5e5 N/m"
k_b = "3.3e-10 J/rad"
k_a = "1.0e-5 J"
alpha0 = "180 deg"
)";

// text with the line "key = ..." replaced by `line` (removed when line is empty).
std::string with_line(const std::string& text, const std::string& key, const std::string& line) {
  std::istringstream in(text);
  std::string out, l;
  bool found = false;
  while (std::getline(in, l)) {
    if (l.rfind(key + " = ", 0) == 0) {
      found = true;
      if (!line.empty()) out += line + "\n";
    } else {
      out += l + "\n";
    }
  }
  EXPECT_TRUE(found) << key;
  return out;
}

std::string preset_error(const std::string& text) {
  return input_error_message([&] { parse_presets(text, "test.toml"); });
}

TEST(Presets, CustomTextParses) {
  const std::vector<Preset> presets = parse_presets(kValid3D + "\n" + kValid2D, "test.toml");
  ASSERT_EQ(presets.size(), 2u);
  EXPECT_EQ(presets[0].name, "P");
  EXPECT_DOUBLE_EQ(presets[0].params.k_area, 1.8e6);
  EXPECT_EQ(presets[1].name, "Q");
  EXPECT_EQ(presets[1].params.dim, 2);
  const std::vector<Preset> scaled = parse_presets(kValid3D + "scaling = \"multiply_by_n\"\n", "test.toml");
  EXPECT_EQ(scaled[0].params.scaling, CoefficientScaling::MultiplyByN);
  EXPECT_DOUBLE_EQ(scaled[0].params.local_factor(), 482.0);
}

// A fitted set: moduli in place of the coefficients (the coefficient of a term given by a modulus
// is not required) and its fit's provenance, every key read; the refusals name the key.
const std::string kFitted3D = R"(["F"]
title = "fitted"
provenance = "erythro calibrate x.toml"
notes = ""
dim = 3
n = 1922
radius = "3.3 um"
R_V = 0.62
mu = "779.42 uN/m"
K_A = "5.4e-3 N/m"
kappa = "2.5e-16 J"
beta_V = "1.12e6 Pa"
alpha0 = "180 deg"

["F".fit]
calibration = "calibrations/erythro/rest-3d.toml"
erythro_version = "0.1.0"
n = 1922
chi2_per_dof = 0.05
residuals = "r"
held_back = "h"
uncertainties = "u"
correlation = "c"
wall_s = 127
machine = "m"
)";

TEST(Presets, FittedSetWithModuliAndItsProvenanceParses) {
  const std::vector<Preset> p = parse_presets(kFitted3D, "test.toml");
  ASSERT_EQ(p.size(), 1u);
  ASSERT_TRUE(p[0].params.moduli.mu);
  EXPECT_NEAR(*p[0].params.moduli.mu, 779.42, 1e-9);          // pN/um
  EXPECT_NEAR(*p[0].params.moduli.kappa, 2.5e-16 * 1e18, 1e-9);  // pN*um
  EXPECT_NEAR(*p[0].params.moduli.K_A, 5.4e3, 1e-9);           // pN/um
  ASSERT_TRUE(p[0].fit);
  const PresetFit& f = *p[0].fit;
  EXPECT_EQ(f.calibration, "calibrations/erythro/rest-3d.toml");
  EXPECT_EQ(f.erythro_version, "0.1.0");
  EXPECT_EQ(f.n, 1922);
  EXPECT_DOUBLE_EQ(f.chi2_per_dof, 0.05);
  EXPECT_EQ(f.held_back, "h");
  EXPECT_DOUBLE_EQ(f.wall_s, 127);
  EXPECT_TRUE(f.checked_at.empty());  // optional
  // A thesis-style preset has no fit.
  EXPECT_FALSE(parse_presets(kValid3D, "test.toml")[0].fit);
}

TEST(Presets, FittedSetRefusals) {
  // A modulus beside its own term's coefficient.
  EXPECT_THAT(preset_error(with_line(kFitted3D, "mu", "mu = \"779.42 uN/m\"\nk_L = \"1.8e-3 N/m\"")), HasSubstr("k_L"));
  // A term given neither way.
  EXPECT_THAT(preset_error(with_line(kFitted3D, "kappa", "")), HasSubstr("k_B"));
  // The fit table: an unknown key, a missing key, a wrong type, a value out of range.
  EXPECT_THAT(preset_error(with_line(kFitted3D, "machine", "machine = \"m\"\nseed = 3")), HasSubstr("preset F: fit.seed"));
  EXPECT_THAT(preset_error(with_line(kFitted3D, "calibration", "")), HasSubstr("fit.calibration"));
  EXPECT_THAT(preset_error(with_line(kFitted3D, "chi2_per_dof", "chi2_per_dof = \"small\"")), HasSubstr("fit.chi2_per_dof"));
  EXPECT_THAT(preset_error(with_line(kFitted3D, "wall_s", "wall_s = -1")), HasSubstr("fit.wall_s"));
  std::string small_n = kFitted3D;
  small_n.replace(small_n.find("n = 1922\nchi2_per_dof"), 8, "n = 2");
  EXPECT_THAT(preset_error(small_n), HasSubstr("fit.n"));
}

// Each erythro set's moduli are the fitted values its calibration reported (the summary.json kept
// beside the study, docs/studies/fitted-sets/), to the 4 digits the preset writes; the fit's
// calibration file exists.
TEST(Presets, ErythroSetsAreTheirCalibrationsFittedValues) {
  const std::filesystem::path root = std::filesystem::path(ERYTHRO_DATA_DIR).parent_path();
  for (const char* name : kErythroPresets) {
    SCOPED_TRACE(name);
    const Preset& p = find_preset(name);
    ASSERT_TRUE(p.fit);
    EXPECT_TRUE(std::filesystem::exists(root / p.fit->calibration)) << p.fit->calibration;
    const std::filesystem::path summary =
        root / "docs/studies/fitted-sets" / (std::filesystem::path(p.fit->calibration).stem().string() + ".summary.json");
    std::ifstream in(summary);
    ASSERT_TRUE(in) << summary;
    const nlohmann::json j = nlohmann::json::parse(in);
    EXPECT_EQ(j.at("erythro_version").get<std::string>(), p.fit->erythro_version);
    int checked = 0;
    for (const nlohmann::json& c : j.at("coefficients")) {
      const std::string key = c.at("key");
      const double v = c.at("fitted");
      double preset_value = 0;  // in the calibration's unit
      if (key == "mu") preset_value = *p.params.moduli.mu * 1e-6;        // pN/um -> N/m
      else if (key == "K_A") preset_value = *p.params.moduli.K_A * 1e-6;  // pN/um -> N/m
      else if (key == "kappa") preset_value = *p.params.moduli.kappa * 1e-18;  // pN*um -> J
      else if (key == "R_V") preset_value = p.params.reduction;
      else ADD_FAILURE() << "a fitted key the test does not know: " << key;
      EXPECT_NEAR(preset_value, v, 5e-4 * std::abs(v)) << key;
      ++checked;
    }
    EXPECT_GT(checked, 0);
    EXPECT_NEAR(p.fit->chi2_per_dof, j.at("chi2_per_dof").get<double>(), 5e-3 * j.at("chi2_per_dof").get<double>() + 1e-4);
  }
}

// The start that gives the thesis's shape (issue 15): T4.1-3D from the sphere rests as a triaxial
// flat disc, T6.1 as a cup; both reach the thesis's biconcave discocyte from T3.3's.
TEST(Presets, BuiltinStartsAndExpectedShapes) {
  EXPECT_EQ(find_preset("T4.1-3D").start.label(), "preset:T3.3");
  EXPECT_EQ(find_preset("T6.1").start.label(), "preset:T3.3");
  EXPECT_EQ(find_preset("T3.3").start.label(), "sphere");
  EXPECT_EQ(find_preset("T3.2").start.label(), "sphere");
  for (const char* name : {"T3.3", "T4.1-3D", "T6.1"}) {
    ASSERT_TRUE(find_preset(name).expected_shape) << name;
    EXPECT_EQ(find_preset(name).expected_shape->text(), "biconcave oblate-axisymmetric") << name;
  }
  ASSERT_TRUE(find_preset("T3.2").expected_shape);
  EXPECT_EQ(find_preset("T3.2").expected_shape->text(), "biconcave oblate");
}

TEST(Presets, StartAndExpectedShapeParseAndDefault) {
  const std::vector<Preset> plain = parse_presets(kValid3D, "test.toml");
  EXPECT_EQ(plain[0].start.kind, StartSpec::Kind::Sphere);
  EXPECT_FALSE(plain[0].expected_shape);
  const std::string q_from_r = with_line(kValid2D, "title", "title = \"q\"\nstart = \"preset:R\"\nexpected_shape = \"biconcave oblate\"");
  const std::string r_2d = with_line(kValid2D, "title", "title = \"r\"");
  std::string r_named = r_2d;
  r_named.replace(0, 3, "[R]");
  const std::vector<Preset> two = parse_presets(q_from_r + "\n" + r_named, "test.toml");
  EXPECT_EQ(two[0].start.label(), "preset:R");
  ASSERT_TRUE(two[0].expected_shape);
  EXPECT_EQ(two[0].expected_shape->branch, "oblate");
}

TEST(Presets, BadStartRefusedAtLoad) {
  // An unknown start preset: the names are listed.
  const std::string unknown = preset_error(with_line(kValid3D, "title", "title = \"t\"\nstart = \"preset:T9\""));
  EXPECT_THAT(unknown, HasSubstr("invalid test.toml: preset P: start = preset:T9"));
  EXPECT_THAT(unknown, HasSubstr("NAME one of: P"));
  // A start of another dimension.
  const std::string other_dim =
      preset_error(with_line(kValid3D, "title", "title = \"t\"\nstart = \"preset:Q\"") + "\n" + kValid2D);
  EXPECT_THAT(other_dim, HasSubstr("preset P: start = preset:Q: a preset of the same dimension, radius and reduction"));
  // Itself, a file, text that is neither, a class of the other dimension.
  EXPECT_THAT(preset_error(with_line(kValid3D, "title", "title = \"t\"\nstart = \"preset:P\"")), HasSubstr("cannot start from itself"));
  EXPECT_THAT(preset_error(with_line(kValid3D, "title", "title = \"t\"\nstart = \"disc.vtp\"")), HasSubstr("cannot be a file"));
  EXPECT_THAT(preset_error(with_line(kValid3D, "title", "title = \"t\"\nstart = \"T3.3\"")), HasSubstr("preset P: start = T3.3"));
  EXPECT_THAT(preset_error(with_line(kValid3D, "title", "title = \"t\"\nexpected_shape = \"biconcave oblate\"")),
              HasSubstr("preset P: expected_shape = biconcave oblate"));
}

TEST(Presets, UnknownKeyRefused) {
  const std::string msg = preset_error(kValid3D + "k_X = \"1 J\"\n");
  EXPECT_THAT(msg, HasSubstr("invalid test.toml: preset P: k_X = 1 J: unknown key; allowed: "));
  EXPECT_THAT(msg, HasSubstr("k_V"));
}

TEST(Presets, KeyOfOtherDimensionRefused) {
  EXPECT_THAT(preset_error(kValid2D + "k_V = \"7e-10 J\"\n"),
              HasSubstr("invalid test.toml: preset Q: k_V = 7e-10 J: a key of 3D presets, but this preset has dim = 2"));
  EXPECT_THAT(preset_error(kValid3D + "R_A = 0.5\n"), HasSubstr("invalid test.toml: preset P: R_A = 0.5: a key of 2D"));
  // Symbols differ only in case between the dimensions: k_l is the 2D stretch coefficient.
  EXPECT_THAT(preset_error(kValid3D + "k_l = \"1 N/m\"\n"), HasSubstr("preset P: k_l = 1 N/m: a key of 2D"));
}

TEST(Presets, MissingKeyRefused) {
  EXPECT_THAT(preset_error(with_line(kValid3D, "k_B", "")),
              HasSubstr("invalid test.toml: preset P: k_B = (missing): a required key of a 3D preset"));
  EXPECT_THAT(preset_error(with_line(kValid2D, "title", "")), HasSubstr("preset Q: title = (missing)"));
  EXPECT_THAT(preset_error(with_line(kValid3D, "dim", "")), HasSubstr("preset P: dim = (missing)"));
}

TEST(Presets, WrongOrMissingUnitRefused) {
  EXPECT_THAT(preset_error(with_line(kValid3D, "k_L", "k_L = \"1.8e-3 N\"")),
              HasSubstr("invalid test.toml: preset P: k_L = 1.8e-3 N:"));
  EXPECT_THAT(preset_error(with_line(kValid3D, "k_L", "k_L = \"1.8e-3\"")),
              HasSubstr("invalid test.toml: preset P: k_L = 1.8e-3: missing unit"));
  EXPECT_THAT(preset_error(with_line(kValid3D, "radius", "radius = 3.3")),
              HasSubstr("invalid test.toml: preset P: radius = 3.3: missing unit"));
  EXPECT_THAT(preset_error(with_line(kValid3D, "k_A", "k_A = \"1.8e12 N/m^2\"")),
              HasSubstr("preset P: k_A = 1.8e12 N/m^2: the thesis prints k_A in N/m^2"));
}

TEST(Presets, WrongTomlTypeRefused) {
  EXPECT_THAT(preset_error(with_line(kValid3D, "n", "n = 482.0")), HasSubstr("preset P: n = 482: a TOML integer"));
  EXPECT_THAT(preset_error(with_line(kValid3D, "n", "n = \"482\"")), HasSubstr("preset P: n = 482: a TOML integer"));
  EXPECT_THAT(preset_error(with_line(kValid3D, "R_V", "R_V = \"0.6\"")), HasSubstr("preset P: R_V = 0.6: a TOML number"));
  EXPECT_THAT(preset_error(with_line(kValid3D, "title", "title = 5")), HasSubstr("preset P: title = 5: a TOML string"));
  EXPECT_THAT(preset_error(with_line(kValid3D, "dim", "dim = 4")), HasSubstr("preset P: dim = 4: 2 (ring) or 3"));
  EXPECT_THAT(preset_error("answer = 42\n" + kValid3D), HasSubstr("invalid test.toml: answer = 42: a preset table"));
}

TEST(Presets, OutOfRangeValuesRefused) {
  EXPECT_THAT(preset_error(with_line(kValid3D, "R_V", "R_V = 0")), HasSubstr("invalid test.toml: preset P: R_V = 0:"));
  EXPECT_THAT(preset_error(with_line(kValid3D, "R_V", "R_V = 1.2")),
              HasSubstr("invalid test.toml: preset P: R_V = 1.2:"));
  EXPECT_THAT(preset_error(with_line(kValid3D, "n", "n = 500")), HasSubstr("invalid test.toml: preset P: n = 500:"));
  EXPECT_THAT(preset_error(with_line(kValid3D, "k_A", "k_A = \"-1.8e12 J/m^4\"")),
              HasSubstr("invalid test.toml: preset P: k_A = -1.8e+12 J/m^4 (-1.8e+06 pN/um^3): a finite coefficient >= 0"));
  EXPECT_THAT(preset_error(with_line(kValid3D, "k_V", "k_V = \"nan J\"")),
              HasSubstr("invalid test.toml: preset P: k_V = nan J: the number is not finite"));
  EXPECT_THAT(preset_error(with_line(kValid2D, "alpha0", "alpha0 = \"400 deg\"")),
              HasSubstr("preset Q: alpha0 = 400 deg"));
  EXPECT_THAT(preset_error(kValid3D + "scaling = \"per_n\"\n"), HasSubstr("preset P: scaling = per_n: one of:"));
}

TEST(Presets, TomlSyntaxErrorNamesSourceAndLine) {
  EXPECT_THAT(preset_error("[P\ntitle = 1\n"), HasSubstr("invalid test.toml = TOML syntax at line 1"));
}

}  // namespace
}  // namespace erythro
