#include "erythro/config/model_parameters.hpp"

#include <cmath>
#include <limits>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "support/input_error.hpp"

namespace erythro {
namespace {

using test::input_error_message;
using ::testing::HasSubstr;

// Table 3.3 values in internal units (hand converted: 1.8e-3 N/m = 1800 pN/um, 1.8e-14 J/rad =
// 1.8e4 pN*um, 1.8e12 J/m^4 = 1.8e6 pN/um^3, 1e-10 J = 1e8 pN*um).
ModelParameters valid_3d() {
  ModelParameters p;
  p.dim = 3;
  p.n = 482;
  p.radius_um = 3.3;
  p.reduction = 0.6;
  p.k_stretch = 1800.0;
  p.k_bend = 1.8e4;
  p.k_area = 1.8e6;
  p.k_volume = 1e8;
  p.alpha0_deg = 180.0;
  return p;
}

// Table 3.2 (erythro's reading): 5.5e5 N/m, 3.3e-10 J/rad, 1e-5 J.
ModelParameters valid_2d() {
  ModelParameters p;
  p.dim = 2;
  p.n = 50;
  p.radius_um = 3.0;
  p.reduction = 0.48;
  p.k_stretch = 5.5e11;
  p.k_bend = 3.3e8;
  p.k_area = 1e13;
  p.alpha0_deg = 180.0;
  return p;
}

template <class Edit>
std::string validate_message(ModelParameters p, Edit edit) {
  edit(p);
  return input_error_message([&] { p.validate(); });
}

TEST(ModelParameters, ValidSetsPass) {
  EXPECT_NO_THROW(valid_3d().validate());
  EXPECT_NO_THROW(valid_2d().validate());
  ModelParameters p = valid_3d();
  p.reduction = 1.0;  // the upper end is included
  p.k_stretch = 0.0;  // zero coefficients switch a term off
  p.n = 1922;
  EXPECT_NO_THROW(p.validate());
}

TEST(ModelParameters, NegativeCoefficientNamedByThesisSymbol3D) {
  const std::string msg = validate_message(valid_3d(), [](ModelParameters& p) { p.k_stretch = -1000.0; });
  // -1000 pN/um = -1000 * 1e-6 N/m = -0.001 N/m.
  EXPECT_THAT(msg, HasSubstr("invalid k_L = -0.001 N/m (-1000 pN/um)"));
  EXPECT_THAT(msg, HasSubstr("a finite coefficient >= 0"));
  EXPECT_THAT(validate_message(valid_3d(), [](ModelParameters& p) { p.k_bend = -1.0; }), HasSubstr("invalid k_B ="));
  // -1.4e5 pN/um^3 = -1.4e11 J/m^4.
  EXPECT_THAT(validate_message(valid_3d(), [](ModelParameters& p) { p.k_area = -1.4e5; }),
              HasSubstr("invalid k_A = -1.4e+11 J/m^4"));
  // -7e8 pN*um = -7e-10 J.
  EXPECT_THAT(validate_message(valid_3d(), [](ModelParameters& p) { p.k_volume = -7e8; }),
              HasSubstr("invalid k_V = -7e-10 J"));
}

TEST(ModelParameters, NegativeCoefficientNamedByThesisSymbol2D) {
  EXPECT_THAT(validate_message(valid_2d(), [](ModelParameters& p) { p.k_stretch = -1.0; }),
              HasSubstr("invalid k_l ="));
  EXPECT_THAT(validate_message(valid_2d(), [](ModelParameters& p) { p.k_bend = -1.0; }), HasSubstr("invalid k_b ="));
  EXPECT_THAT(validate_message(valid_2d(), [](ModelParameters& p) { p.k_area = -1.0; }), HasSubstr("invalid k_a ="));
}

TEST(ModelParameters, NonFiniteCoefficientRefused) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THAT(validate_message(valid_3d(), [&](ModelParameters& p) { p.k_bend = nan; }),
              HasSubstr("invalid k_B = nan J/rad"));
  EXPECT_THAT(validate_message(valid_3d(), [&](ModelParameters& p) { p.k_volume = inf; }),
              HasSubstr("a finite coefficient >= 0"));
  EXPECT_THAT(validate_message(valid_2d(), [&](ModelParameters& p) { p.k_area = inf; }), HasSubstr("invalid k_a"));
}

TEST(ModelParameters, ReductionMustBeInHalfOpenUnitInterval) {
  EXPECT_THAT(validate_message(valid_3d(), [](ModelParameters& p) { p.reduction = 0.0; }),
              HasSubstr("invalid R_V = 0: a ratio in (0, 1]"));
  EXPECT_THAT(validate_message(valid_3d(), [](ModelParameters& p) { p.reduction = 1.2; }),
              HasSubstr("invalid R_V = 1.2"));
  EXPECT_THAT(validate_message(valid_2d(), [](ModelParameters& p) { p.reduction = -0.5; }),
              HasSubstr("invalid R_A = -0.5"));
  EXPECT_THAT(validate_message(valid_2d(), [](ModelParameters& p) { p.reduction = std::nan(""); }),
              HasSubstr("invalid R_A"));
}

TEST(ModelParameters, ThreeDimensionalCountMustBeGeodesic) {
  const std::string msg = validate_message(valid_3d(), [](ModelParameters& p) { p.n = 500; });
  EXPECT_THAT(msg, HasSubstr("invalid n = 500"));
  for (const char* part : {"122", "482", "1922", "7682", "10k^2+2", "30k^2+2"}) EXPECT_THAT(msg, HasSubstr(part));
  // Neighbours of 500: class I 10*7^2+2 = 492 below, 10*8^2+2 = 642 above (class II: 482, 752).
  EXPECT_THAT(msg, HasSubstr("nearest: 492 and 642"));
  EXPECT_THAT(validate_message(valid_3d(), [](ModelParameters& p) { p.n = -4; }), HasSubstr("invalid n = -4"));
}

TEST(ModelParameters, RingNeedsThreeParticles) {
  EXPECT_THAT(validate_message(valid_2d(), [](ModelParameters& p) { p.n = 2; }), HasSubstr("invalid n = 2"));
  ModelParameters p = valid_2d();
  p.n = 3;
  EXPECT_NO_THROW(p.validate());
  p.n = 500;  // any count >= 3 in 2D
  EXPECT_NO_THROW(p.validate());
}

TEST(ModelParameters, RadiusAlphaAndDimChecked) {
  EXPECT_THAT(validate_message(valid_3d(), [](ModelParameters& p) { p.radius_um = 0.0; }),
              HasSubstr("invalid radius = 0 um"));
  EXPECT_THAT(validate_message(valid_3d(), [](ModelParameters& p) { p.radius_um = INFINITY; }),
              HasSubstr("invalid radius"));
  EXPECT_THAT(validate_message(valid_3d(), [](ModelParameters& p) { p.alpha0_deg = 0.0; }),
              HasSubstr("invalid alpha0 = 0 deg: an angle in (0, 360)"));
  EXPECT_THAT(validate_message(valid_2d(), [](ModelParameters& p) { p.alpha0_deg = 360.0; }),
              HasSubstr("invalid alpha0 = 360 deg"));
  EXPECT_THAT(validate_message(valid_3d(), [](ModelParameters& p) { p.dim = 4; }), HasSubstr("invalid dim = 4"));
  ModelParameters p = valid_2d();
  p.alpha0_deg = 170.0;
  EXPECT_NO_THROW(p.validate());
}

TEST(ModelParameters, LocalFactorFollowsScaling) {
  ModelParameters p = valid_3d();  // n = 482
  EXPECT_DOUBLE_EQ(p.local_factor(), 1.0);
  p.scaling = CoefficientScaling::MultiplyByN;
  EXPECT_DOUBLE_EQ(p.local_factor(), 482.0);
  p.scaling = CoefficientScaling::DivideByN;
  EXPECT_DOUBLE_EQ(p.local_factor(), 1.0 / 482.0);
}

TEST(ModelParameters, ScalingNamesRoundTrip) {
  for (auto s : {CoefficientScaling::None, CoefficientScaling::MultiplyByN, CoefficientScaling::DivideByN})
    EXPECT_EQ(parse_coefficient_scaling(to_string(s), "scaling"), s);
  EXPECT_EQ(to_string(CoefficientScaling::MultiplyByN), "multiply_by_n");
  EXPECT_EQ(parse_coefficient_scaling("divide_by_n", "scaling"), CoefficientScaling::DivideByN);
  EXPECT_THAT(input_error_message([] { parse_coefficient_scaling("per_n", "model.scaling"); }),
              HasSubstr("invalid model.scaling = per_n: one of: none"));
}

}  // namespace
}  // namespace erythro
