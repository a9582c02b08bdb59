// The study database seen through the erythro executable: `results` reads without writing
// (read-only files and directories, foreign SQLite files refused and left alone), damage is
// detected by every command (4 KiB of garbage, random byte flips, a flipped digit in a stored
// curve), and two sweeps of one study at once run each case once.
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/process_start.hpp"
#include "support/schema1_tables.hpp"
#include "support/run_command.hpp"
#include "erythro/study/results_database.hpp"
#include "erythro/study/study_spec.hpp"
#include "erythro/study/sweep.hpp"

namespace erythro {
namespace {

using test::RunResult;
using test::run_cli;
using test::run_shell;

std::filesystem::path fresh_dir(const std::string& name) {
  const auto d = std::filesystem::path(::testing::TempDir()) / ("studydb-" + name);
  std::filesystem::permissions(d.parent_path(), std::filesystem::perms::others_exec, std::filesystem::perm_options::add);
  if (std::filesystem::exists(d)) {
    std::filesystem::permissions(d, std::filesystem::perms::owner_all, std::filesystem::perm_options::add);
    std::filesystem::remove_all(d);
  }
  std::filesystem::create_directories(d);
  return d;
}

std::string bytes_of(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
void write_bytes(const std::filesystem::path& p, const std::string& b) { std::ofstream(p, std::ios::binary) << b; }

// SQL run on a file directly (not through erythro).
void sql(const std::filesystem::path& db, const std::string& statements) {
  sqlite3* h = nullptr;
  ASSERT_EQ(sqlite3_open(db.string().c_str(), &h), SQLITE_OK);
  sqlite3_busy_timeout(h, 10000);
  char* err = nullptr;
  const int rc = sqlite3_exec(h, statements.c_str(), nullptr, nullptr, &err);
  EXPECT_EQ(rc, SQLITE_OK) << (err ? err : "") << " in: " << statements;
  sqlite3_free(err);
  sqlite3_close(h);
}
long count(const std::filesystem::path& db, const std::string& query) {
  sqlite3* h = nullptr;
  long n = -1;
  if (sqlite3_open_v2(db.string().c_str(), &h, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK) {
    sqlite3_stmt* st = nullptr;
    if (sqlite3_prepare_v2(h, query.c_str(), -1, &st, nullptr) == SQLITE_OK && sqlite3_step(st) == SQLITE_ROW)
      n = sqlite3_column_int64(st, 0);
    sqlite3_finalize(st);
  }
  sqlite3_close(h);
  return n;
}

// A study database of `cases` fake cases with curves of ~20 kB (marked "case<i>-row<j>,"), written
// through the library and closed (its WAL checkpointed into the file).
void make_database(const std::filesystem::path& path, int cases) {
  ResultsDatabase db(path);
  db.set_meta("study_name", "damaged");
  db.set_meta("scenario", "rest");
  db.set_meta("cases", std::to_string(cases));
  for (int i = 0; i < cases; ++i) {
    CaseRecord r;
    r.hash = "feed" + std::to_string(1000 + i);
    r.position = i;
    r.label = "n=" + std::to_string(40 + i);
    r.scenario = "rest";
    r.inputs_json = R"({"n":")" + std::to_string(40 + i) + "\"}";
    r.args_json = R"(["rest"])";
    r.status = CaseStatus::Ok;
    r.summary_json = nlohmann::json{{"diameter_um", 7.5 + 0.01 * i}, {"height_um", 2.1}}.dump();
    r.erythro_version = "test";
    std::string csv = "x_um,z_um\n";
    for (int j = 0; j < 800; ++j) csv += "case" + std::to_string(i) + "-row" + std::to_string(j) + "," + std::to_string(0.001 * j) + "\n";
    r.curves["profile.csv"] = csv;
    r.worker = "local";
    db.store(r);
  }
}

const char* kTinyStudy = R"([study]
name = "damaged"
scenario = "rest"
database = "study.sqlite"
keep_outputs = false
[fixed]
preset = "T4.1-2D"
[vary]
n = [40]
)";

TEST(StudyDatabaseCli, ResultsRefusesAFileThatIsNotAStudyDatabaseAndLeavesItAlone) {
  const auto dir = fresh_dir("foreign");
  const auto f = dir / "other.sqlite";
  sql(f, "CREATE TABLE t(x); INSERT INTO t VALUES(1);");
  const std::string before = bytes_of(f);
  for (const std::string flags : {"", " --csv -", " --digest"}) {
    const RunResult r = run_cli("results " + f.string() + flags);
    EXPECT_EQ(r.exit_code, 2) << flags << "\n" << r.output;
    EXPECT_NE(r.output.find("not an erythro study database (no table meta)"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(f.string()), std::string::npos) << "the message names the file: " << r.output;
  }
  EXPECT_EQ(count(f, "SELECT count(*) FROM sqlite_master WHERE type = 'table'"), 1) << "results created tables";
  EXPECT_EQ(bytes_of(f), before);
  // Not SQLite at all.
  write_bytes(dir / "text.sqlite", "hello, this is not a database\n");
  const RunResult t = run_cli("results " + (dir / "text.sqlite").string());
  EXPECT_EQ(t.exit_code, 2) << t.output;
  EXPECT_NE(t.output.find("not an erythro study database"), std::string::npos) << t.output;
}

TEST(StudyDatabaseCli, ResultsReadsAReadOnlyDatabaseWithoutChangingIt) {
  const auto dir = fresh_dir("readonly");
  const auto db = dir / "study.sqlite";
  make_database(db, 3);
  ASSERT_FALSE(std::filesystem::exists(dir / "study.sqlite-wal"));
  const std::string before = bytes_of(db);
  const auto mtime = std::filesystem::last_write_time(db);
  std::filesystem::permissions(db, std::filesystem::perms::owner_read | std::filesystem::perms::group_read |
                                       std::filesystem::perms::others_read);  // chmod 444
  for (const std::string& flags : {std::string(), std::string(" --csv -"), std::string(" --digest"), " --curves " + (dir.parent_path() / "studydb-ro-curves").string()}) {
    const RunResult r = run_cli("results " + db.string() + flags);
    EXPECT_EQ(r.exit_code, 0) << flags << "\n" << r.output;
  }
  EXPECT_EQ(bytes_of(db), before) << "results changed the database file";
  EXPECT_EQ(std::filesystem::last_write_time(db), mtime);

  // A read-only directory too (no -wal/-shm can be created): as another user when run as root
  // (root ignores permissions), else the directory made read-only.
  std::filesystem::remove(dir / "study.sqlite-wal");
  std::filesystem::remove(dir / "study.sqlite-shm");
  std::string prefix;
  if (geteuid() == 0) {
    ASSERT_EQ(run_shell("command -v setpriv").exit_code, 0) << "setpriv (util-linux) runs the check as another user";
    prefix = "setpriv --reuid=65534 --regid=65534 --clear-groups ";
  }
  std::filesystem::permissions(dir, std::filesystem::perms::owner_read | std::filesystem::perms::owner_exec |
                                        std::filesystem::perms::group_read | std::filesystem::perms::group_exec |
                                        std::filesystem::perms::others_read | std::filesystem::perms::others_exec);
  const RunResult r = run_shell(prefix + ERYTHRO_CLI_PATH + " results " + db.string());
  std::filesystem::permissions(dir, std::filesystem::perms::owner_all, std::filesystem::perm_options::add);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("3 of 3 cases stored (3 ok)"), std::string::npos) << r.output;
  EXPECT_EQ(bytes_of(db), before);
}

// Every reading command and the sweep refuse a damaged database with exit 1 and say so.
void expect_damage_detected(const std::filesystem::path& dir, const std::string& what, const std::string& fragment) {
  const auto db = dir / "study.sqlite";
  for (const std::string& args : {"results " + db.string(), "results " + db.string() + " --curves " + (dir / "curves").string(),
                                  "results " + db.string() + " --csv -", "results " + db.string() + " --digest",
                                  "sweep " + (dir / "study.toml").string() + " --quiet"}) {
    const RunResult r = run_cli(args);
    EXPECT_EQ(r.exit_code, 1) << what << ": erythro " << args << "\n" << r.output.substr(0, 2000);
    EXPECT_NE(r.output.find("is damaged"), std::string::npos) << what << ": erythro " << args << "\n" << r.output.substr(0, 2000);
    EXPECT_NE(r.output.find(fragment), std::string::npos) << what << ": erythro " << args << "\n" << r.output.substr(0, 2000);
    EXPECT_NE(r.output.find("remove the database"), std::string::npos) << "says what to do: " << r.output.substr(0, 2000);
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "curves" / "feed1003")) << what << ": curves exported from a damaged database";
}

TEST(StudyDatabaseCli, DamageIsDetectedByResultsAndSweep) {
  const auto make = [](const std::string& name) {
    const auto dir = fresh_dir(name);
    make_database(dir / "study.sqlite", 12);
    std::ofstream(dir / "study.toml") << kTinyStudy;
    return dir;
  };
  {  // 4 KiB of garbage in the middle of the file
    const auto dir = make("garbage");
    std::string b = bytes_of(dir / "study.sqlite");
    ASSERT_GT(b.size(), 64u * 1024u);
    std::mt19937 rng(42);
    for (std::size_t i = b.size() / 2; i < b.size() / 2 + 4096; ++i) b[i] = static_cast<char>(rng() & 0xff);
    write_bytes(dir / "study.sqlite", b);
    expect_damage_detected(dir, "4 KiB of garbage", "study.sqlite");
  }
  {  // 30 random byte flips
    const auto dir = make("flips");
    std::string b = bytes_of(dir / "study.sqlite");
    std::mt19937 rng(7);
    for (int k = 0; k < 30; ++k) b[200 + rng() % (b.size() - 200)] ^= static_cast<char>(1 << (rng() % 8));
    write_bytes(dir / "study.sqlite", b);
    expect_damage_detected(dir, "30 byte flips", "study.sqlite");
  }
  {  // one digit of a stored curve changed (found by searching the file for the curve's text)
    const auto dir = make("curve");
    std::string b = bytes_of(dir / "study.sqlite");
    const std::size_t at = b.find("case3-row500,");
    ASSERT_NE(at, std::string::npos);
    const std::size_t digit = at + std::string("case3-row500,0.5").size();
    ASSERT_EQ(b[digit], '0');
    b[digit] = '7';  // 0.500000 -> 0.570000: still a valid CSV number
    write_bytes(dir / "study.sqlite", b);
    expect_damage_detected(dir, "a changed digit in a curve", "case feed1003 (n=43, profile.csv): its row in table curves");
  }
}

TEST(StudyDatabaseCli, TwoSweepsOfOneStudyAtOnceRunEachCaseOnce) {
  const auto dir = fresh_dir("concurrent");
  std::ofstream(dir / "study.toml") << R"([study]
name = "concurrent"
scenario = "rest"
keep_outputs = false
[fixed]
preset = "T4.1-2D"
[vary]
n = [40, 60]
"scale.k_b" = [0.5, 1, 2, 4]
)";
  // The database beforehand: erythro's tables (schema 1, as an earlier erythro made them) and a
  // trigger that logs every stored case row, so that every case run is counted. It is left in
  // SQLite's default rollback mode, as a new file is until a sweep switches it to WAL: the two
  // sweeps race for that switch too.
  const auto db = dir / "concurrent.sqlite";
  sql(db, std::string(test::kSchema1Tables) + R"(
CREATE TABLE runlog(hash TEXT, status TEXT);
CREATE TRIGGER log_store AFTER INSERT ON cases BEGIN INSERT INTO runlog VALUES(new.hash, new.status); END;
)");
  const std::string study = (dir / "study.toml").string();
  std::array<pid_t, 2> pids{};
  for (int k = 0; k < 2; ++k) {
    const std::string out = (dir / ("sweep" + std::to_string(k) + ".json")).string();
    pids[static_cast<std::size_t>(k)] = fork();
    ASSERT_GE(pids[static_cast<std::size_t>(k)], 0);
    if (pids[static_cast<std::size_t>(k)] == 0) {
      if (!freopen(out.c_str(), "w", stdout)) _exit(126);
      execl(ERYTHRO_CLI_PATH, ERYTHRO_CLI_PATH, "sweep", study.c_str(), "--jobs", "2", "--quiet", static_cast<char*>(nullptr));
      _exit(127);
    }
  }
  long ran = 0;
  for (int k = 0; k < 2; ++k) {
    int status = 0;
    waitpid(pids[static_cast<std::size_t>(k)], &status, 0);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 0) << "sweep " << k << " (all ok: every case stored when it returns)";
    std::ifstream in(dir / ("sweep" + std::to_string(k) + ".json"));
    const nlohmann::json j = nlohmann::json::parse(in);
    EXPECT_TRUE(j.at("complete").get<bool>());
    ran += j.at("ran").get<long>();
  }
  EXPECT_EQ(count(db, "SELECT count(*) FROM runlog"), 8) << "case runs (stored case rows) of two sweeps of 8 cases";
  EXPECT_EQ(count(db, "SELECT count(*) FROM runlog WHERE status != 'ok'"), 0) << "error rows stored";
  EXPECT_EQ(ran, 8);
  EXPECT_EQ(count(db, "SELECT count(*) FROM cases WHERE status = 'ok'"), 8);
  EXPECT_EQ(count(db, "SELECT count(*) FROM claims"), 0) << "claims left behind";
}

TEST(StudyDatabaseCli, ASweepWaitsForACaseClaimedByALiveProcessAndRunsItWhenThatProcessDies) {
  const auto dir = fresh_dir("takeover");
  std::ofstream(dir / "study.toml") << kTinyStudy;
  const StudySpec spec = load_study_file(dir / "study.toml", [](std::string_view, std::string_view) { return true; });
  const std::string hash = spec.expand().at(0).hash;
  { const ResultsDatabase db(spec.database_path()); }
  // The claimant: a process of this host that lives for a second (then is a zombie until reaped,
  // which counts as dead).
  const pid_t claimant = fork();
  ASSERT_GE(claimant, 0);
  if (claimant == 0) {
    usleep(1000 * 1000);
    _exit(0);
  }
  const std::string start = test::process_start_ticks(claimant);
  ASSERT_FALSE(start.empty());
  sql(spec.database_path(), "INSERT INTO claims VALUES('" + hash + "', '" + this_process().host + "', " + std::to_string(claimant) +
                                ", '" + start + "', '2026-01-01T00:00:00Z', 0)");
  SweepOptions o;
  o.executable = ERYTHRO_CLI_PATH;
  o.jobs = 1;
  std::vector<std::string> said;
  o.log = [&said](const std::string& m) { said.push_back(m); };
  const SweepSummary s = run_sweep(spec, o);
  int status = 0;
  waitpid(claimant, &status, 0);
  EXPECT_EQ(s.ran, 1);
  EXPECT_TRUE(s.complete);
  EXPECT_TRUE(s.all_ok());
  ASSERT_GE(said.size(), 2u);
  EXPECT_NE(said.front().find("waiting for 1 case claimed by another sweep of this study: " + hash), std::string::npos) << said.front();
  EXPECT_NE(said.back().find("is gone; running it here"), std::string::npos) << said.back();
  EXPECT_EQ(count(spec.database_path(), "SELECT count(*) FROM claims"), 0);
}

}  // namespace
}  // namespace erythro
