// The results database: what a case stores, the timing split, and the content digest.
#include "erythro/study/results_database.hpp"

#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "erythro/core/error.hpp"
#include "support/process_start.hpp"
#include "support/schema1_tables.hpp"

namespace erythro {
namespace {

std::filesystem::path fresh(const std::string& name) {
  const auto p = std::filesystem::path(::testing::TempDir()) / name;
  std::filesystem::remove(p);
  std::filesystem::remove(p.string() + "-wal");
  std::filesystem::remove(p.string() + "-shm");
  return p;
}

CaseRecord record(const std::string& hash, long position, double force, double wall) {
  CaseRecord r;
  r.hash = hash;
  r.position = position;
  r.label = "n=" + std::to_string(position);
  r.scenario = "indent";
  r.inputs_json = R"({"n":"482"})";
  r.args_json = R"(["indent","--n","482"])";
  r.status = CaseStatus::Ok;
  const SplitSummary s = split_summary(nlohmann::json{{"force_200nm_nN", force},
                                                      {"wall_s", wall},
                                                      {"rest", {{"wall_s", wall}, {"diameter_um", 7.8}, {"branch", "oblate"}}},
                                                      {"cost", {{"evaluation_us", wall * 3}}},
                                                      {"converged", true}}
                                             .dump());
  r.summary_json = s.summary_json;
  r.timing_json = s.timing_json;
  r.erythro_version = "test";
  r.curves["curve.csv"] = "depth_nm,force_nN\n0,0\n10," + std::to_string(force) + "\n";
  r.wall_s = wall;
  r.started_utc = "2026-12-15T00:00:00Z";
  r.worker = "local";
  return r;
}

TEST(ResultsDatabase, SplitSummaryMovesTimingOutAndListsNumbers) {
  const SplitSummary s = split_summary(R"({"a_um": 1.5, "wall_s": 2, "rest": {"wall_s": 3, "n": 4, "ok": true},
                                           "stretch_wall_s": 5, "cost": {"evaluation_us": 6}, "steps": [1, 2]})");
  const nlohmann::json j = nlohmann::json::parse(s.summary_json);
  EXPECT_FALSE(j.contains("wall_s"));
  EXPECT_FALSE(j["rest"].contains("wall_s"));
  EXPECT_FALSE(j.contains("stretch_wall_s"));
  EXPECT_FALSE(j["cost"].contains("evaluation_us"));
  const nlohmann::json t = nlohmann::json::parse(s.timing_json);
  EXPECT_EQ(t["rest.wall_s"], 3);
  EXPECT_EQ(t["cost.evaluation_us"], 6);
  EXPECT_EQ(s.scalars.at("a_um"), 1.5);
  EXPECT_EQ(s.scalars.at("rest.n"), 4);
  EXPECT_EQ(s.scalars.at("rest.ok"), 1);
  EXPECT_EQ(s.scalars.count("steps"), 0u);
}

TEST(ResultsDatabase, StoresFindsAndReplacesACase) {
  const auto path = fresh("db1.sqlite");
  ResultsDatabase db(path);
  db.store(record("aa", 0, 1.25, 2.0));
  db.store(record("bb", 1, 2.5, 3.0));
  CaseRecord failed = record("cc", 2, 0, 1.0);
  failed.status = CaseStatus::Refused;
  failed.message = "invalid n = 500";
  db.store(failed);
  const auto fin = db.finished();
  ASSERT_EQ(fin.size(), 3u);
  EXPECT_EQ(fin.at("cc"), CaseStatus::Refused);
  const auto f = db.find("bb");
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(f->curves.at("curve.csv"), "depth_nm,force_nN\n0,0\n10,2.500000\n");
  EXPECT_EQ(db.scalars().at("bb").at("force_200nm_nN"), 2.5);
  EXPECT_EQ(db.scalars().at("bb").count("wall_s"), 0u);
  EXPECT_FALSE(db.find("zz").has_value());
  // replacing keeps one row and the new values
  db.store(record("bb", 1, 3.5, 4.0));
  EXPECT_EQ(db.cases().size(), 3u);
  EXPECT_EQ(db.scalars().at("bb").at("force_200nm_nN"), 3.5);
  // reopened: it is on disk
  ResultsDatabase again(path);
  EXPECT_EQ(again.cases(true).size(), 3u);
  EXPECT_EQ(again.cases()[2].message, "invalid n = 500");
}

TEST(ResultsDatabase, DigestSeesContentNotTimingOrOrder) {
  ResultsDatabase a(fresh("d1.sqlite")), b(fresh("d2.sqlite")), c(fresh("d3.sqlite"));
  a.store(record("aa", 0, 1.25, 2.0));
  a.store(record("bb", 1, 2.5, 3.0));
  b.store(record("bb", 1, 2.5, 30.0));  // other order, other wall times
  b.store(record("aa", 0, 1.25, 20.0));
  EXPECT_EQ(a.content_digest(), b.content_digest());
  c.store(record("aa", 0, 1.25, 2.0));
  c.store(record("bb", 1, 2.5000001, 3.0));  // one number differs
  EXPECT_NE(a.content_digest(), c.content_digest());
  ResultsDatabase d(fresh("d4.sqlite"));
  d.store(record("aa", 0, 1.25, 2.0));  // a case missing
  EXPECT_NE(a.content_digest(), d.content_digest());
}

TEST(ResultsDatabase, RefusesAnUnknownStatus) {
  EXPECT_THROW(case_status_from_string("finished"), InputError);
  for (CaseStatus s : {CaseStatus::Ok, CaseStatus::NotConverged, CaseStatus::Diverged, CaseStatus::Refused, CaseStatus::Error,
                       CaseStatus::Timeout})
    EXPECT_EQ(case_status_from_string(to_string(s)), s);
}

// SQL on the file directly, past erythro (what damage or another program would do).
void raw_sql(const std::filesystem::path& db, const std::string& statements) {
  sqlite3* h = nullptr;
  ASSERT_EQ(sqlite3_open(db.string().c_str(), &h), SQLITE_OK);
  char* err = nullptr;
  EXPECT_EQ(sqlite3_exec(h, statements.c_str(), nullptr, nullptr, &err), SQLITE_OK) << (err ? err : "");
  sqlite3_free(err);
  sqlite3_close(h);
}

TEST(ResultsDatabase, ARowChangedPastItsChecksumIsRefusedNamingTheCaseAndTable) {
  const auto path = fresh("damaged.sqlite");
  {
    ResultsDatabase db(path);
    db.store(record("aa", 0, 1.25, 2.0));
    db.store(record("bb", 1, 2.5, 3.0));
  }
  const auto message = [&path](ResultsDatabase::Mode mode) {
    try {
      ResultsDatabase db(path, mode);
    } catch (const DamagedDatabaseError& e) {
      return std::string(e.what());
    }
    return std::string("not refused");
  };
  raw_sql(path, "UPDATE curves SET csv = replace(csv, '2.500000', '2.600000') WHERE hash = 'bb'");
  for (auto mode : {ResultsDatabase::Mode::ReadOnly, ResultsDatabase::Mode::ReadWrite}) {
    const std::string m = message(mode);
    EXPECT_NE(m.find("case bb (n=1, curve.csv): its row in table curves does not match"), std::string::npos) << m;
    EXPECT_NE(m.find("remove the database"), std::string::npos) << m;
  }
  raw_sql(path, "UPDATE curves SET csv = replace(csv, '2.600000', '2.500000') WHERE hash = 'bb'");
  EXPECT_NO_THROW(ResultsDatabase(path, ResultsDatabase::Mode::ReadOnly));
  raw_sql(path, "UPDATE scalars SET value = 2.75 WHERE hash = 'bb' AND key = 'force_200nm_nN'");
  EXPECT_NE(message(ResultsDatabase::Mode::ReadOnly).find("case bb (n=1, force_200nm_nN): its row in table scalars"),
            std::string::npos);
  raw_sql(path, "UPDATE scalars SET value = 2.5 WHERE hash = 'bb' AND key = 'force_200nm_nN'; "
                "UPDATE cases SET status = 'ok', message = 'changed' WHERE hash = 'aa'");
  EXPECT_NE(message(ResultsDatabase::Mode::ReadOnly).find("case aa (n=0): its row in table cases"), std::string::npos);
  raw_sql(path, "UPDATE cases SET message = '' WHERE hash = 'aa'; UPDATE timing SET wall_s = 99 WHERE hash = 'aa'");
  EXPECT_NE(message(ResultsDatabase::Mode::ReadOnly).find("its row in table timing"), std::string::npos);
}

TEST(ResultsDatabase, ASchema1DatabaseIsReadAsUnverifiedAndMigratedOnlyWhenOpenedForWriting) {
  const auto path = fresh("schema1.sqlite");
  raw_sql(path, std::string(test::kSchema1Tables) + R"(
INSERT INTO meta VALUES('schema_version', '1');
INSERT INTO cases VALUES('old', 0, 'n=40', 'rest', '{}', '[]', 'ok', 0, '', '{"diameter_um":7.8}', 'old');
INSERT INTO scalars VALUES('old', 'diameter_um', 7.8);
INSERT INTO curves VALUES('old', 'profile.csv', 'x_um,z_um
0,1
');
)");
  {
    const ResultsDatabase ro(path, ResultsDatabase::Mode::ReadOnly);
    EXPECT_EQ(ro.cases(true).at(0).curves.at("profile.csv"), "x_um,z_um\n0,1\n");
    EXPECT_EQ(ro.unverified_rows(), 3);
    EXPECT_EQ(ro.meta("schema_version"), "1") << "a read-only open migrated the database";
  }
  ResultsDatabase db(path);
  EXPECT_EQ(db.meta("schema_version"), "2");
  EXPECT_EQ(db.unverified_rows(), 3);
  db.store(record("new", 1, 1.0, 1.0));
  EXPECT_EQ(db.unverified_rows(), 3) << "rows stored now carry checksums";
  db.store(record("old", 0, 1.0, 1.0));
  EXPECT_EQ(db.unverified_rows(), 0);
}

// A process that has ended (reaped): its pid is free.
long dead_pid() {
  const pid_t pid = fork();
  if (pid == 0) _exit(0);
  int status = 0;
  waitpid(pid, &status, 0);
  return static_cast<long>(pid);
}

TEST(ResultsDatabase, ACaseIsClaimedOnceAndAClaimOfADeadOrExpiredOwnerIsTakenOver) {
  const auto path = fresh("claims.sqlite");
  ResultsDatabase db(path);
  const ClaimOwner me = this_process();
  EXPECT_FALSE(me.host.empty());
  EXPECT_FALSE(me.pid_start.empty());
  EXPECT_EQ(db.claim("aa", {}, 60), ClaimResult::Claimed);
  EXPECT_EQ(db.claim("aa", {}, 60), ClaimResult::Claimed) << "this process's own claim";
  ASSERT_EQ(db.claims().size(), 1u);
  EXPECT_EQ(db.claims()[0].owner, me);
  db.store(record("aa", 0, 1.0, 1.0));
  EXPECT_TRUE(db.claims().empty()) << "storing a case drops its claim";
  EXPECT_EQ(db.claim("aa", {}, 60), ClaimResult::Stored);
  EXPECT_EQ(db.claim("aa", {CaseStatus::Error}, 60), ClaimResult::Stored);
  EXPECT_EQ(db.claim("aa", {CaseStatus::Ok}, 60), ClaimResult::Claimed) << "a status to retry";

  const double now = unix_now();
  const auto claim_by = [&](const std::string& hash, const std::string& host, long pid, const std::string& start, double lease) {
    raw_sql(path, "INSERT OR REPLACE INTO claims VALUES('" + hash + "', '" + host + "', " + std::to_string(pid) + ", '" + start +
                      "', '2026-01-01T00:00:00Z', " + std::to_string(lease) + ")");
  };
  // A live process on this host (the parent of this test), with its real start time.
  const long parent = static_cast<long>(getppid());
  const std::string parent_start = test::process_start_ticks(parent);
  ASSERT_FALSE(parent_start.empty());
  claim_by("live", me.host, parent, parent_start, now - 1000);  // the lease does not matter on this host
  CaseClaim holder;
  EXPECT_EQ(db.claim("live", {}, 60, &holder), ClaimResult::Busy);
  EXPECT_EQ(holder.owner.pid, parent);
  claim_by("reused", me.host, parent, "1", now + 1000);  // that pid, but another process's start time
  EXPECT_EQ(db.claim("reused", {}, 60), ClaimResult::Claimed);
  claim_by("dead", me.host, dead_pid(), "1", now + 1000);
  EXPECT_EQ(db.claim("dead", {}, 60), ClaimResult::Claimed);
  claim_by("remote", "another-host.invalid", 1, "1", now + 1000);
  EXPECT_EQ(db.claim("remote", {}, 60), ClaimResult::Busy);
  claim_by("expired", "another-host.invalid", 1, "1", now - 1);
  EXPECT_EQ(db.claim("expired", {}, 60), ClaimResult::Claimed);
  db.renew_claims(600);
  for (const CaseClaim& c : db.claims())
    if (c.owner == me) {
      EXPECT_GT(c.lease_until, now + 500);
    }
  db.release_claims();
  for (const CaseClaim& c : db.claims()) EXPECT_FALSE(c.owner == me) << c.hash;
  EXPECT_EQ(db.claims().size(), 2u);  // live and remote stay
}

}  // namespace
}  // namespace erythro
