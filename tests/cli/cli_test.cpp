// End-to-end tests of the erythro executable: bad input is refused with a message naming the
// field, the value and what is allowed, and a non-zero exit code.
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "erythro/config/scenario_registry.hpp"
#include "support/run_command.hpp"

namespace {

using erythro::test::RunResult;
using erythro::test::run_cli;

std::filesystem::path temp(const std::string& name) { return std::filesystem::path(::testing::TempDir()) / name; }

void expect_refused(const std::string& args, const std::string& fragment) {
  const RunResult r = run_cli(args);
  EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
  EXPECT_NE(r.output.find(fragment), std::string::npos) << args << "\nexpected '" << fragment << "' in:\n" << r.output;
}

// An input that only the computed shape shows to be wrong (a depth below the substrate, a patch
// larger than the resting cell): the exit-code contract keeps 2 for inputs refused before any
// computation, so these fail the run (exit 1) with the same message naming the field.
void expect_failed_after_computing(const std::string& args, const std::string& fragment) {
  const RunResult r = run_cli(args);
  EXPECT_EQ(r.exit_code, 1) << args << "\n" << r.output;
  EXPECT_NE(r.output.find(fragment), std::string::npos) << args << "\nexpected '" << fragment << "' in:\n" << r.output;
  EXPECT_NE(r.output.find("found by the computation"), std::string::npos) << args << "\n" << r.output;
}

TEST(Cli, RefusesUnrealisableParticleCount) { expect_refused("rest --preset T3.3 --n 500 --out " + temp("x").string(), "invalid n = 500"); }
TEST(Cli, RefusesUnknownPreset) { expect_refused("rest --preset T9.9 --out " + temp("x").string(), "T3.3"); }
TEST(Cli, RefusesUnknownMinimizer) { expect_refused("rest --preset T3.3 --minimizer simplex --out " + temp("x").string(), "--minimizer"); }
TEST(Cli, RefusesBadThreadsAndCoarseStart) {
  expect_refused("--threads 0 rest --preset T3.3 --out " + temp("x").string(), "invalid threads = 0: an integer from 1 to 1024");
  expect_refused("rest --preset T3.3 --threads 2000 --out " + temp("x").string(), "invalid threads = 2000");
  expect_refused("rest --preset T3.3 --n 1922 --coarse-start 5000 --out " + temp("x").string(),
                 "invalid --coarse-start = 5000: auto, off, or the smallest coarse level's particle count, 4 to --n (1922)");
  expect_refused("rest --preset T3.3 --coarse-start sometimes --out " + temp("x").string(), "invalid --coarse-start = sometimes");
  expect_refused("rest --preset T3.3 --n 1922 --multilevel 2 --out " + temp("x").string(),
                 "invalid --multilevel = 2: auto, off, or the smallest particle count of a level solved by multilevel cycles, 4 to --n (1922)");
  expect_refused("rest --preset T3.3 --multilevel sometimes --out " + temp("x").string(), "invalid --multilevel = sometimes");
}
TEST(Cli, ValidateRefusesUnknownCasesAndBadTimeout) {
  expect_refused("validate --cases rest-4d --out " + temp("v").string(), "invalid --cases = rest-4d");
  expect_refused("validate --timeout 0 --out " + temp("v").string(), "invalid --timeout = 0");
}
TEST(Cli, ValidateRefusesUnknownSetsAndRestUnknownBranchRule) {
  expect_refused("validate --sets mine --out " + temp("v").string(), "invalid --sets = mine: thesis");
  expect_refused("rest --preset T3.3 --branch deepest --out " + temp("x").string(), "invalid --branch = deepest: first-expected");
}
// `presets --show`: a fitted set whole, its fit included; a published one says it has none; an
// unknown name is refused with the names.
TEST(Cli, PresetsShowPrintsAFittedSetsFit) {
  const RunResult r = run_cli("presets --show E-stretch-3D");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  for (const char* part : {"calibrations/erythro/stretching-3d.toml", "chi2/dof", "held back", "uncertainty", "correlation", "mu = 29.59 uN/m"})
    EXPECT_NE(r.output.find(part), std::string::npos) << part << "\n" << r.output;
  const RunResult t = run_cli("presets --show T3.3");
  EXPECT_EQ(t.exit_code, 0);
  EXPECT_NE(t.output.find("fit         none"), std::string::npos) << t.output;
  expect_refused("presets --show T9.9", "invalid preset = T9.9");
  const RunResult all = run_cli("presets");
  EXPECT_NE(all.output.find("fitted by erythro at N=1922"), std::string::npos) << all.output;
}
TEST(Cli, RefusesLengthWithoutUnit) { expect_refused("mesh --n 482 --radius 3.3 --out " + temp("m.off").string(), "--radius"); }
TEST(Cli, RefusesWrongUnitKind) { expect_refused("mesh --n 482 --radius 3.3N/m --out " + temp("m.off").string(), "--radius"); }

TEST(Cli, RefusesCaseFileWithUnknownKeyAndBadValues) {
  const auto write = [](const std::string& name, const std::string& text) {
    const auto p = temp(name);
    std::ofstream(p) << text;
    return p.string();
  };
  expect_refused("rest --case " + write("c1.toml", "[case]\nscenario = \"rest\"\npreset = \"T3.3\"\n[model]\nk_Q = 1\n") + " --out " + temp("x").string(), "k_Q");
  expect_refused("rest --case " + write("c2.toml", "[case]\nscenario = \"rest\"\npreset = \"T3.3\"\n[model]\nk_L = \"2.1e-4\"\n") + " --out " + temp("x").string(), "k_L");
  expect_refused("rest --case " + write("c3.toml", "[case]\nscenario = \"rest\"\npreset = \"T3.3\"\n[model]\nk_B = \"-1e-15 J/rad\"\n") + " --out " + temp("x").string(), "k_B");
  expect_refused("rest --case " + write("c4.toml", "[case]\nscenario = \"rest\"\npreset = \"T3.3\"\n[model]\nR_V = 1.2\n") + " --out " + temp("x").string(), "R_V");
  expect_refused("rest --case " + write("c5.toml", "[case]\nscenario = \"rest\"\npreset = \"T3.3\"\n[model]\nk_V = \"nan J\"\n") + " --out " + temp("x").string(), "k_V");
}

// erythro itself has every scenario's subcommand, and a command refuses another command's case file.
TEST(Cli, HasEveryScenarioAndRefusesAnotherScenariosCaseFile) {
  for (const erythro::ScenarioInfo& s : erythro::scenario_registry()) {
    const RunResult r = run_cli(std::string(s.name) + " --help");
    EXPECT_EQ(r.exit_code, 0) << s.name << "\n" << r.output;
    EXPECT_NE(r.output.find(std::string(s.description)), std::string::npos) << s.name << "\n" << r.output;
  }
  const auto shape_case = temp("shape-case.toml");
  std::ofstream(shape_case) << "[case]\nscenario = \"shape\"\npreset = \"T3.2\"\n";
  expect_refused("rest --case " + shape_case.string() + " --out " + temp("x").string(),
                 "invalid " + shape_case.string() + ": case.scenario = shape: the scenario of this command (rest); run erythro shape --case " +
                     shape_case.string());
  // indent and stretch start from any resting shape's case file (rest or shape): a 2D shape case
  // gets as far as stretch's 3D-only check.
  expect_refused("stretch --case " + shape_case.string() + " --out " + temp("x").string(), "invalid dimension = 2");
}

TEST(Cli, RefusesOpenMeshForEnergy) {
  const auto p = temp("open.off");
  std::ofstream(p) << "OFF\n4 3 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n";
  expect_refused("energy --shape " + p.string() + " --reference " + p.string() + " --preset T3.3", "open");
}

TEST(Cli, MeshThenEnergyOfTheReferenceIsZeroForStretch) {
  const auto mesh = temp("s482.off");
  const RunResult m = run_cli("mesh --n 482 --radius 3.3um --out " + mesh.string());
  ASSERT_EQ(m.exit_code, 0) << m.output;
  const RunResult e = run_cli("energy --shape " + mesh.string() + " --reference " + mesh.string() + " --preset T3.3");
  ASSERT_EQ(e.exit_code, 0) << e.output;
  const auto j = nlohmann::json::parse(e.output);
  EXPECT_NEAR(j["energy_J"]["stretch"].get<double>(), 0.0, 1e-30);
  EXPECT_NEAR(j["energy_J"]["local_area"].get<double>(), 0.0, 1e-30);
  // R_V = 0.6: E_V = k_V/2 (0.4/0.6)^2 with k_V = 1e-10 J.
  EXPECT_NEAR(j["energy_J"]["volume"].get<double>(), 0.5e-10 * (0.4 / 0.6) * (0.4 / 0.6), 1e-22);
  EXPECT_GT(j["max_force_pN"].get<double>(), 0.0);
}

TEST(Cli, RestWritesSummaryAndExitsZero) {
  const auto out = temp("rest_cli");
  std::filesystem::remove_all(out);
  const RunResult r = run_cli("rest --preset T3.2 --quiet --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(out / "summary.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["dim"], 2);
  EXPECT_TRUE(j["converged"].get<bool>());
  EXPECT_TRUE(j.contains("perimeter_um"));
  EXPECT_TRUE(j.contains("section_area_um2"));
  EXPECT_TRUE(j["physical_moduli"].contains("line_bending_modulus_J_m"));
}

// The coarse-to-fine start and the multilevel cycles, from the flag or the case file's [run]: a rest's
// summary lists the levels it went through (482 from the sphere: 122 first, unless off) and its
// multilevel threshold.
TEST(Cli, CoarseStartAndMultilevelFromTheFlagOrTheCaseFile) {
  const auto summary = [](const std::string& args, const std::string& name) {
    const auto out = temp(name);
    std::filesystem::remove_all(out);
    const RunResult r = run_cli(args + " --quiet --out " + out.string());
    EXPECT_EQ(r.exit_code, 0) << args << "\n" << r.output;
    std::ifstream in(out / "summary.json");
    return nlohmann::json::parse(in);
  };
  const auto run = [&](const std::string& args, const std::string& name) {
    return summary(args, name)["coarse_levels"].get<std::vector<int>>();
  };
  EXPECT_EQ(run("rest --preset T3.3 --n 482 --start sphere", "coarse_auto"), (std::vector<int>{122, 482}));
  EXPECT_EQ(run("rest --preset T3.3 --n 482 --start sphere --coarse-start off", "coarse_off"), (std::vector<int>{482}));
  const auto c = temp("coarse.toml");
  std::ofstream(c) << "[case]\nscenario = \"rest\"\npreset = \"T3.3\"\n[model]\nn = 482\n[run]\nstart = \"sphere\"\ncoarse_start = \"off\"\n";
  EXPECT_EQ(run("rest --case " + c.string(), "coarse_case"), (std::vector<int>{482}));
  EXPECT_EQ(run("rest --case " + c.string() + " --coarse-start auto", "coarse_flag_wins"), (std::vector<int>{122, 482}));
  // --multilevel and run.multilevel: the summary records the threshold the run used.
  const auto settings = [&](const std::string& args, const std::string& name) {
    return summary(args, name)["multilevel_min_n"].get<int>();
  };
  EXPECT_EQ(settings("rest --preset T3.3 --n 122 --start sphere", "ml_auto"), 7682);
  EXPECT_EQ(settings("rest --preset T3.3 --n 482 --start sphere --multilevel 482", "ml_482"), 482);
  const auto mc = temp("ml.toml");
  std::ofstream(mc) << "[case]\nscenario = \"rest\"\npreset = \"T3.3\"\n[model]\nn = 122\n[run]\nmultilevel = \"off\"\n";
  EXPECT_EQ(settings("rest --case " + mc.string(), "ml_case"), 0);
  EXPECT_EQ(settings("rest --case " + mc.string() + " --multilevel auto", "ml_flag_wins"), 7682);
  const auto bad = temp("coarse_bad.toml");
  std::ofstream(bad) << "[case]\nscenario = \"rest\"\npreset = \"T3.3\"\n[run]\ncoarse_start = 5000\n";
  expect_refused("rest --case " + bad.string() + " --out " + temp("x").string(), "invalid run.coarse_start = 5000");
  const auto bad_ml = temp("multilevel_bad.toml");
  std::ofstream(bad_ml) << "[case]\nscenario = \"rest\"\npreset = \"T3.3\"\n[run]\nmultilevel = \"sometimes\"\n";
  expect_refused("rest --case " + bad_ml.string() + " --out " + temp("x").string(), "invalid run.multilevel = sometimes");
}

TEST(Cli, ModuliPrintsSiValuesWithRelationsAndFollowsOverrides) {
  const RunResult r = run_cli("moduli --preset T3.3");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  const auto& m = j["physical_moduli"];
  // k_L = 1.8e-3 N/m: mu = sqrt(3)/4 k_L = 779.42 uN/m.
  EXPECT_NEAR(m["shear_modulus_uN_per_m"]["value"].get<double>(), 779.4228634, 1e-6);
  EXPECT_NE(m["bending_modulus_J"]["relation"].get<std::string>().find("sqrt(3)/8 k_B"), std::string::npos);
  EXPECT_EQ(j["n"], 482);
  // Literal reading: divide_by_n counts the run's N.
  const RunResult s = run_cli("moduli --preset T3.3 --scale k_L=2 --n 1922 --scaling divide_by_n --coefficients literal");
  ASSERT_EQ(s.exit_code, 0) << s.output;
  const auto k = nlohmann::json::parse(s.output)["physical_moduli"];
  EXPECT_NEAR(k["shear_modulus_uN_per_m"]["value"].get<double>(), 2 * 779.4228634 / 1922, 1e-6);
  EXPECT_EQ(k["local_factor"].get<double>(), 1.0 / 1922);
  EXPECT_EQ(k["coefficient_mode"], "literal");
  // Moduli mode (the default): the coefficients are the table's (N = 482), divide_by_n counts 482,
  // and the moduli are the same at N = 1922.
  const RunResult s2 = run_cli("moduli --preset T3.3 --scale k_L=2 --n 1922 --scaling divide_by_n");
  ASSERT_EQ(s2.exit_code, 0) << s2.output;
  const auto k2 = nlohmann::json::parse(s2.output)["physical_moduli"];
  EXPECT_NEAR(k2["shear_modulus_uN_per_m"]["value"].get<double>(), 2 * 779.4228634 / 482, 1e-6);
  EXPECT_EQ(k2["coefficient_mode"], "moduli");
  EXPECT_EQ(k2["table_n"], 482);
  const double k_A_482 = nlohmann::json::parse(run_cli("moduli --preset T3.3").output)["physical_moduli"]
                             ["area_modulus_local_area_N_per_m"]["value"].get<double>();
  const double k_A_1922 = nlohmann::json::parse(run_cli("moduli --preset T3.3 --n 1922").output)["physical_moduli"]
                              ["area_modulus_local_area_N_per_m"]["value"].get<double>();
  EXPECT_NEAR(k_A_1922, k_A_482, 1e-9 * k_A_482);
  // A modulus given on the command line.
  const auto g = nlohmann::json::parse(run_cli("moduli --preset T3.3 --set mu=6uN/m --n 1922").output);
  EXPECT_NEAR(g["physical_moduli"]["shear_modulus_uN_per_m"]["value"].get<double>(), 6.0, 1e-9);
  EXPECT_NEAR(g["model"]["moduli_given"]["mu_N_per_m"].get<double>(), 6e-6, 1e-18);
  expect_refused("moduli --preset T3.3 --set mu=6uN/m --set k_L=1e-3N/m", "not together with k_L");
  expect_refused("moduli --preset T3.3 --set nu=1.5", "a Poisson ratio in (-1, 1)");
  expect_refused("moduli --preset T3.3 --coefficients per_n", "invalid --coefficients = per_n");
  const RunResult t = run_cli("moduli --preset T4.1-2D --refine 1");
  ASSERT_EQ(t.exit_code, 0) << t.output;
  EXPECT_EQ(nlohmann::json::parse(t.output)["physical_moduli"]["n"], 800);
  expect_refused("moduli --preset T3.3 --n 500", "invalid n = 500");
  expect_refused("moduli --preset T3.3 --refine 9", "refine");
}

TEST(Cli, NonConvergenceGivesNonZeroExit) {
  const auto out = temp("rest_cli_nc");
  const RunResult r = run_cli("rest --preset T3.3 --n 122 --max-iterations 5 --quiet --out " + out.string());
  EXPECT_EQ(r.exit_code, 3) << r.output;
  std::ifstream in(out / "summary.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_FALSE(j["converged"].get<bool>());
  EXPECT_EQ(j["termination"], "max_iterations");
}

// Hardening (each of these once failed as the comment says): refused before any computation,
// exit 2, naming the field and the limit.
TEST(Cli, HardeningRefusesBeforeComputing) {
  const std::string out = " --quiet --out " + temp("hard").string();
  const auto file = temp("hard-file");
  std::ofstream(file) << "x";
  const auto curve = temp("hard-curve.csv");
  {
    std::ofstream c(curve);
    c << "depth_nm,force_nN\n";
    for (int d = 0; d <= 200; d += 10) c << d << "," << -0.001 * d << "\n";
  }
  const auto deep = temp("hard-deep.toml");
  {
    std::ofstream t(deep);
    for (int i = 0; i < 30000; ++i) t << (i ? ".a" : "a");
    t << " = 1\n";
  }
  expect_refused("indent --preset T4.1-2D --n 100 --depth-step 1e-12nm" + out, "at most 10000 steps");  // allocated gigabytes
  expect_refused("indent --preset T4.1-2D --n 100 --depth-step 1e-20nm" + out, "at most 10000 steps");  // ran one depth, exit 0
  expect_refused("indent --preset T4.1-2D --n 100 --depths 0nm 50nm --depth-step 5nm" + out, "either a list");  // step ignored
  expect_refused("mesh --n 1000000002 --out " + temp("m.off").string(), "at most 2000000 particles");  // ran for minutes
  expect_refused("rest --preset T3.3 --out " + file.string(), "an existing file");                        // failed after the run
  expect_refused("rest --preset T3.3 --out ''", "invalid --out = \"\"");
  expect_refused("rest --preset T3.3 --out /proc/erythro-out", "where files can be written");
  expect_refused("rest --preset T3.3 --out " + temp(std::string(300, 'x')).string(), "names of at most 255");
  expect_refused("indent --preset T4.1-2D --n 100 --probe-diameter 1e20um" + out, "at most 1000 um");   // force 0, tip inf, exit 0
  expect_refused("hertz-fit " + curve.string() + " --radius 2.5um", "a compressive force");               // E < 0, exit 0
  expect_refused("hertz-fit " + curve.string() + " --radius 1e-300um", "from 1 nm to 1000 um");           // E = 1.8e150 kPa
  expect_refused("rest --preset T3.2 --force-tolerance 1" + out, "a tolerance in (0, 0.001]");            // "converged" on a circle
  expect_refused("rest --case /nonexistent/case.toml" + out, "invalid case file = /nonexistent/case.toml");  // exit 1
  expect_refused("render " + temp("none.off").string() + " --width 2000000000 --out " + temp("r.svg").string(),
                 "a column width of 1 to 20000 px");                                                      // librsvg failure
  expect_refused("sweep --list " + deep.string(), "at most 32 levels");                                   // segfault (139)
  expect_refused("rest --case " + deep.string() + out, "at most 32 levels");
}

// A shape the run produced whose cross-section cannot be cut is part of the result (summary
// written, the exit code the minimiser's), not a refused input after the run (it once exited 2
// with no output). Whether L-BFGS meets its tolerance on this crushed shape (a 0.1% volume) is a
// matter of round-off along its path: it did before the fused passes of issue 17 (13 757
// iterations), not after (line search failed at 19 539, 1.3 pN against 0.34 pN); either way the
// summary says so and the exit code follows it.
TEST(Cli, AMeasurementFailureAfterTheRunIsPartOfTheResult) {
  const auto dir = temp("rv-small");
  const RunResult r = run_cli("rest --preset T3.3 --n 122 --set R_V=0.001 --quiet --out " + dir.string());
  ASSERT_TRUE(std::filesystem::exists(dir / "summary.json")) << r.output;
  std::ifstream in(dir / "summary.json");
  const bool converged = nlohmann::json::parse(in)["converged"].get<bool>();
  EXPECT_EQ(r.exit_code, converged ? 0 : 3) << r.output;
}

// results --columns with a path no stored case has: refused (it printed a column of dashes, exit 0).
TEST(Cli, ResultsRefusesAColumnNoCaseHas) {
  const auto dir = temp("columns-study");
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "cols.toml") << "[study]\nname = \"cols\"\nscenario = \"rest\"\nkeep_outputs = false\n"
                                      "[fixed]\npreset = \"T4.1-2D\"\nn = 100\n[vary]\n\"scale.k_b\" = [1]\n";
  const RunResult sweep = run_cli("sweep --quiet " + (dir / "cols.toml").string());
  ASSERT_EQ(sweep.exit_code, 0) << sweep.output;
  expect_refused("results " + (dir / "cols.toml").string() + " --columns no.such.path", "invalid --columns = no.such.path");
  EXPECT_EQ(run_cli("results " + (dir / "cols.toml").string() + " --columns diameter_um").exit_code, 0);
}

}  // namespace

// ---- indent and hertz-fit ----

TEST(Cli, IndentRefusesBadInput) {
  const std::string out = " --quiet --out " + temp("indent-bad").string();
  expect_failed_after_computing("indent --preset T4.1-2D --n 100 --depth-max 5um" + out, "substrate");            // probe below the substrate
  expect_refused("indent --preset T4.1-2D --n 100 --depths 0nm 50nm 20nm" + out, "strictly increasing");
  expect_failed_after_computing("indent --preset T4.1-3D --n 122 --contact-diameter 20um" + out, "contact diameter");
  expect_refused("indent --preset T4.1-2D --probe needle" + out, "--probe");
  expect_refused("indent --preset T4.1-2D --tip-radius 10nm" + out, "--tip-radius");
  expect_refused("indent --preset T4.1-2D --half-angle 95deg --probe cone" + out, "half-angle");
  expect_refused("indent --preset T4.1-2D --depth-step 0nm" + out, "--depth-step");
  expect_refused("indent --preset T4.1-2D --set k_B=1e-15J/rad" + out, "--set k_B");  // a 3D key on a 2D preset
}

TEST(Cli, IndentWritesCurveAndSummary2D) {
  const auto out = temp("indent-2d");
  const RunResult r = run_cli("indent --preset T4.1-2D --n 100 --depth-max 100nm --depth-step 25nm --quiet --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(out / "summary.json");
  const auto j = nlohmann::json::parse(in);
  for (const char* key : {"height_um", "contact_diameter_um", "upper_surface", "force_100nm_nN", "force_200nm_nN", "hertz", "slip",
                          "physical_moduli"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_GT(j["force_100nm_nN"].get<double>(), 0.0);
  EXPECT_TRUE(j["force_200nm_nN"].is_null());  // not in this depth list
  EXPECT_GT(j["hertz"]["dimitriadis"]["E_kPa"].get<double>(), 0.0);
  EXPECT_TRUE(std::filesystem::exists(out / "curve.csv"));
  EXPECT_TRUE(std::filesystem::exists(out / "shapes.pvd"));
  EXPECT_TRUE(std::filesystem::exists(out / "force_depth.svg"));
  // The curve it wrote fits back to the same E with hertz-fit.
  const RunResult f = run_cli("hertz-fit " + (out / "curve.csv").string() + " --model dimitriadis --radius 2.5um --height " +
                              std::to_string(j["height_um"].get<double>()) + "um");
  ASSERT_EQ(f.exit_code, 0) << f.output;
  const auto p = f.output.find("{");
  const auto fj = nlohmann::json::parse(f.output.substr(p));
  const double e = j["hertz"]["dimitriadis"]["E_kPa"].get<double>();  // same up to the height printed to 6 digits
  EXPECT_NEAR(fj["hertz"]["dimitriadis"]["E_kPa"].get<double>(), e, 1e-5 * e);
}

void write_text(const std::filesystem::path& p, const std::string& text) {
  std::ofstream out(p);
  out << text;
}

// The reference curve of Eq. 4.1 (E 7.57 kPa, R 2.5 um, h 2.1 um) at 0, 100, 200 nm, values
// computed by hand (see tests/analysis/hertz_test.cpp): 0, 0.910545, 2.964407 nN; the fit gives
// back 7.57 kPa.
TEST(Cli, HertzFitRecoversTheReferenceModulus) {
  const auto f = temp("ref.csv");
  write_text(f, "depth_nm,force_nN\n0,0\n100,0.910545\n200,2.964407\n");
  const RunResult r = run_cli("hertz-fit " + f.string() + " --model dimitriadis --radius 2.5um --height 2.1um");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output.substr(r.output.find("{")));
  EXPECT_NEAR(j["hertz"]["dimitriadis"]["E_kPa"].get<double>(), 7.57, 1e-4);
}

// --out DIR: fit.json (the JSON printed), the curve with each model, the residuals, the report.
TEST(Cli, HertzFitWritesItsFiguresAndReportIntoOut) {
  const auto f = temp("ref_out.csv");
  write_text(f, "depth_nm,force_nN\n0,0\n100,0.910545\n200,2.964407\n");
  const auto dir = temp("hertz_out");
  std::filesystem::remove_all(dir);
  const RunResult r = run_cli("hertz-fit " + f.string() + " --radius 2.5um --height 2.1um --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* name : {"fit.json", "fits.svg", "fits.png", "residuals.svg", "residuals.png", "report.html"})
    EXPECT_TRUE(std::filesystem::exists(dir / name)) << name;
  std::ifstream in(dir / "fit.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_NEAR(j["hertz"]["dimitriadis"]["E_kPa"].get<double>(), 7.57, 1e-4);
  std::ifstream svg(dir / "fits.svg");
  std::stringstream text_stream;
  text_stream << svg.rdbuf();
  const std::string text = text_stream.str();
  EXPECT_NE(text.find("dimitriadis: 7.57"), std::string::npos);  // each model is labelled with its E
  expect_refused("hertz-fit " + f.string() + " --radius 2.5um --out " + f.string(), "--out");  // a file, not a directory
}

TEST(Cli, HertzFitRefusesBadCurves) {
  const auto missing = temp("missing.csv"), nan = temp("nan.csv"), back = temp("back.csv");
  write_text(missing, "depth_nm,energy_J\n0,0\n100,1\n");
  write_text(nan, "depth_nm,force_nN\n0,0\nnan,1\n200,2\n");
  write_text(back, "depth_nm,force_nN\n0,0\n200,1\n100,2\n");
  expect_refused("hertz-fit " + missing.string() + " --radius 2.5um", "force column");
  expect_refused("hertz-fit " + nan.string() + " --radius 2.5um", "depth");
  expect_refused("hertz-fit " + back.string() + " --radius 2.5um", "strictly increasing");
  expect_refused("hertz-fit " + back.string(), "--radius");
  expect_refused("hertz-fit " + back.string() + " --model sneddon --radius 1um", "--model");
}

// Every indent and hertz-fit input is refused by name when bad.
TEST(Cli, IndentRefusesEveryBadSetting) {
  const std::string two = "indent --preset T4.1-2D --n 100 --quiet --out " + temp("indent-bad2").string();
  const std::string three = "indent --preset T4.1-3D --n 122 --quiet --out " + temp("indent-bad3").string();
  expect_refused(two + " --scale k_b=0", "--scale k_b");
  expect_refused(two + " --scale k_x=2", "k_l, k_b, k_a");
  expect_refused(two + " --set foo=1", "--set foo");
  expect_refused(two + " --contact-stiffness -1N/m", "--contact-stiffness");
  expect_refused(two + " --contact-factor 0", "--contact-factor");
  expect_refused(two + " --loading-minimizer simplex", "--loading-minimizer");
  expect_refused(two + " --loading-force-tolerance 0", "--loading-force-tolerance");
  expect_refused(two + " --lbfgs-memory 0", "--lbfgs-memory");
  expect_refused(two + " --probe-diameter 0um", "probe radius");
  expect_refused(two + " --probe cone --tip-radius -5nm", "tip radius");
  expect_failed_after_computing(two + " --position 30um", "position");
  expect_refused(two + " --contact-diameter 5um --adhered-fraction 0.5", "at most one way");
  expect_refused(three + " --adhered-fraction 1.5", "adhered fraction");
  expect_refused(three + " --contact-length 8um", "a 2D setting");
}

TEST(Cli, HertzFitRefusesEveryBadSetting) {
  const auto f = temp("good.csv");
  write_text(f, "depth_nm,force_nN\n0,0\n100,1\n200,3\n");
  const std::string fit = "hertz-fit " + f.string();
  expect_refused(fit + " --radius 2.5um --nu 0.7", "nu");
  expect_refused(fit + " --model dimitriadis --radius 2.5um --height -1um", "height");
  expect_refused(fit + " --radius 2.5um --depth-min 300nm", "depth range");
  expect_refused(fit + " --model briscoe --half-angle 95deg", "half-angle");
  expect_refused(fit + " --radius 2.5um --depth-column depth_s", "depth_s");
  expect_refused(fit + " --radius 2.5um --depth-column force_nN", "--depth-column");
}

// ---- stretch ----

// Every stretch input is refused by name when bad; the setups the scenario cannot take too.
TEST(Cli, StretchRefusesBadInput) {
  const std::string base = "stretch --preset T6.1 --n 122 --quiet --out " + temp("stretch-bad").string();
  expect_refused(base + " --contact-diameter 2um:1um", "--contact-diameter");
  expect_refused(base + " --contact-diameter 1.5", "--contact-diameter");          // no unit
  expect_failed_after_computing(base + " --contact-diameter 0.2um", "at least one edge");         // below one edge (N = 122: ~1.1 um)
  expect_failed_after_computing(base + " --contact-diameter 20um", "far half");                  // larger than the cell
  expect_refused(base + " --bead-diameter -1um", "--bead-diameter");
  expect_refused(base + " --stretches 0um 1um 1um", "strictly increasing");
  expect_refused(base + " --stretches 2um 1um", "strictly increasing");
  expect_failed_after_computing(base + " --contact-diameter 2.5um --stretches -9um 0um", "far side");  // beads through the cell
  expect_refused(base + " --stretch-step 0um", "--stretch-step");
  expect_refused(base + " --stretch-max -1um", "--stretch-max");
  expect_refused(base + " --stretches 1um --stretch-max 3um", "--stretches");
  expect_refused(base + " --rest-scan-step 0um", "--rest-scan-step");
  expect_refused(base + " --contact-factor -3", "--contact-factor");
  expect_refused(base + " --contact-stiffness 0N/m", "--contact-stiffness");
  expect_refused(base + " --loading-minimizer simplex", "--loading-minimizer");
  expect_refused(base + " --start-preset T3.2", "start preset");                  // a 2D start for a 3D run
  expect_refused("stretch --preset T4.1-2D --quiet --out " + temp("stretch-2d").string(), "3D only");
}

// --start: its forms, its refusals (exit 2, before computing), its aliases and where a start comes
// from (flag, case file, the preset's default).
TEST(Cli, StartFlagFormsAndRefusals) {
  const std::string base = "rest --preset T3.3 --n 122 --quiet --out " + temp("start-bad").string();
  expect_refused(base + " --start foo", "invalid --start = foo: sphere");
  expect_refused(base + " --start preset:T9.9", "T4.1-3D");                      // the names listed
  expect_refused(base + " --start preset:T3.2", "start preset");                 // a 2D start for a 3D run
  expect_refused(base + " --start sphere --start-preset T3.2", "one start");     // two starts
  expect_refused(base + " --start-preset T3.3 --rest-mesh x.vtp", "one start");
  // A start file of the other dimension.
  const auto ring_out = temp("start-ring");
  ASSERT_EQ(run_cli("rest --preset T3.2 --quiet --out " + ring_out.string()).exit_code, 0);
  expect_refused(base + " --start " + (ring_out / "shape.vtp").string(), "2D");
}

TEST(Cli, StartComesFromTheFlagTheCaseFileOrThePreset) {
  const auto summary = [](const std::filesystem::path& dir) {
    std::ifstream in(dir / "summary.json");
    return nlohmann::json::parse(in);
  };
  // The preset's default: T6.1 starts from T3.3's discocyte.
  const auto d = temp("start-default");
  const RunResult rd = run_cli("rest --preset T6.1 --n 122 --quiet --out " + d.string());
  ASSERT_EQ(rd.exit_code, 0) << rd.output;
  const auto jd = summary(d);
  EXPECT_EQ(jd["start"]["path"], "preset:T3.3");
  EXPECT_EQ(jd["start"]["origin"], "preset default");
  EXPECT_EQ(jd["start"]["expected_shape"], "biconcave oblate-axisymmetric");
  EXPECT_EQ(jd["start_preset"], "T3.3");
  EXPECT_NE(rd.output.find("start: preset:T3.3 (preset default)"), std::string::npos) << rd.output;
  // A case file's [run] start, and --start over it.
  const auto cf = temp("start-case.toml");
  std::ofstream(cf) << "[case]\nscenario = \"rest\"\npreset = \"T6.1\"\n[model]\nn = 122\n[run]\nstart = \"sphere\"\n";
  const auto c = temp("start-case");
  ASSERT_EQ(run_cli("rest --case " + cf.string() + " --quiet --out " + c.string()).exit_code, 0);
  EXPECT_EQ(summary(c)["start"]["origin"], "case file");
  EXPECT_EQ(summary(c)["start"]["path"], "sphere");
  EXPECT_FALSE(summary(c).contains("start_preset"));
  const auto f = temp("start-flag");
  const RunResult rf = run_cli("rest --case " + cf.string() + " --start preset:T3.3 --quiet --out " + f.string());
  ASSERT_EQ(rf.exit_code, 0) << rf.output;
  EXPECT_EQ(summary(f)["start"]["origin"], "--start");
  EXPECT_EQ(summary(f)["start"]["path"], "preset:T3.3");
  // The alias names itself as the origin.
  const auto a = temp("start-alias");
  ASSERT_EQ(run_cli("rest --preset T6.1 --n 122 --start-preset T3.3 --quiet --out " + a.string()).exit_code, 0);
  EXPECT_EQ(summary(a)["start"]["origin"], "--start-preset");
}

TEST(Cli, StretchWritesCurveSummaryAndShapes) {
  // N = 482: at 122 particles the rest-with-beads search depends on how the rested disc sits
  // against the coarse mesh (the beads hold the vertices near them), and after a round-off change
  // (issue 17's fused passes) it found no unloaded state there.
  const auto out = temp("stretch-482");
  const RunResult r = run_cli("stretch --preset T6.1 --start-preset T3.3 --n 482 --contact-diameter 2.5um --stretch-max 1um "
                              "--stretch-step 0.5um --quiet --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream sj(out / "summary.json");
  const auto j = nlohmann::json::parse(sj);
  for (const char* key : {"rest_axial_um", "rest_transverse_um", "contact_diameter_um", "rest_method", "dao_2003", "steps",
                          "physical_moduli"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["steps"].size(), 3u);
  EXPECT_EQ(j["free_rest"]["start_preset"], "T3.3");
  EXPECT_NEAR(j["dao_2003"]["rest_axial_um"].get<double>(), 7.6165, 1e-12);
  std::ifstream curve(out / "curve.csv");
  std::string header;
  std::getline(curve, header);
  for (const char* col : {"stretch_um", "force_pN", "axial_um", "transverse_um", "energy_stretch_J", "energy_bead_contact_J",
                          "max_attachment_offset_nm", "dao_axial_um"})
    EXPECT_NE(header.find(col), std::string::npos) << col;
  for (const char* f : {"rest_with_beads.csv", "force_diameter.svg", "energy_terms.svg", "rest_with_beads.svg", "shapes.pvd",
                        "free.vtp", "rest_with_beads.vtp", "shapes/stretch_001.000um.vtp", "beads/plus_stretch_001.000um.vtp"})
    EXPECT_TRUE(std::filesystem::exists(out / f)) << f;
}

TEST(Cli, ShapeRefusesWhatTheMeshCannotHost) {
  const std::string base = "shape --quiet --out " + temp("shape-bad").string();
  // r_spic below half an edge: Echinocyte III's 0.16 um tips on the 482-particle sphere (edges ~0.58 um).
  expect_refused(base + " --preset T7.1-3D --n 482 --stage echinocyte-III", "invalid r_spic = 0.16 um");
  // More spicules than the particles can host.
  expect_refused(base + " --preset T7.1-3D --n 482 --morphology N_spic=200 --morphology r_spic=0.6um --morphology L_spic=1um", "invalid N_spic = 200");
  expect_refused(base + " --preset T7.1-2D --morphology N_spic=60 --morphology r_spic=0.2um --morphology L_spic=0.3um", "invalid N_spic = 60");
  // A region larger than the surface.
  expect_refused(base + " --preset T7.1-3D --n 482 --morphology N_spic=1 --morphology r_spic=0.6um --morphology N_web=30", "invalid N_web = 30");
  expect_refused(base + " --preset T7.1-2D --morphology N_spic=1 --morphology r_spic=0.6um --morphology L_spic=30um", "invalid L_spic = 30 um");
  // Bad values by name.
  expect_refused(base + " --preset T7.1-3D --stage echinocyte-V", "invalid stage = echinocyte-V");
  expect_refused(base + " --preset T7.1-3D --morphology N_sec=8", "N_sec");                  // 2D only
  expect_refused(base + " --preset T7.1-2D --morphology k_r=1e-19J", "k_r");                 // 3D only
  expect_refused(base + " --preset T7.1-2D --morphology r_spic=0.3", "--morphology r_spic");  // no unit
  expect_refused(base + " --preset T7.1-2D --morphology spikes=3", "--morphology spikes");
  expect_refused(base + " --preset T7.1-2D --max-tip-radius -1um", "max_tip_radius_um");
  // A mesh from a file that is open, or non-manifold.
  const auto open = temp("shape-open.off");
  std::ofstream(open) << "OFF\n4 3 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n";
  const RunResult r = run_cli(base + " --preset T7.1-3D --rest-mesh " + open.string());
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("open"), std::string::npos) << r.output;
  const auto bowtie = temp("shape-bowtie.off");
  std::ofstream(bowtie) << "OFF\n7 8 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n-1 0 0\n0 -1 0\n0 0 -1\n"
                           "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n3 0 4 5\n3 0 6 4\n3 0 5 6\n3 4 6 5\n";
  const RunResult b = run_cli(base + " --preset T7.1-3D --rest-mesh " + bowtie.string());
  EXPECT_NE(b.exit_code, 0) << b.output;
  EXPECT_NE(b.output.find("manifold"), std::string::npos) << b.output;
}

TEST(Cli, ShapeWritesSummaryAndRestartsFromItsMesh) {
  const auto out = temp("shape-2d");
  const RunResult r = run_cli("shape --preset T7.1-2D --stage echinocyte-III --quiet --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(out / "summary.json");
  const auto j = nlohmann::json::parse(in);
  for (const char* k : {"spicules_detected", "spicule_tip_radius_um", "spicule_height_um", "sphericity", "N_spic", "r_spic_um", "cost"})
    EXPECT_TRUE(j["morphology"].contains(k)) << k;
  EXPECT_EQ(j["model"]["morphology"]["stage"], "echinocyte-III");
  // Loading commands take the stage, or the shape itself.
  const RunResult again = run_cli("shape --preset T7.1-2D --stage echinocyte-III --quiet --rest-mesh " + (out / "shape.vtp").string() +
                                  " --out " + temp("shape-2d-again").string());
  ASSERT_EQ(again.exit_code, 0) << again.output;
  std::ifstream in2(temp("shape-2d-again") / "summary.json");
  const auto j2 = nlohmann::json::parse(in2);
  EXPECT_LT(j2["iterations"].get<long>(), j["iterations"].get<long>() / 10);
  EXPECT_EQ(j2["start_shape"], (out / "shape.vtp").string());
}

TEST(Cli, RenderDrawsMeshFilesAndRefusesMismatchedLabels) {
  const auto mesh = temp("render-sphere.off");
  ASSERT_EQ(run_cli("mesh --n 122 --radius 3.3um --out " + mesh.string()).exit_code, 0);
  const auto svg = temp("render.svg");
  const RunResult r = run_cli("render " + mesh.string() + " " + mesh.string() + " --labels A B --top-and-side --out " + svg.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(svg);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str().rfind("<svg", 0), 0u);
  EXPECT_NE(text.str().find(">A<"), std::string::npos);
  expect_refused("render " + mesh.string() + " --labels A B --out " + svg.string(), "--labels");
}

namespace {

TEST(Cli, PullRefusesBadInput) {
  const std::string base = "pull --preset F2010 --n 122 --quiet --out " + temp("pull-bad").string();
  expect_refused(base + " --forces 0pN 10pN 10pN", "strictly increasing");
  expect_refused(base + " --forces 0pN -5pN", "force 2");
  expect_refused(base + " --forces 10", "--forces");  // no unit
  expect_refused(base + " --end-fraction 0.4", "end fraction");
  expect_refused(base + " --force-step 0pN", "--force-max/--force-step");
  expect_refused(base + " --contact-factor 3", "no contact");
  expect_refused("pull --preset T4.1-2D --quiet --out " + temp("pull-2d").string(), "3D only");
}

TEST(Cli, PullWritesCurveSummaryAndShapes) {
  const auto out = temp("pull-122");
  const RunResult r = run_cli("pull --preset F2010 --n 122 --forces 0pN 10pN 20pN --end-fraction 0.05 --quiet --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream sj(out / "summary.json");
  const auto j = nlohmann::json::parse(sj);
  EXPECT_EQ(j["scenario"], "pull");
  EXPECT_EQ(j["steps"].size(), 3u);
  EXPECT_EQ(j["ends"]["plus_particles"], 6);  // round(0.05 * 122)
  EXPECT_EQ(j["dao_2003"]["comparison"].size(), 3u);
  EXPECT_TRUE(j.contains("physical_moduli"));
  EXPECT_GT(j["axial_at_max_um"].get<double>(), j["free_axial_um"].get<double>());
  std::ifstream curve(out / "curve.csv");
  std::string header;
  std::getline(curve, header);
  for (const char* col : {"force_pN", "axial_um", "transverse_um", "end_separation_um", "energy_end_forces_J", "dao_axial_um"})
    EXPECT_NE(header.find(col), std::string::npos) << col;
  for (const char* f : {"force_diameter.svg", "energy_terms.svg", "shapes.pvd", "free.vtp", "shapes/pull_0020.00pN.vtp", "report.html"})
    EXPECT_TRUE(std::filesystem::exists(out / f)) << f;
}

TEST(Cli, MeasureReportsTheReducedAreaDifferenceAndSpicules) {
  const auto mesh = temp("s642.off");
  ASSERT_EQ(run_cli("mesh --n 642 --radius 3.3um --out " + mesh.string()).exit_code, 0);
  const RunResult m = run_cli("measure --shape " + mesh.string());
  ASSERT_EQ(m.exit_code, 0) << m.output;
  const auto j = nlohmann::json::parse(m.output);
  // A sphere: Delta a = 1 and M = 4 pi R to the mesh's second-order accuracy (R = 3.3 um inscribed: M a bit below).
  EXPECT_NEAR(j["reduced_area_difference"].get<double>(), 1.0, 2e-3);
  EXPECT_NEAR(j["integrated_mean_curvature_um"].get<double>(), 4 * M_PI * 3.3, 0.02 * 4 * M_PI * 3.3);
  EXPECT_EQ(j["spicules"]["count"], 0);  // a 3.3 um sphere has no tip below 1 um
  expect_refused("measure --shape " + mesh.string() + " --max-tip-radius -1", "max_tip_radius");
  expect_refused("measure --shape " + mesh.string() + " --tip-separation 0", "separation");
}

// The rest's minimiser when none is asked for: Newton in 2D, L-BFGS in 3D, lbfgs-newton for 3D
// spicule regions (default_rest_minimizer); the flag, then the case file's [run] minimizer, choose
// otherwise.
TEST(Cli, RestMinimiserDefaultsByDimensionAndTheFlagOrCaseFileChoose) {
  auto minimiser_of = [](const std::string& args) {
    const auto out = temp("rest_minimiser");
    std::filesystem::remove_all(out);
    const RunResult r = run_cli(args + " --quiet --out " + out.string());
    EXPECT_EQ(r.exit_code, 0) << args << "\n" << r.output;
    std::ifstream in(out / "summary.json");
    return nlohmann::json::parse(in)["minimizer"].get<std::string>();
  };
  EXPECT_EQ(minimiser_of("rest --preset T3.2"), "newton");
  EXPECT_EQ(minimiser_of("rest --preset T3.2 --minimizer lbfgs"), "lbfgs");
  EXPECT_EQ(minimiser_of("rest --preset T3.3 --n 122"), "lbfgs");
  EXPECT_EQ(minimiser_of("shape --preset T7.1-3D --stage stomatocyte-III --n 482"), "lbfgs-newton");
  const auto case_file = temp("rest_minimiser.toml");
  std::ofstream(case_file) << "[case]\nscenario = \"rest\"\npreset = \"T3.2\"\n[run]\nminimizer = \"fire\"\n";
  EXPECT_EQ(minimiser_of("rest --case " + case_file.string()), "fire");
  EXPECT_EQ(minimiser_of("rest --case " + case_file.string() + " --minimizer lbfgs"), "lbfgs");
}

}  // namespace
