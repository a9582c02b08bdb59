// End-to-end tests of the erythro executable: bad input is refused with a message naming the
// field, the value and what is allowed, and a non-zero exit code.
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace {

struct RunResult {
  int exit_code = -1;
  std::string output;  // stdout + stderr
};

RunResult run_cli(const std::string& args) {
  const std::string cmd = std::string(ERYTHRO_CLI_PATH) + " " + args + " 2>&1";
  RunResult r;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf{};
  while (fgets(buf.data(), static_cast<int>(buf.size()), pipe)) r.output += buf.data();
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::filesystem::path temp(const std::string& name) { return std::filesystem::path(::testing::TempDir()) / name; }

void expect_refused(const std::string& args, const std::string& fragment) {
  const RunResult r = run_cli(args);
  EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
  EXPECT_NE(r.output.find(fragment), std::string::npos) << args << "\nexpected '" << fragment << "' in:\n" << r.output;
}

TEST(Cli, RefusesUnrealisableParticleCount) { expect_refused("rest --preset T3.3 --n 500 --out " + temp("x").string(), "invalid n = 500"); }
TEST(Cli, RefusesUnknownPreset) { expect_refused("rest --preset T9.9 --out " + temp("x").string(), "T3.3"); }
TEST(Cli, RefusesUnknownMinimizer) { expect_refused("rest --preset T3.3 --minimizer newton --out " + temp("x").string(), "--minimizer"); }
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

}  // namespace
