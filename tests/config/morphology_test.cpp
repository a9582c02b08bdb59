#include "erythro/config/morphology.hpp"

#include <gtest/gtest.h>

#include "support/input_error.hpp"

#include "erythro/config/case_file.hpp"
#include "erythro/config/presets.hpp"
#include "erythro/core/error.hpp"

namespace erythro {
namespace {


// Thesis Table 7.2, p. 129.
TEST(Morphology, StagesCarryTable72) {
  const MorphologyStage e1 = find_stage("echinocyte-I", 3), e2 = find_stage("echinocyte-II", 2), e3 = find_stage("echinocyte-III", 3);
  EXPECT_EQ(e1.morphology.spicules.count, 12);
  EXPECT_DOUBLE_EQ(e1.morphology.spicules.tip_radius_um, 0.55);
  EXPECT_DOUBLE_EQ(e1.morphology.spicules.perimeter_um, 1.42);
  EXPECT_EQ(find_stage("echinocyte-I", 2).morphology.spicules.count, 8);
  EXPECT_EQ(e2.morphology.spicules.count, 12);
  EXPECT_DOUBLE_EQ(e2.morphology.spicules.tip_radius_um, 0.25);
  EXPECT_DOUBLE_EQ(e2.morphology.spicules.perimeter_um, 0.87);
  EXPECT_EQ(find_stage("echinocyte-II", 3).morphology.spicules.count, 17);
  EXPECT_EQ(e3.morphology.spicules.count, 30);
  EXPECT_EQ(find_stage("echinocyte-III", 2).morphology.spicules.count, 8);
  EXPECT_DOUBLE_EQ(e3.morphology.spicules.tip_radius_um, 0.16);
  EXPECT_DOUBLE_EQ(e3.morphology.spicules.perimeter_um, 0.75);
  EXPECT_FALSE(find_stage("discocyte", 3).morphology.any());
  for (const char* s : {"stomatocyte-I", "stomatocyte-II", "stomatocyte-III"})
    for (int dim : {2, 3}) {
      const SpiculeSpec sp = find_stage(s, dim).morphology.spicules;
      EXPECT_EQ(sp.count, 1) << s;  // one invagination
      EXPECT_LT(sp.tip_radius_um, 0.0) << s;  // concave
    }
  EXPECT_EQ(erythro::test::input_error_field([] { find_stage("echinocyte-IV", 3); }), "stage");
}

TEST(Morphology, ValidateNamesTheField) {
  auto check = [](Morphology m, int dim) { return erythro::test::input_error_field([&] { m.validate(dim); }); };
  Morphology m;
  m.spicules = {-1, 0.5, 1, 0};
  EXPECT_EQ(check(m, 3), "N_spic");
  m.spicules = {4, 0, 1, 0};
  EXPECT_EQ(check(m, 3), "r_spic");
  m.spicules = {4, 0.5, 0, 0};
  EXPECT_EQ(check(m, 3), "L_spic");
  m.spicules = {4, 0.5, 0, 2};
  EXPECT_EQ(check(m, 3), "(no InputError thrown)");
  EXPECT_EQ(check(m, 2), "L_spic");
  m.spicules = {};
  m.leaflet = {8, 0.05, 1e20, 0.43, 1.2};
  EXPECT_EQ(check(m, 2), "(no InputError thrown)");
  EXPECT_EQ(check(m, 3), "N_sec");
  m.leaflet.offset_um = 0;
  EXPECT_EQ(check(m, 2), "d0");
  m.leaflet = {};
  m.area_difference = {1e5, 1.1};
  EXPECT_EQ(check(m, 3), "(no InputError thrown)");
  EXPECT_EQ(check(m, 2), "k_r");
  m.area_difference = {1e5, -1};
  EXPECT_EQ(check(m, 3), "da0");
}

TEST(Morphology, CaseFileTableAndCommandLineSettings) {
  const CaseFile c = parse_case_toml(
      "[case]\nscenario = \"shape\"\npreset = \"T7.1-3D\"\n[morphology]\nstage = \"echinocyte-II\"\nN_spic = 10\n"
      "r_spic = \"300 nm\"\nk_r = \"1e-19 J\"\nda0 = 1.2\n",
      "c.toml");
  const ModelParameters p = apply_morphology(find_preset("T7.1-3D").params, c.morphology);
  EXPECT_EQ(p.morphology.spicules.count, 10);
  EXPECT_NEAR(p.morphology.spicules.tip_radius_um, 0.3, 1e-12);
  EXPECT_DOUBLE_EQ(p.morphology.spicules.perimeter_um, 0.87);  // from the stage
  EXPECT_NEAR(p.morphology.area_difference.stiffness, 0.1, 1e-12);  // 1e-19 J = 0.1 pN um
  EXPECT_EQ(p.morphology.stage, "echinocyte-II (modified)");
  MorphologySettings s;
  parse_morphology_setting("stage=stomatocyte-II", s);
  EXPECT_LT(apply_morphology(find_preset("T7.1-3D").params, s).morphology.spicules.tip_radius_um, 0.0);
  parse_morphology_setting("L_i=1.2um", s);
  EXPECT_NEAR(*s.l_i_um, 1.2, 1e-12);
  EXPECT_EQ(erythro::test::input_error_field([&] { parse_morphology_setting("N_spoc=3", s); }), "--morphology N_spoc");
  EXPECT_EQ(erythro::test::input_error_field([&] { parse_morphology_setting("r_spic=0.3", s); }), "--morphology r_spic");  // no unit
  EXPECT_EQ(erythro::test::input_error_field([] {
              parse_case_toml("[case]\nscenario = \"shape\"\npreset = \"T7.1-3D\"\n[morphology]\nN_sec = 8\n", "c.toml");
            }),
            "c.toml: morphology.N_sec");  // 2D only
  EXPECT_EQ(erythro::test::input_error_field([] {
              parse_case_toml("[case]\nscenario = \"shape\"\npreset = \"T7.1-2D\"\n[morphology]\nspikes = 8\n", "c.toml");
            }),
            "c.toml: morphology.spikes");
}

}  // namespace
}  // namespace erythro
