#include "erythro/analysis/hertz.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "erythro/core/error.hpp"
#include "erythro/core/units.hpp"

namespace erythro {
namespace {

// Thesis Eq. 4.1 at the experiment's values (E 7.57 kPa, R 2.5 um, h 2.1 um, 200 nm), by hand:
// chi = sqrt(2.5 * 0.2) / 2.1 = 0.336718; bracket = 1 + 1.133 chi + 1.283 chi^2 + 0.769 chi^3
// + 0.0975 chi^4 = 1.557577; 16/9 * 7570 Pa * sqrt(2.5e-6 m) * (2e-7 m)^1.5 * bracket
// = 2.96441 nN (the issue and thesis: "about 2.96 nN").
TEST(Hertz, ThesisEquation41AtTheReferencePoint) {
  HertzGeometry g;
  g.radius_um = 2.5;
  g.height_um = 2.1;
  const double f = hertz_force(HertzModel::DimitriadisThesis, g, 7.57 * units::kPa, 0.2);
  EXPECT_NEAR(units::to_nanonewton(f), 2.96441, 2e-5);
}

// Original Hertz, by hand: 4/3 * 1 kPa / (1 - 0.25) * sqrt(1 um) * (0.1 um)^1.5 = 56.2183 pN.
TEST(Hertz, OriginalHertzByHand) {
  HertzGeometry g;
  g.radius_um = 1.0;
  EXPECT_NEAR(hertz_force(HertzModel::Hertz, g, 1e3, 0.1), 4.0 / 3.0 / 0.75 * std::pow(0.1, 1.5) * 1e3, 1e-9);
  EXPECT_NEAR(hertz_force(HertzModel::Hertz, g, 1e3, 0.1), 56.2183, 1e-4);
}

// Dimitriadis 2002 general bonded form at nu = 0.5 has the coefficients 1.1329, 1.2834, 0.7695,
// -0.0975 (a0 = -1.7795, b0 = 1.0079): the thesis's +0.0975 differs only in the chi^4 sign.
TEST(Hertz, DimitriadisGeneralCoefficientsAtHalf) {
  HertzGeometry g;
  g.radius_um = 1.0;
  g.height_um = 1.0;
  for (double chi : {0.1, 0.3, 0.6}) {
    const double d = chi * chi;  // chi = sqrt(R d) / h with R = h = 1
    const double hertz = hertz_force(HertzModel::Hertz, g, 1.0, d);
    const double ratio = hertz_force(HertzModel::DimitriadisBonded, g, 1.0, d) / hertz;
    const double expected = 1 + 1.1329 * chi + 1.2834 * chi * chi + 0.7695 * chi * chi * chi - 0.0975 * std::pow(chi, 4);
    EXPECT_NEAR(ratio, expected, 2e-4 * (1 + chi));
    const double thesis = hertz_force(HertzModel::DimitriadisThesis, g, 1.0, d) / hertz;
    EXPECT_NEAR(thesis - ratio, 2 * 0.0975 * std::pow(chi, 4), 3e-4);
  }
  // Non-bonded at nu = 0.5: a0 = -0.347 * 2 / 0.5 = -1.388, first-order coefficient -2 a0 / pi.
  const double chi = 1e-4;
  const double r = hertz_force(HertzModel::DimitriadisNonBonded, g, 1.0, chi * chi) / hertz_force(HertzModel::Hertz, g, 1.0, chi * chi);
  EXPECT_NEAR((r - 1) / chi, 2 * 1.388 / M_PI, 1e-3);
}

// Sharp probes by hand at E = 1 kPa, d = 0.2 um, half-angle 20 deg, nu = 0.5 (E* = 4/3 kPa):
// Briscoe 2/pi tan(20) E* d^2 = 12.3579 pN; Bilodeau 0.7453 tan(20) E* d^2 = 14.4676 pN;
// Rico tan(20)/sqrt(2) E* d^2 = 13.7262 pN; thesis Eq. 2.8: 3/4 tan(20) E* d^2 = 14.5588 pN.
TEST(Hertz, SharpProbesByHand) {
  HertzGeometry g;
  g.half_angle_deg = 20;
  EXPECT_NEAR(hertz_force(HertzModel::Briscoe, g, 1e3, 0.2), 12.3579, 1e-4);
  EXPECT_NEAR(hertz_force(HertzModel::Bilodeau, g, 1e3, 0.2), 14.4676, 1e-4);
  EXPECT_NEAR(hertz_force(HertzModel::Rico, g, 1e3, 0.2), 13.7262, 1e-4);
  EXPECT_NEAR(hertz_force(HertzModel::RicoThesis, g, 1e3, 0.2), 14.5588, 1e-4);
}

// A curve made by the model itself is fitted back exactly; noise gives the least-squares E.
TEST(Hertz, FitRecoversModulusAndReportsRms) {
  HertzGeometry g;
  g.radius_um = 2.5;
  g.height_um = 2.1;
  std::vector<double> d, f;
  for (int k = 0; k <= 20; ++k) {
    d.push_back(0.01 * k);
    f.push_back(hertz_force(HertzModel::DimitriadisThesis, g, 7570, d.back()) * (k % 2 ? 1.01 : 0.99));
  }
  const HertzFit fit = fit_hertz(HertzModel::DimitriadisThesis, g, d, f);
  EXPECT_NEAR(fit.youngs_modulus, 7570, 7570 * 0.01);
  EXPECT_GT(fit.rms_pN, 0.0);
  EXPECT_NEAR(fit.rms_relative, 0.01, 0.002);
  EXPECT_EQ(fit.points, 21);
  const HertzFit part = fit_hertz(HertzModel::DimitriadisThesis, g, d, f, 0.05, 0.1);
  EXPECT_EQ(part.points, 6);
  EXPECT_DOUBLE_EQ(part.depth_min_um, 0.05);
}

TEST(Hertz, FitRefusesBadCurves) {
  HertzGeometry g;
  g.radius_um = 2.5;
  g.height_um = 2.1;
  EXPECT_THROW(fit_hertz(HertzModel::Hertz, g, {0, 0.1, 0.05}, {0, 1, 2}), InputError);       // not increasing
  EXPECT_THROW(fit_hertz(HertzModel::Hertz, g, {0, NAN, 0.2}, {0, 1, 2}), InputError);        // NaN depth
  EXPECT_THROW(fit_hertz(HertzModel::Hertz, g, {0, 0.1, 0.2}, {0, NAN, 2}), InputError);      // NaN force
  EXPECT_THROW(fit_hertz(HertzModel::Hertz, g, {0, 0.1}, {0, 1, 2}), InputError);             // sizes
  EXPECT_THROW(fit_hertz(HertzModel::Hertz, g, {0, 0.1, 0.2}, {0, 1, 2}, 0.3, 0.4), InputError);  // empty range
  HertzGeometry no_height = g;
  no_height.height_um = 0;
  EXPECT_THROW(fit_hertz(HertzModel::DimitriadisThesis, no_height, {0, 0.1, 0.2}, {0, 1, 2}), InputError);
  HertzGeometry nu = g;
  nu.nu = 0.4;
  EXPECT_THROW(fit_hertz(HertzModel::DimitriadisThesis, nu, {0, 0.1, 0.2}, {0, 1, 2}), InputError);
  EXPECT_THROW(parse_hertz_model("sneddon"), InputError);
}

TEST(Hertz, CircumradiusAndEffectiveRadius) {
  EXPECT_NEAR(circumradius(1, 0, 0, 1, -1, 0), 1.0, 1e-12);
  EXPECT_TRUE(std::isinf(circumradius(0, 0, 1, 1, 2, 2)));
  EXPECT_NEAR(effective_radius(2.5, 2.5), 1.25, 1e-12);
  EXPECT_NEAR(effective_radius(2.5, -5.0), 5.0, 1e-12);  // concave sample: larger effective radius
  EXPECT_TRUE(std::isinf(effective_radius(2.5, -2.0)));   // the sample wraps the probe: undefined
}

}  // namespace
}  // namespace erythro
