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
  std::ifstream curve(dir / "truth" / "curve.csv");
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
  std::string points;
  while (std::getline(curve, line)) {
    std::vector<double> v;
    std::stringstream ls(line);
    std::string c;
    while (std::getline(ls, c, ',')) v.push_back(std::strtod(c.c_str(), nullptr));
    points += fmt::format("{}[{:.17g}, {:.17g}]", points.empty() ? "" : ", ", v.at(col("depth_nm")), v.at(col("resultant_force_nN")));
  }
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

}  // namespace
}  // namespace erythro
