// Sweeps end to end with the real erythro executable running fast 2D cases: resume after a
// partial sweep and after kill -9 (nothing finished recomputed, nothing lost, the same content as
// an uninterrupted run), failed cases stored with their status, timeouts.
#include "erythro/study/sweep.hpp"

#include <chrono>
#include <fstream>
#include <thread>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "erythro/core/error.hpp"
#include "erythro/study/results_export.hpp"

namespace erythro {
namespace {

bool any_option(std::string_view, std::string_view) { return true; }

// A fresh directory with the study file written into it.
std::filesystem::path study_dir(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / ("sweep-" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "study.toml") << text;
  return dir;
}

const char* kRestStudy = R"(
[study]
name = "rest2d"
scenario = "rest"
keep_outputs = false
[fixed]
preset = "T4.1-2D"
[vary]
n = [40, 60]
"scale.k_b" = { from = 0.5, to = 2, count = 3, spacing = "log" }
)";

SweepOptions options(int jobs, long max_cases = -1) {
  SweepOptions o;
  o.executable = ERYTHRO_CLI_PATH;
  o.jobs = jobs;
  o.max_cases = max_cases;
  return o;
}

TEST(Sweep, PartialSweepResumesWithoutRecomputingAndMatchesAnUninterruptedRun) {
  const auto dir = study_dir("partial", kRestStudy);
  const StudySpec spec = load_study_file(dir / "study.toml", any_option);
  const SweepSummary first = run_sweep(spec, options(2, 2));
  EXPECT_EQ(first.total, 6);
  EXPECT_EQ(first.ran, 2);
  EXPECT_FALSE(first.complete);
  std::map<std::string, std::string> started;
  for (const CaseRecord& r : ResultsDatabase(spec.database_path()).cases()) started[r.hash] = r.started_utc + r.timing_json;
  ASSERT_EQ(started.size(), 2u);

  const SweepSummary second = run_sweep(spec, options(2));
  EXPECT_EQ(second.skipped, 2);
  EXPECT_EQ(second.ran, 4);
  EXPECT_TRUE(second.complete);
  EXPECT_TRUE(second.all_ok());
  const ResultsDatabase db(spec.database_path());
  for (const CaseRecord& r : db.cases()) {
    if (started.count(r.hash)) {
      EXPECT_EQ(started[r.hash], r.started_utc + r.timing_json) << "case " << r.hash << " was recomputed";
    }
  }
  // A third run has nothing to do.
  EXPECT_EQ(run_sweep(spec, options(2)).ran, 0);

  const auto dir2 = study_dir("uninterrupted", kRestStudy);
  const StudySpec spec2 = load_study_file(dir2 / "study.toml", any_option);
  const SweepSummary whole = run_sweep(spec2, options(1));
  EXPECT_EQ(whole.ran, 6);
  EXPECT_EQ(ResultsDatabase(spec2.database_path()).content_digest(), db.content_digest());
  // Each case has its summary numbers and its curves.
  const auto scalars = db.scalars();
  for (const CaseRecord& r : db.cases(true)) {
    EXPECT_EQ(r.status, CaseStatus::Ok) << r.label << ": " << r.message;
    EXPECT_GT(scalars.at(r.hash).at("diameter_um"), 5.0);
    EXPECT_TRUE(r.curves.count("profile.csv"));
    EXPECT_FALSE(std::filesystem::exists(dir / "rest2d.runs" / r.hash)) << "keep_outputs = false";
  }
  const std::string csv = results_csv(db);
  EXPECT_NE(csv.find("in:scale.k_b"), std::string::npos);
  EXPECT_NE(csv.find("diameter_um"), std::string::npos);
}

TEST(Sweep, KilledWithSigkillResumesLosingOnlyTheCasesInFlight) {
  const std::string text = R"(
[study]
name = "killed"
scenario = "rest"
keep_outputs = false
[fixed]
preset = "T4.1-2D"
[vary]
n = [40, 44, 48, 52, 56, 60, 64, 68, 72, 76]
"scale.k_b" = [0.5, 1, 2, 4]
)";
  const auto dir = study_dir("killed", text);
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string study = (dir / "study.toml").string();
    execl(ERYTHRO_CLI_PATH, ERYTHRO_CLI_PATH, "sweep", study.c_str(), "--jobs", "2", "--quiet", static_cast<char*>(nullptr));
    _exit(127);
  }
  const auto db_path = dir / "killed.sqlite";
  std::size_t stored = 0;
  for (int i = 0; i < 3000 && stored < 6; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    if (std::filesystem::exists(db_path)) stored = ResultsDatabase(db_path).finished().size();
  }
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the sweep ended before it could be killed";
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // the cases die with it
  const ResultsDatabase before(db_path);
  std::map<std::string, std::string> kept;
  for (const CaseRecord& r : before.cases()) kept[r.hash] = r.started_utc + r.timing_json;
  ASSERT_GE(kept.size(), 6u);
  ASSERT_LT(kept.size(), 40u);

  const StudySpec spec = load_study_file(dir / "study.toml", any_option);
  const SweepSummary resumed = run_sweep(spec, options(2));
  EXPECT_EQ(resumed.skipped, static_cast<long>(kept.size()));
  EXPECT_EQ(resumed.ran, 40 - static_cast<long>(kept.size()));
  EXPECT_TRUE(resumed.all_ok());
  const ResultsDatabase after(db_path);
  for (const CaseRecord& r : after.cases()) {
    if (kept.count(r.hash)) {
      EXPECT_EQ(kept[r.hash], r.started_utc + r.timing_json) << "case " << r.hash << " was recomputed";
    }
  }

  const auto dir2 = study_dir("killed-reference", text);
  const StudySpec spec2 = load_study_file(dir2 / "study.toml", any_option);
  run_sweep(spec2, options(2));
  EXPECT_EQ(ResultsDatabase(spec2.database_path()).content_digest(), after.content_digest());
}

TEST(Sweep, StoresRefusedAndTimedOutCasesWithWhyAndRetriesThemOnRequest) {
  const auto dir = study_dir("failing", R"(
[study]
name = "failing"
scenario = "rest"
timeout = "30 s"
[fixed]
preset = "T4.1-2D"
[vary]
n = [40, 2]
)");
  const StudySpec spec = load_study_file(dir / "study.toml", any_option);
  const SweepSummary s = run_sweep(spec, options(2));
  EXPECT_TRUE(s.complete);
  EXPECT_FALSE(s.all_ok());
  const ResultsDatabase db(spec.database_path());
  const auto cases = db.cases();
  ASSERT_EQ(cases.size(), 2u);
  EXPECT_EQ(cases[0].status, CaseStatus::Ok);
  EXPECT_EQ(cases[1].status, CaseStatus::Refused);
  EXPECT_EQ(cases[1].exit_code, 2);
  EXPECT_NE(cases[1].message.find("n = 2"), std::string::npos) << cases[1].message;
  EXPECT_EQ(run_sweep(spec, options(2)).ran, 0);  // final statuses are not rerun...
  SweepOptions retry = options(2);
  retry.retry.insert(CaseStatus::Refused);
  EXPECT_EQ(run_sweep(spec, retry).ran, 1);       // ...unless asked

  // A case that cannot finish in 0.3 s: T3.3 from the sphere at N = 30722 (15 s through its
  // coarse levels on the CI machine kind; at 1922 the coarse-to-fine start now finishes in 0.3 s).
  const auto dir2 = study_dir("timeout", R"(
[study]
name = "slow"
scenario = "rest"
timeout = "0.3 s"
[fixed]
preset = "T3.3"
[vary]
n = [30722]
)");
  const StudySpec slow = load_study_file(dir2 / "study.toml", any_option);
  run_sweep(slow, options(1));
  const auto t = ResultsDatabase(slow.database_path()).cases();
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t[0].status, CaseStatus::Timeout);
  EXPECT_LT(t[0].wall_s, 5.0);
}

TEST(Sweep, RefusesADatabaseOfAnotherStudy) {
  const auto dir = study_dir("shared-db", R"(
[study]
name = "one"
scenario = "rest"
database = "shared.sqlite"
[fixed]
preset = "T4.1-2D"
[vary]
n = [40]
)");
  run_sweep(load_study_file(dir / "study.toml", any_option), options(1));
  std::ofstream(dir / "other.toml") << "[study]\nname = \"two\"\nscenario = \"rest\"\ndatabase = \"shared.sqlite\"\n[vary]\nn = [40]\n";
  EXPECT_THROW(run_sweep(load_study_file(dir / "other.toml", any_option), options(1)), InputError);
}

}  // namespace
}  // namespace erythro
