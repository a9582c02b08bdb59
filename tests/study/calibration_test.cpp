// Calibration: the file's checks, and recovery of a known coefficient set from synthetic
// targets (the model's own output at that set) starting from a deliberately wrong one.
#include "erythro/study/calibration.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <sys/wait.h>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/input_error.hpp"

namespace erythro {
namespace {

using test::input_error_message;

bool any_option(std::string_view, std::string_view option) { return option != "colour"; }

CalibrationSpec parse(const std::string& text) { return parse_calibration_toml(text, "c.toml", "/tmp", any_option); }

const std::string kLoading = "[loading.indent]\nscenario = \"indent\"\npreset = \"T4.1-2D\"\n";
const std::string kCoeff = "[coefficients]\nk_b = { start = \"1e-14 J/rad\", lower = \"1e-16 J/rad\", upper = \"1e-12 J/rad\" }\n";
const std::string kTarget = "[[target]]\nkey = \"height_um\"\nvalue = 2.1\nsigma = 0.2\n";

TEST(Calibration, ParsesCoefficientsLoadingsAndTargets) {
  const CalibrationSpec s = parse(kLoading + kCoeff + kTarget +
                                  "[[target]]\nname = \"force\"\nfile = \"curve.csv\"\nx = \"depth_nm\"\ny = \"resultant_force_nN\"\n"
                                  "points = [[0, 0], [100, 0.5], [200, 1.3]]\nrelative_sigma = 0.2\nx_min = 50\n");
  ASSERT_EQ(s.coefficients.size(), 1u);
  EXPECT_EQ(s.coefficients[0].unit, "J/rad");
  EXPECT_DOUBLE_EQ(s.coefficients[0].start, 1e-14);
  ASSERT_EQ(s.targets.size(), 2u);
  EXPECT_EQ(s.targets[0].loading, "indent");  // the only loading
  EXPECT_EQ(s.targets[1].points.size(), 3u);
  EXPECT_EQ(s.loadings[0].name, "c-indent");
  EXPECT_EQ(s.database_path(), std::filesystem::path("/tmp/c.sqlite"));
}

TEST(Calibration, RefusesBadFiles) {
  auto msg = [](const std::string& text) { return input_error_message([&] { parse(text); }); };
  EXPECT_NE(msg(kCoeff + kTarget).find("loading"), std::string::npos);
  EXPECT_NE(msg(kLoading + kTarget).find("coefficients"), std::string::npos);
  EXPECT_NE(msg(kLoading + kCoeff).find("target"), std::string::npos);
  EXPECT_NE(msg(kLoading + "[coefficients]\nk_b = { start = \"1e-14 J/rad\", lower = \"1e-13 J/rad\", upper = \"1e-12 J/rad\" }\n" + kTarget)
                .find("lower <= start"),
            std::string::npos);
  EXPECT_NE(msg(kLoading + "[coefficients]\nk_b = { start = \"1e-14 J/rad\", lower = \"0 J/rad\", upper = \"1e-12 J/rad\" }\n" + kTarget)
                .find("0 < lower"),
            std::string::npos);
  EXPECT_NE(msg(kLoading + "[coefficients]\nk_b = { start = \"1e-14 J/rad\", lower = \"1e-16 J\", upper = \"1e-12 J/rad\" }\n" + kTarget)
                .find("one unit"),
            std::string::npos);
  EXPECT_NE(msg(kLoading + kCoeff + "[[target]]\nkey = \"height_um\"\nvalue = 2.1\n").find("sigma"), std::string::npos);
  EXPECT_NE(msg(kLoading + kCoeff + "[[target]]\nloading = \"stretch\"\nkey = \"height_um\"\nvalue = 2.1\nsigma = 0.1\n")
                .find("target[0].loading"),
            std::string::npos);
  EXPECT_NE(msg(kLoading + "colour = 1\n" + kCoeff + kTarget).find("loading.indent.colour"), std::string::npos);
  EXPECT_NE(msg(kLoading + kCoeff + "[[target]]\nfile = \"curve.csv\"\nx = \"depth_nm\"\ny = \"f\"\nsigma = 1\n").find("reference"),
            std::string::npos);
  EXPECT_NE(msg("[calibration]\nfd_step = 2\n" + kLoading + kCoeff + kTarget).find("fd_step"), std::string::npos);
  EXPECT_NE(msg("[calibration]\nfunction_tolerance = 0.5\n" + kLoading + kCoeff + kTarget).find("function_tolerance"),
            std::string::npos);
  EXPECT_NE(msg("[calibration]\nfunction_tolerance = 0\n" + kLoading + kCoeff + kTarget).find("[1e-12, 1e-2]"),
            std::string::npos);
  EXPECT_NE(msg(kLoading + "[coefficients]\nk_Q = { start = \"1 J\", lower = \"0.1 J\", upper = \"10 J\" }\n" + kTarget)
                .find("coefficients.k_Q"),
            std::string::npos);
}

TEST(Calibration, ParsesHeldBackTargetsAndRefusesBadOnes) {
  const CalibrationSpec s = parse(kLoading + kCoeff + kTarget + "[[target]]\nname = \"later\"\nkey = \"contact_um\"\nvalue = 8\nsigma = 1\nheld_back = true\n");
  ASSERT_EQ(s.targets.size(), 2u);
  EXPECT_FALSE(s.targets[0].held_back);
  EXPECT_TRUE(s.targets[1].held_back);
  auto msg = [](const std::string& text) { return input_error_message([&] { parse(text); }); };
  EXPECT_NE(msg(kLoading + kCoeff + kTarget + "held_back = \"yes\"\n").find("target[0].held_back"), std::string::npos);
  // Every target held back: nothing to fit.
  EXPECT_NE(msg(kLoading + kCoeff + kTarget + "held_back = true\n").find("at least one target that is fitted"), std::string::npos);
  // Two targets of one name (residuals are reported by name).
  EXPECT_NE(msg(kLoading + kCoeff + kTarget + kTarget).find("target[1].name"), std::string::npos);
}

// --- a measured curve (data = "file.csv") --------------------------------------------------

std::filesystem::path write_measured(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / "calibration-measured";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / name) << text;
  return dir;
}

CalibrationSpec parse_in(const std::filesystem::path& dir, const std::string& text) {
  return parse_calibration_toml(text, "m.toml", dir, any_option);
}

const std::string kCurveTarget = "[[target]]\nfile = \"curve.csv\"\nx = \"depth_nm\"\ny = \"resultant_force_nN\"\n";

TEST(Calibration, ReadsAMeasuredCurveInItsOwnUnits) {
  // Depth in um and force in pN, the case's columns in nm and nN: converted on reading.
  const auto dir = write_measured("afm.csv", "depth_um,force_pN,sigma_pN\n0.05,120,12\n0.1,400,20\n0.2,1500,60\n");
  const CalibrationSpec s = parse_in(dir, kLoading + kCoeff + kCurveTarget +
                                              "data = \"afm.csv\"\ndata_x = \"depth_um\"\ndata_y = \"force_pN\"\ndata_sigma = \"sigma_pN\"\n");
  ASSERT_EQ(s.targets.size(), 1u);
  const auto& d = s.targets[0].data_points;
  ASSERT_EQ(d.size(), 3u);
  EXPECT_DOUBLE_EQ(d[0].x, 50.0);
  EXPECT_DOUBLE_EQ(d[1].y, 0.4);
  EXPECT_DOUBLE_EQ(d[2].sigma, 0.06);
  EXPECT_EQ(s.targets[0].name, "afm.csv:resultant_force_nN");
  // Defaults: the first two columns; sigma in data_y's unit; relative_sigma of each value.
  const CalibrationSpec a = parse_in(dir, kLoading + kCoeff + kCurveTarget + "data = \"afm.csv\"\nsigma = 30\n");
  EXPECT_DOUBLE_EQ(a.targets[0].data_points[2].sigma, 0.03);  // 30 pN = 0.03 nN
  const CalibrationSpec r = parse_in(dir, kLoading + kCoeff + kCurveTarget + "data = \"afm.csv\"\nrelative_sigma = 0.1\n");
  EXPECT_DOUBLE_EQ(r.targets[0].data_points[1].sigma, 0.04);
  // Bracketed units too.
  const auto dir2 = write_measured("b.csv", "depth (nm),force [nN]\n10,0.1\n20,0.3\n");
  const CalibrationSpec b = parse_in(dir2, kLoading + kCoeff + kCurveTarget + "data = \"b.csv\"\nsigma = 0.05\n");
  EXPECT_DOUBLE_EQ(b.targets[0].data_points[1].x, 20.0);
  EXPECT_DOUBLE_EQ(b.targets[0].data_points[1].y, 0.3);
}

TEST(Calibration, RefusesBadMeasuredCurves) {
  const auto dir = write_measured("good.csv", "depth_nm,force_pN\n50,100\n100,300\n");
  write_measured("nounit.csv", "depth,force\n50,100\n100,300\n");
  write_measured("wrongkind.csv", "depth_nm,height_um\n50,1\n100,2\n");
  write_measured("back.csv", "depth_nm,force_pN\n100,100\n50,300\n");
  write_measured("zero.csv", "depth_nm,force_pN\n0,0\n50,300\n");
  write_measured("one.csv", "depth_nm,force_pN\n50,300\n");
  auto msg = [&](const std::string& target) {
    return input_error_message([&] { parse_in(dir, kLoading + kCoeff + kCurveTarget + target); });
  };
  EXPECT_NE(msg("data = \"nounit.csv\"\nsigma = 1\n").find("ends in its unit"), std::string::npos);
  EXPECT_NE(msg("data = \"wrongkind.csv\"\nsigma = 1\n").find("a column of a force"), std::string::npos);
  EXPECT_NE(msg("data = \"back.csv\"\nsigma = 1\n").find("strictly increasing"), std::string::npos);
  EXPECT_NE(msg("data = \"back.csv\"\nsigma = 1\n").find("back.csv row 3"), std::string::npos);
  EXPECT_NE(msg("data = \"zero.csv\"\nrelative_sigma = 0.1\n").find("an error > 0"), std::string::npos);
  EXPECT_NE(msg("data = \"one.csv\"\nsigma = 1\n").find("at least two points"), std::string::npos);
  EXPECT_NE(msg("data = \"good.csv\"\ndata_y = \"force_nN\"\nsigma = 1\n").find("it has: depth_nm, force_pN"),
            std::string::npos);
  EXPECT_NE(msg("data = \"good.csv\"\ndata_sigma = \"force_pN\"\nsigma = 1\n").find("not both"), std::string::npos);
  EXPECT_NE(msg("data_sigma = \"s_pN\"\nreference = \"r_nN\"\nsigma = 1\n").find("data = "), std::string::npos);
  EXPECT_NE(msg("data = \"good.csv\"\nreference = \"r_nN\"\nsigma = 1\n").find("one of reference"), std::string::npos);
  EXPECT_NE(msg("data = \"missing.csv\"\nsigma = 1\n").find("missing.csv"), std::string::npos);
  EXPECT_NE(msg("data = \"/dev/null\"\nsigma = 1\n").find("a regular file"), std::string::npos);
  EXPECT_NE(msg("data_x = \"depth_nm\"\nreference = \"r_nN\"\nsigma = 1\n").find("target[0].data_x"), std::string::npos);
  EXPECT_NE(input_error_message([&] {
              parse_in(dir, kLoading + kCoeff + "[[target]]\nkey = \"height_um\"\nvalue = 2\ndata = \"good.csv\"\nsigma = 1\n");
            }).find("a summary number (key) has no measured curve"),
            std::string::npos);
}

// --- recovery of a known set -------------------------------------------------------------

std::string run(const std::string& args) {
  std::string out;
  FILE* p = popen((std::string(ERYTHRO_CLI_PATH) + " " + args + " 2>/dev/null").c_str(), "r");
  if (!p) return out;
  std::array<char, 4096> buf{};
  while (fgets(buf.data(), static_cast<int>(buf.size()), p)) out += buf.data();
  pclose(p);
  return out;
}

// A run's curve.csv: the rows as (depth_nm, resultant_force_nN).
std::vector<std::pair<double, double>> force_depth(const std::filesystem::path& file) {
  std::ifstream curve(file);
  std::string header, line;
  std::getline(curve, header);
  std::vector<std::string> cols;
  {
    std::stringstream h(header);
    std::string c;
    while (std::getline(h, c, ',')) cols.push_back(c);
  }
  const auto col = [&cols](const std::string& n) {
    return static_cast<std::size_t>(std::find(cols.begin(), cols.end(), n) - cols.begin());
  };
  std::vector<std::pair<double, double>> rows;
  while (std::getline(curve, line)) {
    std::vector<double> v;
    std::stringstream ls(line);
    std::string c;
    while (std::getline(ls, c, ',')) v.push_back(std::strtod(c.c_str(), nullptr));
    rows.emplace_back(v.at(col("depth_nm")), v.at(col("resultant_force_nN")));
  }
  return rows;
}

TEST(Calibration, RecoversAKnownSetFromSyntheticTargetsFromAWrongStart) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / "calibration-synthetic";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  // The truth: T4.1-2D at N = 100 with k_b = 3.2e-14 J/rad (2x the preset) and R_A = 0.55 (the
  // preset's 0.48). Its own outputs are the targets: the adhered height and the force at 4 depths.
  // (The local-area k_a is not used: the indentation hardly depends on it, elasticity < 0.1, and a
  // fit of it wanders along a flat valley, which the reported log_sd says.)
  // Read literally (per interaction at N = 100): the regime this test was sized for; the
  // calibration machinery is the same in moduli mode.
  const std::string loading =
      "--preset T4.1-2D --n 100 --coefficients literal --depths 0nm 50nm 100nm 150nm 200nm --no-shapes --quiet";
  const std::string truth_dir = (dir / "truth").string();
  const nlohmann::json truth =
      nlohmann::json::parse(run("indent " + loading + " --set 'k_b=3.2e-14 J/rad' --set 'R_A=0.55' --out " + truth_dir));
  const double height = truth.at("height_um").get<double>();
  std::string points;
  for (const auto& [depth, force] : force_depth(dir / "truth" / "curve.csv"))
    points += fmt::format("{}[{:.17g}, {:.17g}]", points.empty() ? "" : ", ", depth, force);
  ASSERT_FALSE(points.empty());
  std::ofstream(dir / "synthetic.toml") << fmt::format(R"(
[calibration]
name = "synthetic"
max_iterations = 30
[coefficients]
k_b = {{ start = "1.6e-14 J/rad", lower = "1e-16 J/rad", upper = "1e-12 J/rad" }}
R_A = {{ start = 0.48, lower = 0.3, upper = 1.0 }}
[loading.indent]
scenario = "indent"
preset = "T4.1-2D"
n = 100
coefficients = "literal"
depths = ["0nm", "50nm", "100nm", "150nm", "200nm"]
no-shapes = true
[[target]]
key = "height_um"
value = {:.17g}
relative_sigma = 0.01
[[target]]
name = "force"
file = "curve.csv"
x = "depth_nm"
y = "resultant_force_nN"
points = [{}]
relative_sigma = 0.01
x_min = 40
)",
                                                       height, points);
  const std::string out = run("calibrate " + (dir / "synthetic.toml").string() + " --jobs 2 --quiet");
  const nlohmann::json r = nlohmann::json::parse(out);
  ASSERT_EQ(r.at("coefficients").size(), 2u);
  const double kb = r["coefficients"][0]["fitted"], ra = r["coefficients"][1]["fitted"];
  const double kb_sd = r["coefficients"][0]["log_sd"], ra_sd = r["coefficients"][1]["log_sd"];
  // The start is 2x (k_b) and 13% (R_A) off. The fit must land on the truth within three of its
  // own standard errors (from the Jacobian at the fit, targets weighted by their 1% sigma): the
  // model's outputs are not smooth below ~0.3% (minimisation tolerance, particles entering
  // contact), so it stops in a small valley about the truth, whose size log_sd measures. The
  // standard errors must themselves be small (the targets determine both coefficients).
  EXPECT_LT(std::abs(std::log(kb / 3.2e-14)), 3 * kb_sd) << out;
  EXPECT_LT(std::abs(std::log(ra / 0.55)), 3 * ra_sd) << out;
  EXPECT_LT(kb_sd, 0.1) << out;
  EXPECT_LT(ra_sd, 0.02) << out;
  EXPECT_LT(r.at("cost").get<double>(), 1e-2 * r.at("cost_start").get<double>()) << out;
  EXPECT_TRUE(r.at("all_within_error").get<bool>()) << out;
  // The height's residual sensitivity (sigma per unit ln k) is its elasticity times height/sigma
  // (one point, reference fixed): the two are computed separately from the same finite
  // differences (one in log, one in linear), so they agree to O(step) = a few percent.
  {
    const nlohmann::json& t = r.at("targets").at(0);
    const double h = t.at("model").get<double>(), sigma = t.at("sigma").get<double>();
    for (const char* k : {"k_b", "R_A"}) {
      const double e = t.at("sensitivity_dlnmodel_dlncoefficient").at(k).get<double>();
      const double dr = t.at("sensitivity_dresidual_dlncoefficient").at(k).get<double>();
      EXPECT_NEAR(dr, e * h / sigma, 0.1 * std::abs(dr) + 0.05) << k << "\n" << out;
    }
  }
  // A rerun reuses every evaluation from the database and lands on the same set.
  const nlohmann::json again = nlohmann::json::parse(run("calibrate " + (dir / "synthetic.toml").string() + " --jobs 2 --quiet"));
  EXPECT_EQ(again.at("cases_run").get<long>(), 0) << again.dump(2);
  EXPECT_EQ(again["coefficients"][0]["fitted"].get<double>(), kb);
}

// A measured curve in a file (force in pN, depth in um: units other than the case's) gives back
// the set it was made from: T4.1-2D at N = 100 with k_b twice the preset's, fitted from the preset.
TEST(Calibration, RecoversAKnownSetFromAMeasuredCurveFile) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / "calibration-measured-file";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string loading =
      "--preset T4.1-2D --n 100 --coefficients literal --depths 0nm 40nm 80nm 120nm 160nm 200nm --no-shapes --quiet";
  run("indent " + loading + " --set 'k_b=3.2e-14 J/rad' --out " + (dir / "truth").string());
  // "Measured" at depths between the case's (interpolation along the model's curve), in um and pN.
  const std::vector<std::pair<double, double>> truth = force_depth(dir / "truth" / "curve.csv");
  ASSERT_EQ(truth.size(), 6u);
  std::ofstream data(dir / "measured.csv");
  data << "depth_um,force_pN\n";
  for (std::size_t i = 1; i + 1 < truth.size(); ++i)  // midpoints of the segments 40-80, ..., 160-200 nm
    data << fmt::format("{:.17g},{:.17g}\n", 0.5e-3 * (truth[i].first + truth[i + 1].first),
                        0.5e3 * (truth[i].second + truth[i + 1].second));
  data.close();
  std::ofstream(dir / "measured.toml") << R"(
[calibration]
name = "measured"
max_iterations = 30
[coefficients]
k_b = { start = "1.6e-14 J/rad", lower = "1e-16 J/rad", upper = "1e-12 J/rad" }
[loading.indent]
scenario = "indent"
preset = "T4.1-2D"
n = 100
coefficients = "literal"
depths = ["0nm", "40nm", "80nm", "120nm", "160nm", "200nm"]
no-shapes = true
[[target]]
name = "measured force"
file = "curve.csv"
x = "depth_nm"
y = "resultant_force_nN"
data = "measured.csv"
relative_sigma = 0.01
)";
  const std::string out = run("calibrate " + (dir / "measured.toml").string() + " --jobs 2 --quiet");
  const nlohmann::json r = nlohmann::json::parse(out);
  const double kb = r["coefficients"][0]["fitted"], kb_sd = r["coefficients"][0]["log_sd"];
  EXPECT_LT(std::abs(std::log(kb / 3.2e-14)), 3 * kb_sd) << out;
  EXPECT_LT(kb_sd, 0.1) << out;
  EXPECT_EQ(r.at("residuals").get<int>(), 4) << out;  // one per measured point
  EXPECT_TRUE(r.at("all_within_error").get<bool>()) << out;
}

// A held-back target is computed at the fitted set and reported, but does not move the fit: the
// same file with one more target, held back and far off, lands on the same set with the same cost
// and residual count (its own cases all reused), and reports the held-back target outside its error.
TEST(Calibration, HeldBackTargetIsReportedNotFitted) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / "calibration-held-back";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string base = R"(
[calibration]
name = "held"
max_iterations = 4   # the same path with and without the held-back target is the point, not convergence
[coefficients]
k_b = { start = "1.6e-14 J/rad", lower = "1e-16 J/rad", upper = "1e-12 J/rad" }
[loading.indent]
scenario = "indent"
preset = "T4.1-2D"
n = 100
coefficients = "literal"
depths = ["0nm", "100nm", "200nm"]
no-shapes = true
[[target]]
name = "force"
loading = "indent"
file = "curve.csv"
x = "depth_nm"
y = "resultant_force_nN"
points = [[0, 0], [100, 0.9], [200, 2.4]]
relative_sigma = 0.05
x_min = 50
)";
  std::ofstream(dir / "held.toml") << base;
  const nlohmann::json a = nlohmann::json::parse(run("calibrate " + (dir / "held.toml").string() + " --jobs 2 --quiet"));
  std::ofstream(dir / "held.toml") << base << R"(
[[target]]
name = "adhered height, held back"
loading = "indent"
key = "height_um"
value = 10.0
sigma = 0.1
held_back = true
)";
  const nlohmann::json b = nlohmann::json::parse(run("calibrate " + (dir / "held.toml").string() + " --jobs 2 --quiet"));
  EXPECT_EQ(b.at("cases_run").get<long>(), 0) << b.dump(2);  // the same path: every case from the database
  EXPECT_EQ(b["coefficients"][0]["fitted"].get<double>(), a["coefficients"][0]["fitted"].get<double>());
  EXPECT_EQ(b.at("cost").get<double>(), a.at("cost").get<double>());
  EXPECT_EQ(b.at("residuals").get<int>(), a.at("residuals").get<int>());
  ASSERT_EQ(b.at("targets").size(), 2u);
  EXPECT_FALSE(b["targets"][0]["held_back"].get<bool>());
  EXPECT_TRUE(b["targets"][1]["held_back"].get<bool>());
  EXPECT_GT(b["targets"][1]["rms_residual"].get<double>(), 10.0);  // 2-3 um against 10 um in 0.1 um
  EXPECT_FALSE(b.at("held_back").at("within_error").get<bool>());
  EXPECT_TRUE(a.at("held_back").is_null());
  // One coefficient: its correlation with itself.
  EXPECT_DOUBLE_EQ(b.at("log_correlation").at("k_b").at("k_b").get<double>(), 1.0);
  // A loading only a held-back target reads, failing at every point (the probe driven below the
  // substrate): the fit is the same, the held-back target counts as missing, far off.
  std::ofstream(dir / "held.toml") << base << R"(
[loading.broken]
scenario = "indent"
preset = "T4.1-2D"
n = 100
coefficients = "literal"
depth-max = "5um"
no-shapes = true
[[target]]
name = "from a failing loading, held back"
loading = "broken"
key = "height_um"
value = 2.1
sigma = 0.2
held_back = true
)";
  const std::string out = run("calibrate " + (dir / "held.toml").string() + " --jobs 2 --quiet");
  const nlohmann::json c = nlohmann::json::parse(out);
  EXPECT_EQ(c["coefficients"][0]["fitted"].get<double>(), a["coefficients"][0]["fitted"].get<double>()) << out;
  EXPECT_EQ(c.at("cost").get<double>(), a.at("cost").get<double>());
  EXPECT_GE(c["targets"][1]["rms_residual"].get<double>(), 10.0) << out;  // missing: the far-off residual
  EXPECT_FALSE(c.at("held_back").at("within_error").get<bool>());
}

}  // namespace
}  // namespace erythro
