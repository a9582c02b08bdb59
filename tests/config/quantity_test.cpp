#include "erythro/config/quantity.hpp"

#include <numbers>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "support/input_error.hpp"

namespace erythro {
namespace {

using test::input_error_message;
using ::testing::HasSubstr;

double q(const char* text, QuantityKind kind) { return parse_quantity(text, kind, "field"); }

TEST(Quantity, ThesisStretchStiffnessInPiconewtonPerMicrometre) {
  // 2.1e-4 N/m = 2.1e-4 * 1e12 pN / 1e6 um = 210 pN/um.
  EXPECT_DOUBLE_EQ(q("2.1e-4 N/m", QuantityKind::StretchStiffness), 210.0);
  EXPECT_DOUBLE_EQ(q("1.8e-3N/m", QuantityKind::StretchStiffness), 1800.0);
  EXPECT_DOUBLE_EQ(q("0.5 mN/m", QuantityKind::StretchStiffness), 500.0);
  EXPECT_DOUBLE_EQ(q("3 uN/m", QuantityKind::StretchStiffness), 3.0);
  EXPECT_DOUBLE_EQ(q("7 pN/um", QuantityKind::StretchStiffness), 7.0);
  EXPECT_DOUBLE_EQ(q("2 pN/nm", QuantityKind::StretchStiffness), 2000.0);
  EXPECT_DOUBLE_EQ(q("-1e-3 N/m", QuantityKind::StretchStiffness), -1000.0);  // sign kept; ranges are validate()'s
}

TEST(Quantity, AreaStiffnessFromJoulePerMetreToTheFourth) {
  // 1 J/m^4 = 1e18 pN*um / 1e24 um^4 = 1e-6 pN/um^3.
  EXPECT_DOUBLE_EQ(q("1.8e12 J/m^4", QuantityKind::AreaStiffness), 1.8e6);
  EXPECT_DOUBLE_EQ(q("1.4e11 J/m^4", QuantityKind::AreaStiffness), 1.4e5);
  EXPECT_DOUBLE_EQ(q("1.4e11 N/m^3", QuantityKind::AreaStiffness), 1.4e5);
  EXPECT_DOUBLE_EQ(q("3 pN/um^3", QuantityKind::AreaStiffness), 3.0);
}

TEST(Quantity, EnergiesAndBendingCoefficients) {
  EXPECT_DOUBLE_EQ(q("1e-10 J", QuantityKind::Energy), 1e8);
  EXPECT_DOUBLE_EQ(q("7.0e-10 J", QuantityKind::Energy), 7e8);
  EXPECT_DOUBLE_EQ(q("12 pN*um", QuantityKind::Energy), 12.0);
  EXPECT_DOUBLE_EQ(q("12 pN um", QuantityKind::Energy), 12.0);
  EXPECT_DOUBLE_EQ(q("12 pN.um", QuantityKind::Energy), 12.0);
  // kBT at 310 K: 1.380649e-23 J/K * 310 K = 4.2800119e-21 J = 4.2800119e-3 pN*um.
  EXPECT_NEAR(q("1 kBT", QuantityKind::Energy), 4.2800119e-3, 1e-12);
  EXPECT_DOUBLE_EQ(q("5.3e-15 J/rad", QuantityKind::BendingStiffness), 5300.0);
  EXPECT_DOUBLE_EQ(q("5.3e-15 J", QuantityKind::BendingStiffness), 5300.0);
  EXPECT_DOUBLE_EQ(q("5300 pN*um/rad", QuantityKind::BendingStiffness), 5300.0);
  EXPECT_DOUBLE_EQ(q("5300 pN um", QuantityKind::BendingStiffness), 5300.0);
}

TEST(Quantity, LengthsForcesAnglesTimes) {
  EXPECT_DOUBLE_EQ(q("10nm", QuantityKind::Length), 0.01);
  EXPECT_DOUBLE_EQ(q("5um", QuantityKind::Length), 5.0);
  EXPECT_DOUBLE_EQ(q("3.3 \xC2\xB5m", QuantityKind::Length), 3.3);  // micro sign
  EXPECT_DOUBLE_EQ(q("3.3 \xCE\xBCm", QuantityKind::Length), 3.3);  // Greek mu
  EXPECT_DOUBLE_EQ(q("  2 mm ", QuantityKind::Length), 2000.0);
  EXPECT_DOUBLE_EQ(q("1e-6 m", QuantityKind::Length), 1.0);
  EXPECT_DOUBLE_EQ(q("2 nN", QuantityKind::Force), 2000.0);
  EXPECT_DOUBLE_EQ(q("1e-12 N", QuantityKind::Force), 1.0);
  EXPECT_DOUBLE_EQ(q("4 pN", QuantityKind::Force), 4.0);
  EXPECT_DOUBLE_EQ(q("180 deg", QuantityKind::Angle), 180.0);
  EXPECT_NEAR(q("1.5707963267948966 rad", QuantityKind::Angle), 90.0, 1e-12);
  EXPECT_DOUBLE_EQ(q("5 ms", QuantityKind::Time), 0.005);
  EXPECT_DOUBLE_EQ(q("2 us", QuantityKind::Time), 2e-6);
  EXPECT_DOUBLE_EQ(q("3 s", QuantityKind::Time), 3.0);
  EXPECT_DOUBLE_EQ(q("0.6", QuantityKind::Dimensionless), 0.6);
  EXPECT_DOUBLE_EQ(q("+2", QuantityKind::Dimensionless), 2.0);
}

TEST(Quantity, BareNumberForDimensionedKindIsMissingUnit) {
  EXPECT_EQ(input_error_message([] { parse_quantity("5", QuantityKind::Length, "radius"); }),
            "invalid radius = 5: missing unit; allowed: m, mm, um, nm");
  EXPECT_THAT(input_error_message([] { parse_quantity("2.1e-4", QuantityKind::StretchStiffness, "k_L"); }),
              HasSubstr("invalid k_L = 2.1e-4: missing unit; allowed: N/m, mN/m, uN/m, pN/um, pN/nm"));
}

TEST(Quantity, PrintedNewtonPerSquareMetreForAreaStiffnessIsExplained) {
  const std::string msg =
      input_error_message([] { parse_quantity("1.4e11 N/m^2", QuantityKind::AreaStiffness, "k_A"); });
  EXPECT_THAT(msg, HasSubstr("invalid k_A = 1.4e11 N/m^2"));
  EXPECT_THAT(msg, HasSubstr("thesis prints k_A in N/m^2"));
  EXPECT_THAT(msg, HasSubstr("E_A = k_A/2 (A - A0)^2"));
  EXPECT_THAT(msg, HasSubstr("J/m^4"));
}

TEST(Quantity, WrongOrUnknownUnitRefused) {
  EXPECT_THAT(input_error_message([] { parse_quantity("5 N/m", QuantityKind::Length, "radius"); }),
              HasSubstr("invalid radius = 5 N/m: 'N/m' is a unit of stretch stiffness"));
  EXPECT_THAT(input_error_message([] { parse_quantity("1.8e-3 N", QuantityKind::StretchStiffness, "k_L"); }),
              HasSubstr("invalid k_L = 1.8e-3 N:"));
  EXPECT_THAT(input_error_message([] { parse_quantity("3 furlongs", QuantityKind::Length, "r"); }),
              HasSubstr("unknown unit 'furlongs'"));
  EXPECT_THAT(input_error_message([] { parse_quantity("1 J/m^4", QuantityKind::Energy, "k_V"); }),
              HasSubstr("allowed: J, pN*um, kBT"));
  EXPECT_THAT(input_error_message([] { parse_quantity("0.6 um", QuantityKind::Dimensionless, "R_V"); }),
              HasSubstr("invalid R_V = 0.6 um: expected a bare number"));
}

TEST(Quantity, NotANumberOrNotFiniteRefused) {
  EXPECT_THAT(input_error_message([] { parse_quantity("nan um", QuantityKind::Length, "radius"); }),
              HasSubstr("invalid radius = nan um: the number is not finite"));
  EXPECT_THAT(input_error_message([] { parse_quantity("inf N/m", QuantityKind::StretchStiffness, "k_L"); }),
              HasSubstr("invalid k_L = inf N/m: the number is not finite"));
  EXPECT_THAT(input_error_message([] { parse_quantity("-inf", QuantityKind::Dimensionless, "R_V"); }),
              HasSubstr("not finite"));
  EXPECT_THAT(input_error_message([] { parse_quantity("1e400 um", QuantityKind::Length, "radius"); }),
              HasSubstr("invalid radius = 1e400 um: the number is out of range"));
  EXPECT_THAT(input_error_message([] { parse_quantity("um", QuantityKind::Length, "radius"); }),
              HasSubstr("invalid radius = um: not a number"));
  EXPECT_THAT(input_error_message([] { parse_quantity("", QuantityKind::Length, "radius"); }),
              HasSubstr("invalid radius = : not a number"));
}

TEST(Quantity, FieldNameUsedExactlyAsGiven) {
  EXPECT_THAT(input_error_message([] { parse_quantity("5", QuantityKind::Length, "case.toml: model.radius"); }),
              HasSubstr("invalid case.toml: model.radius = 5:"));
}

TEST(Quantity, AllowedAndInternalUnits) {
  EXPECT_EQ(allowed_units(QuantityKind::StretchStiffness), "N/m, mN/m, uN/m, pN/um, pN/nm");
  EXPECT_EQ(allowed_units(QuantityKind::AreaStiffness), "J/m^4, N/m^3, pN/um^3");
  EXPECT_EQ(internal_unit(QuantityKind::Length), "um");
  EXPECT_EQ(internal_unit(QuantityKind::Energy), "pN*um");
  EXPECT_EQ(internal_unit(QuantityKind::AreaStiffness), "pN/um^3");
  EXPECT_EQ(internal_unit(QuantityKind::Angle), "deg");
}

}  // namespace
}  // namespace erythro

namespace erythro {
namespace {

// Column names carry their units (CSV files, a user's measured curve): read from the name.
TEST(Quantity, ColumnUnitsFromTheirNames) {
  EXPECT_EQ(column_unit("depth_nm"), "nm");
  EXPECT_EQ(column_unit("resultant_force_nN"), "nN");
  EXPECT_EQ(column_unit("force (pN)"), "pN");
  EXPECT_EQ(column_unit("depth [µm]"), "um");
  EXPECT_EQ(column_unit("k_L_N_per_m"), "N/m");
  EXPECT_EQ(column_unit("E_kPa"), "kPa");
  EXPECT_EQ(column_unit("reduced_volume"), "");  // no unit: "volume" is none
  EXPECT_EQ(column_unit("iterations"), "");
  EXPECT_EQ(column_unit("force (pounds)"), "");
}

TEST(Quantity, ColumnConversionBetweenUnitsOfOneKind) {
  EXPECT_DOUBLE_EQ(column_conversion("force_pN", "resultant_force_nN", "f"), 1e-3);
  EXPECT_DOUBLE_EQ(column_conversion("depth (um)", "depth_nm", "f"), 1e3);
  EXPECT_DOUBLE_EQ(column_conversion("k_N_per_m", "k_pN_per_um", "f"), 1e6);  // 1 N/m = 1e12 pN / 1e6 um
  EXPECT_DOUBLE_EQ(column_conversion("energy_J", "energy_pN*um", "f"), 1e18);
  EXPECT_DOUBLE_EQ(column_conversion("reduced_volume", "v", "f"), 1.0);
  const std::string kind = test::input_error_message([] { column_conversion("height_um", "force_nN", "data_y"); });
  EXPECT_NE(kind.find("invalid data_y = height_um: a column of a force (as force_nN, in nN), not a length (um)"),
            std::string::npos)
      << kind;
  const std::string none = test::input_error_message([] { column_conversion("force", "force_nN", "data_y"); });
  EXPECT_NE(none.find("ends in its unit"), std::string::npos) << none;
  const std::string extra = test::input_error_message([] { column_conversion("strain_um", "strain", "data_x"); });
  EXPECT_NE(extra.find("a dimensionless column"), std::string::npos) << extra;
}

}  // namespace
}  // namespace erythro
