#include "erythro/config/coefficient_table.hpp"

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "support/input_error.hpp"
#include "erythro/analysis/physical_moduli.hpp"
#include "erythro/analysis/physical_moduli_json.hpp"
#include "erythro/config/case_file.hpp"
#include "erythro/config/presets.hpp"
#include "erythro/io/run_json.hpp"

namespace erythro {
namespace {

using test::input_error_message;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

// What each coefficient is, written out here independently of the table (thesis Tables 3.1-3.3,
// core/units.hpp): a value in some accepted unit, the internal value it is (by hand), the field it
// goes to, its SI value and JSON keys, whether --scaling multiplies it, and the validation message
// of an internal value of -2.
struct Expected {
  const char* key;
  int dim;
  const char* text;          // --set / [model] value
  double internal;           // text in internal units, by hand
  double ModelParameters::*field;
  const char* json_key;      // summary.json "model"
  const char* moduli_key;    // `erythro moduli` "per_interaction"
  double si;                 // text in the SI unit of the JSON key
  bool local;                // multiplied by local_factor()
  const char* minus_two;     // "invalid <key> = <-2 internal in SI> (<-2 internal>): ..."
};

const Expected kExpected[] = {
    {"k_l", 2, "30 mN/m", 3e4, &ModelParameters::k_stretch, "k_l_N_per_m", "k_l_N_per_m", 0.03, true,
     "invalid k_l = -2e-06 N/m (-2 pN/um): a finite coefficient >= 0 (in N/m or pN/um)"},
    {"k_b", 2, "4e-15 J/rad", 4000.0, &ModelParameters::k_bend, "k_b_J_per_rad", "k_b_J", 4e-15, true,
     "invalid k_b = -2e-18 J/rad (-2 pN*um/rad): a finite coefficient >= 0 (in J/rad or pN*um/rad)"},
    {"k_a", 2, "2.3e-10 J", 2.3e8, &ModelParameters::k_area, "k_a_J", "k_a_J", 2.3e-10, false,
     "invalid k_a = -2e-18 J (-2 pN*um): a finite coefficient >= 0 (in J or pN*um)"},
    {"k_L", 3, "0.21 pN/nm", 210.0, &ModelParameters::k_stretch, "k_L_N_per_m", "k_L_N_per_m", 2.1e-4, true,
     "invalid k_L = -2e-06 N/m (-2 pN/um): a finite coefficient >= 0 (in N/m or pN/um)"},
    {"k_B", 3, "5300 pN*um", 5300.0, &ModelParameters::k_bend, "k_B_J_per_rad", "k_B_J", 5.3e-15, true,
     "invalid k_B = -2e-18 J/rad (-2 pN*um/rad): a finite coefficient >= 0 (in J/rad or pN*um/rad)"},
    {"k_A", 3, "1.4e11 J/m^4", 1.4e5, &ModelParameters::k_area, "k_A_J_per_m4", "k_A_J_per_m4", 1.4e11, true,
     "invalid k_A = -2e+06 J/m^4 (-2 pN/um^3): a finite coefficient >= 0 (in J/m^4 or pN/um^3)"},
    {"k_V", 3, "7e-10 J", 7e8, &ModelParameters::k_volume, "k_V_J", "k_V_J", 7e-10, false,
     "invalid k_V = -2e-18 J (-2 pN*um): a finite coefficient >= 0 (in J or pN*um)"},
};

// The presets read literally (per interaction at any N): what the coefficient table's scaling and
// JSON rows are about. Moduli mode has its own tests (tests/energy/interaction_coefficients_test.cpp).
ModelParameters preset_of(int dim) {
  ModelParameters p = find_preset(dim == 2 ? "T4.1-2D" : "T4.1-3D").params;
  p.mode = CoefficientMode::Literal;
  return p;
}

std::vector<const Expected*> expected_rows(int dim) {
  std::vector<const Expected*> out;
  for (const Expected& e : kExpected)
    if (e.dim == dim) out.push_back(&e);
  return out;
}

TEST(CoefficientTable, KeysPerDimensionAreTheDocumentedLists) {
  EXPECT_THAT(coefficient_keys(2), ElementsAre("k_l", "k_b", "k_a"));
  EXPECT_THAT(coefficient_keys(3), ElementsAre("k_L", "k_B", "k_A", "k_V"));
  EXPECT_TRUE(coefficient_keys(4).empty());
  // --scale: the coefficients, then the moduli that scale one term (not K or nu).
  EXPECT_THAT(stiffness_keys(2), ElementsAre("k_l", "k_b", "k_a", "K_l", "B", "beta_A"));
  EXPECT_THAT(stiffness_keys(3), ElementsAre("k_L", "k_B", "k_A", "k_V", "mu", "K_A", "kappa", "beta_V"));
  // Every row is one this test knows (a new row needs its expected values here).
  ASSERT_EQ(coefficient_table().size(), std::size(kExpected));
  // The [model] keys with the coefficients in place, as the error of an unknown --set key lists them.
  ModelOverrides o;
  EXPECT_THAT(input_error_message([&] { parse_model_setting("k_X=1", 2, o); }),
              HasSubstr("allowed: n, radius, R_A, k_l, k_b, k_a, K_l, B, beta_A, alpha0, scaling, coefficients"));
  EXPECT_THAT(input_error_message([&] { parse_model_setting("k_X=1", 3, o); }),
              HasSubstr("allowed: n, radius, R_V, k_L, k_B, k_A, k_V, mu, K, K_A, nu, kappa, beta_V, alpha0, scaling, coefficients"));
}

TEST(CoefficientTable, RowsMatchTheDocumentedUnitsStorageAndScaling) {
  for (const Expected& e : kExpected) {
    SCOPED_TRACE(e.key);
    const CoefficientRow* row = find_coefficient(e.key);
    ASSERT_NE(row, nullptr);
    EXPECT_EQ(row->dim, e.dim);
    EXPECT_EQ(row->member, e.field);
    EXPECT_EQ(row->local, e.local);
    EXPECT_EQ(row->json_key, e.json_key);
    EXPECT_EQ(row->moduli_json_key, e.moduli_key);
    EXPECT_EQ(find_coefficient(e.key, e.dim), row);
    EXPECT_EQ(find_coefficient(e.key, e.dim == 2 ? 3 : 2), nullptr);
    // The units agree with the quantity parser: the internal unit is the kind's, and one SI unit
    // parses to internal_per_si internal units.
    EXPECT_EQ(row->internal_unit, internal_unit(row->kind));
    EXPECT_DOUBLE_EQ(parse_quantity("1 " + std::string(row->si_unit), row->kind, e.key), row->internal_per_si);
  }
  EXPECT_EQ(find_coefficient("k_X"), nullptr);
  EXPECT_EQ(find_coefficient("n"), nullptr);
}

// --set KEY=VALUE -> ModelParameters -> summary.json "model" and `erythro moduli`
// "per_interaction", in SI.
TEST(CoefficientTable, EveryRowRoundTripsFromItsUnitToJsonInSi) {
  for (const Expected& e : kExpected) {
    SCOPED_TRACE(e.key);
    ModelOverrides o;
    parse_model_setting(std::string(e.key) + "=" + e.text, e.dim, o);
    ASSERT_EQ(o.coefficients.size(), 1u);
    EXPECT_DOUBLE_EQ(o.coefficients.at(e.key), e.internal);
    const ModelParameters p = apply_overrides(preset_of(e.dim), o);
    EXPECT_DOUBLE_EQ(p.*e.field, e.internal);
    const nlohmann::ordered_json j = model_parameters_json(p);
    ASSERT_TRUE(j.contains(e.json_key));
    EXPECT_DOUBLE_EQ(j[e.json_key].get<double>(), e.si);
    ASSERT_EQ(p.scaling, CoefficientScaling::None);
    const nlohmann::ordered_json mj = physical_moduli_json(physical_moduli(p));
    EXPECT_DOUBLE_EQ(mj["per_interaction"][e.moduli_key].get<double>(), e.si);

    // The same value from a case file's [model] table.
    const std::string preset = e.dim == 2 ? "T4.1-2D" : "T4.1-3D";
    const CaseFile c = parse_case_toml("[case]\nscenario = \"rest\"\npreset = \"" + preset + "\"\n[model]\n" + e.key +
                                           " = \"" + e.text + "\"\n",
                                       "case.toml");
    EXPECT_DOUBLE_EQ(c.model.coefficients.at(e.key), e.internal);
  }
}

TEST(CoefficientTable, JsonHasTheCoefficientsInDocumentedOrderAndNoOthers) {
  for (int dim : {2, 3}) {
    const nlohmann::ordered_json j = model_parameters_json(preset_of(dim));
    std::vector<std::string> keys;
    for (const auto& [k, v] : j.items()) keys.push_back(k);
    if (dim == 2)
      EXPECT_THAT(keys, ElementsAre("radius_um", "R_A", "k_l_N_per_m", "k_b_J_per_rad", "k_a_J", "alpha0_deg", "scaling",
                                    "local_factor", "coefficients", "table_n", "table_radius_um"));
    else
      EXPECT_THAT(keys, ElementsAre("radius_um", "R_V", "k_L_N_per_m", "k_B_J_per_rad", "k_A_J_per_m4", "k_V_J",
                                    "alpha0_deg", "scaling", "local_factor", "coefficients", "table_n", "table_radius_um"));
    const nlohmann::ordered_json moduli = physical_moduli_json(physical_moduli(preset_of(dim)));
    std::vector<std::string> per;
    for (const auto& [k, v] : moduli["per_interaction"].items()) per.push_back(k);
    if (dim == 2)
      EXPECT_THAT(per, ElementsAre("k_l_N_per_m", "k_b_J", "k_a_J"));
    else
      EXPECT_THAT(per, ElementsAre("k_L_N_per_m", "k_B_J", "k_A_J_per_m4", "k_V_J"));
  }
}

TEST(CoefficientTable, ScalingMultipliesExactlyTheLocalRows) {
  for (int dim : {2, 3}) {
    for (CoefficientScaling s : {CoefficientScaling::MultiplyByN, CoefficientScaling::DivideByN}) {
      ModelParameters p = preset_of(dim);
      p.scaling = s;
      const double factor = s == CoefficientScaling::MultiplyByN ? p.n : 1.0 / p.n;
      const ModelParameters k = per_interaction_coefficients(p);
      EXPECT_EQ(k.scaling, CoefficientScaling::None);
      const PhysicalModuli m = physical_moduli(p);
      const nlohmann::ordered_json mj = physical_moduli_json(m);
      for (const Expected* e : expected_rows(dim)) {
        SCOPED_TRACE(std::string(e->key) + (s == CoefficientScaling::MultiplyByN ? " *N" : " /N"));
        ASSERT_GT(p.*e->field, 0.0);
        const double want = e->local ? factor * (p.*e->field) : p.*e->field;
        EXPECT_DOUBLE_EQ(k.*e->field, want);
        EXPECT_DOUBLE_EQ(m.per_interaction.*e->field, want);
        const double want_si = want * (e->si / e->internal);
        EXPECT_NEAR(mj["per_interaction"][e->moduli_key].get<double>(), want_si, 1e-12 * want_si);
      }
      // Scaling is idempotent once applied.
      EXPECT_EQ(per_interaction_coefficients(k).k_stretch, k.k_stretch);
    }
  }
}

TEST(CoefficientTable, ValidationRefusesNegativeAndNanNamingTheKey) {
  for (const Expected& e : kExpected) {
    SCOPED_TRACE(e.key);
    ModelParameters p = preset_of(e.dim);
    p.validate();
    p.*e.field = -2.0;
    EXPECT_EQ(input_error_message([&] { p.validate(); }), e.minus_two);
    EXPECT_EQ(test::input_error_field([&] { p.validate(); }), e.key);
    p.*e.field = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THAT(input_error_message([&] { p.validate(); }), HasSubstr(std::string("invalid ") + e.key + " = nan "));
    p.*e.field = std::numeric_limits<double>::infinity();
    EXPECT_THAT(input_error_message([&] { p.validate(); }), HasSubstr(std::string("invalid ") + e.key + " = inf "));
    p.*e.field = 0.0;  // zero switches a term off and is allowed
    EXPECT_NO_THROW(p.validate());
  }
  // k_V is not a 2D coefficient: a 2D model does not check it.
  ModelParameters p2 = preset_of(2);
  p2.k_volume = -1.0;
  EXPECT_NO_THROW(p2.validate());
}

TEST(CoefficientTable, ScaleMultipliesOnlyTheNamedCoefficient) {
  for (const Expected& e : kExpected) {
    SCOPED_TRACE(e.key);
    const ModelParameters before = preset_of(e.dim);
    ModelParameters p = before;
    scale_coefficient(p, std::string(e.key) + "=2.5");
    for (const Expected* other : expected_rows(e.dim))
      EXPECT_DOUBLE_EQ(p.*other->field, other->field == e.field ? 2.5 * (before.*other->field) : before.*other->field)
          << other->key;
    ModelParameters q = preset_of(e.dim == 2 ? 3 : 2);
    EXPECT_THAT(input_error_message([&] { scale_coefficient(q, std::string(e.key) + "=2"); }),
                HasSubstr(std::string("invalid --scale ") + e.key + " = 2: a " + (e.dim == 2 ? "3" : "2") +
                          "D stiffness key: "));
  }
}

TEST(CoefficientTable, OverridesOfTheOtherDimensionRefused) {
  ModelOverrides o;
  o.coefficients["k_V"] = 1.0;
  EXPECT_THAT(input_error_message([&] { apply_overrides(preset_of(2), o); }),
              HasSubstr("invalid k_V = 1: a 2D coefficient key: k_l, k_b, k_a"));
  ModelOverrides set;
  EXPECT_THAT(input_error_message([&] { parse_model_setting("k_V=7e-10 J", 2, set); }),
              HasSubstr("invalid --set k_V = 7e-10 J: a key of 3D models; this model is 2D"));
  EXPECT_TRUE(set.coefficients.empty());
}

}  // namespace
}  // namespace erythro
