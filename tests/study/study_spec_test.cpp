// Study files: expansion (grid, zip, one-at-a-time, ranges), case keys, and refusals.
#include "erythro/study/study_spec.hpp"

#include <set>

#include <gtest/gtest.h>

#include "support/input_error.hpp"

namespace erythro {
namespace {

using test::input_error_message;

// A stand-in for the command-line layer's check: the options these tests use.
bool known(std::string_view scenario, std::string_view option) {
  static const std::set<std::string> opts = {"preset", "n", "refine", "no-shapes", "depths", "minimizer", "set", "scale", "morphology", "probe-diameter"};
  return (scenario == "rest" || scenario == "indent") && opts.count(std::string(option));
}

StudySpec parse(const std::string& text) { return parse_study_toml(text, "s.toml", "/tmp/study", known); }

TEST(StudySpec, GridExpandsEveryCombinationLastParameterFastest) {
  const StudySpec s = parse(R"(
[study]
scenario = "rest"
[fixed]
preset = "T3.3"
[vary]
n = [122, 482]
"scale.k_B" = [0.5, 1, 2]
)");
  const auto cases = s.expand();
  ASSERT_EQ(cases.size(), 6u);
  EXPECT_EQ(cases[0].label, "n=122, scale.k_B=0.5");
  EXPECT_EQ(cases[1].label, "n=122, scale.k_B=1");
  EXPECT_EQ(cases[3].label, "n=482, scale.k_B=0.5");
  const std::vector<std::string> want = {"rest", "--preset", "T3.3", "--n", "482", "--scale", "k_B=2"};
  EXPECT_EQ(cases[5].args, want);
  std::set<std::string> hashes;
  for (const auto& c : cases) hashes.insert(c.hash);
  EXPECT_EQ(hashes.size(), 6u);
  EXPECT_EQ(s.name, "s");
  EXPECT_EQ(s.database_path(), std::filesystem::path("/tmp/study/s.sqlite"));
  EXPECT_EQ(s.runs_directory(), std::filesystem::path("/tmp/study/s.runs"));
}

TEST(StudySpec, ZipAndOneAtATime) {
  const StudySpec zip = parse(R"(
[study]
scenario = "rest"
combine = "zip"
[vary]
n = [122, 482]
"scale.k_B" = [0.5, 2]
)");
  ASSERT_EQ(zip.expand().size(), 2u);
  EXPECT_EQ(zip.expand()[1].label, "n=482, scale.k_B=2");
  const StudySpec oat = parse(R"(
[study]
scenario = "rest"
combine = "one-at-a-time"
[fixed]
preset = "T3.3"
[vary]
"scale.k_B" = [0.1, 10]
"scale.k_L" = [0.1, 1, 10]
)");
  const auto cases = oat.expand();
  ASSERT_EQ(cases.size(), 6u);
  EXPECT_EQ(cases[0].label, "base");
  EXPECT_EQ(cases[0].args, (std::vector<std::string>{"rest", "--preset", "T3.3"}));
  EXPECT_EQ(cases[3].label, "scale.k_L=0.1");
  const std::vector<std::string> want = {"rest", "--preset", "T3.3", "--scale", "k_L=10"};
  EXPECT_EQ(cases[5].args, want);
}

TEST(StudySpec, RangesLinearAndLogWithUnits) {
  const StudySpec s = parse(R"(
[study]
scenario = "indent"
[vary]
"set.k_L" = { from = "1e-6 N/m", to = "1e-4 N/m", count = 3, spacing = "log" }
probe-diameter = { from = "1 um", to = "9 um", count = 5 }
)");
  ASSERT_EQ(s.varied.size(), 2u);
  std::vector<std::string> k, d;
  for (const auto& v : s.varied[0].values) k.push_back(v.args.at(0));
  for (const auto& v : s.varied[1].values) d.push_back(v.args.at(0));
  EXPECT_EQ(k, (std::vector<std::string>{"1e-06 N/m", "1e-05 N/m", "0.0001 N/m"}));
  EXPECT_EQ(d, (std::vector<std::string>{"1 um", "3 um", "5 um", "7 um", "9 um"}));
  EXPECT_EQ(s.expand().size(), 15u);
}

TEST(StudySpec, FlagsAndMultiValueOptions) {
  const StudySpec s = parse(R"(
[study]
scenario = "indent"
[fixed]
no-shapes = true
depths = ["0nm", "100nm"]
[vary]
refine = [0, 1]
)");
  const std::vector<std::string> want = {"indent", "--no-shapes", "--depths", "0nm", "100nm", "--refine", "1"};
  EXPECT_EQ(s.expand()[1].args, want);
}

TEST(StudySpec, CaseKeyIgnoresTableOrderAndSeesEveryValue) {
  const std::vector<std::pair<std::string, StudyValue>> a = {{"preset", {{"T3.3"}}}, {"n", {{"482"}}}};
  const std::vector<std::pair<std::string, StudyValue>> b = {{"n", {{"482"}}}, {"preset", {{"T3.3"}}}};
  const std::vector<std::pair<std::string, StudyValue>> c = {{"n", {{"122"}}}, {"preset", {{"T3.3"}}}};
  EXPECT_EQ(case_hash("rest", a), case_hash("rest", b));
  EXPECT_NE(case_hash("rest", a), case_hash("rest", c));
  EXPECT_NE(case_hash("rest", a), case_hash("shape", a));
  EXPECT_EQ(case_hash("rest", a).size(), 16u);
  // "a b" as one argument differs from "a", "b" as two
  EXPECT_NE(case_hash("rest", {{"depths", {{"0nm 1nm"}}}}), case_hash("rest", {{"depths", {{"0nm", "1nm"}}}}));
}

TEST(StudySpec, RefusesBadStudyFiles) {
  auto msg = [](const std::string& text) { return input_error_message([&] { parse(text); }); };
  const std::string head = "[study]\nscenario = \"rest\"\n";
  EXPECT_NE(msg(head + "[vary]\nk_Q = [1, 2]\n").find("vary.k_Q"), std::string::npos);
  EXPECT_NE(msg(head + "[vary]\nk_Q = [1, 2]\n").find("unknown parameter"), std::string::npos);
  EXPECT_NE(msg(head + "[vary]\nn = []\n").find("empty list"), std::string::npos);
  EXPECT_NE(msg(head + "[vary]\nn = { from = 1, to = 5, count = 0 }\n").find("empty range"), std::string::npos);
  EXPECT_NE(msg(head + "[vary]\n\"scale.k_B\" = { from = -1, to = 10, count = 3, spacing = \"log\" }\n").find("through zero"),
            std::string::npos);
  EXPECT_NE(msg(head + "[vary]\n\"scale.k_B\" = { from = 0, to = 10, count = 3, spacing = \"log\" }\n").find("neither zero"),
            std::string::npos);
  EXPECT_NE(msg(head + "[vary]\n\"set.k_L\" = { from = \"1 N/m\", to = \"2 pN/um\", count = 2 }\n").find("one unit"),
            std::string::npos);
  EXPECT_NE(msg(head + "[vary]\nn = { from = 3, to = 3, count = 2 }\n").find("empty"), std::string::npos);
  EXPECT_NE(msg(head + "[fixed]\nn = 122\n[vary]\nn = [122, 482]\n").find("not both"), std::string::npos);
  EXPECT_NE(msg(head + "[vary]\nout = [\"a\", \"b\"]\n").find("--out"), std::string::npos);
  EXPECT_NE(msg(head + "[vary]\n\"foo.k_B\" = [1, 2]\n").find("FAMILY"), std::string::npos);
  EXPECT_NE(msg(head + "[vary]\n\"set.k_Q\" = [\"1 N/m\"]\n").find("set.KEY with KEY one of"), std::string::npos);
  EXPECT_NE(msg(head + "[vary]\n\"scale.R_V\" = [1, 2]\n").find("scale.KEY with KEY one of"), std::string::npos);
  EXPECT_NE(msg(head + "[vary]\n\"morphology.colour\" = [1, 2]\n").find("morphology.KEY"), std::string::npos);
  EXPECT_NE(msg(head + "[fixed]\nn = 122\n").find("[vary]"), std::string::npos);
  EXPECT_NE(msg("[study]\nscenario = \"dance\"\n[vary]\nn = [1]\n").find("study.scenario"), std::string::npos);
  EXPECT_NE(msg("[study]\n[vary]\nn = [1]\n").find("study.scenario"), std::string::npos);
  EXPECT_NE(msg(head + "colour = 1\n[vary]\nn = [1]\n").find("study.colour"), std::string::npos);
  EXPECT_NE(msg(head + "[extra]\n[vary]\nn = [1]\n").find("unknown table"), std::string::npos);
  EXPECT_NE(msg(head + "combine = \"zip\"\n[vary]\nn = [1, 2]\nrefine = [0]\n").find("one length"), std::string::npos);
  EXPECT_NE(msg(head + "[vary]\nn = 122\n").find("[fixed]"), std::string::npos);
}

// Found by fuzz/fuzz_study_file (a timeout): each range may hold 100000 values, and a grid of two
// multiplied them into 10^10 cases, which `erythro sweep` tried to expand in memory.
TEST(StudySpec, RefusesAStudyOfMoreThan100000Cases) {
  const std::string head = "[study]\nscenario = \"rest\"\n";
  const std::string two_ranges = "[vary]\nn = { from = 1, to = 100000, count = 100000 }\nrefine = { from = 0, to = 999, count = 1000 }\n";
  const std::string grid = input_error_message([&] { parse(head + two_ranges); });
  EXPECT_NE(grid.find("s.toml: vary"), std::string::npos) << grid;
  EXPECT_NE(grid.find("100000000 cases"), std::string::npos) << grid;
  EXPECT_NE(grid.find("at most 100000 cases"), std::string::npos) << grid;
  const std::string one_at_a_time = input_error_message([&] {
    parse(head + "combine = \"one-at-a-time\"\n[vary]\nn = { from = 1, to = 60000, count = 60000 }\n"
                 "refine = { from = 1, to = 40000, count = 40000 }\n");
  });
  EXPECT_NE(one_at_a_time.find("100001 cases"), std::string::npos) << one_at_a_time;  // and the base case
  // At the limit: accepted.
  EXPECT_EQ(parse(head + "[vary]\nn = { from = 1, to = 1000, count = 1000 }\nrefine = { from = 0, to = 99, count = 100 }\n")
                .varied.size(),
            2u);
}

}  // namespace
// Hardening: a study's name makes file names beside the study file, never a path out of it; a
// range end must be finite; a set.KEY value is read as its case will read it; a family's option
// ("scale" = "k_b=2") is refused, so [fixed] and [vary] cannot both scale one coefficient.
TEST(StudySpec, RefusesNamesValuesAndKeysThatEscapeTheChecks) {
  auto msg = [](const std::string& text) { return input_error_message([&] { parse(text); }); };
  const std::string vary = "[vary]\n\"scale.k_B\" = [1, 2]\n";
  for (const char* name : {"../escape", "/tmp/abs", "a/b", ".hidden", "sp ace"})
    EXPECT_NE(msg(std::string("[study]\nscenario = \"rest\"\nname = \"") + name + "\"\n" + vary).find("a plain name"),
              std::string::npos)
        << name;
  EXPECT_EQ(parse("[study]\nscenario = \"rest\"\nname = \"map-2d_v1.2\"\n" + vary).name, "map-2d_v1.2");
  const std::string head = "[study]\nscenario = \"rest\"\n";
  EXPECT_NE(msg(head + "[vary]\n\"scale.k_B\" = { from = nan, to = 10, count = 3, spacing = \"log\" }\n").find("a finite number"),
            std::string::npos);
  EXPECT_NE(msg(head + "[vary]\n\"scale.k_B\" = { from = 1, to = inf, count = 3 }\n").find("a finite number"), std::string::npos);
  const std::string bare = msg(head + "[vary]\n\"set.k_b\" = [\"1e-10 J/rad\", \"3e-10 pN*um/rad\", 5]\n");
  EXPECT_NE(bare.find("vary.set.k_b[3] = 5"), std::string::npos) << bare;
  EXPECT_NE(bare.find("missing unit"), std::string::npos) << bare;
  EXPECT_NE(msg(head + "[vary]\n\"scale.k_B\" = [1, \"two\"]\n").find("vary.scale.k_B[2]"), std::string::npos);
  EXPECT_NE(msg(head + "[fixed]\n\"set.k_L\" = \"2\"\n" + vary).find("fixed.set.k_L"), std::string::npos);
  EXPECT_NE(msg(head + "[fixed]\nscale = \"k_B=2\"\n" + vary).find("one parameter per key"), std::string::npos);
  EXPECT_NE(msg(head + "[vary]\nset = [\"k_B=1e-15 J/rad\"]\n").find("one parameter per key"), std::string::npos);
}

}  // namespace erythro
