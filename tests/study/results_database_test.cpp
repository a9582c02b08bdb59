// The results database: what a case stores, the timing split, and the content digest.
#include "erythro/study/results_database.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "erythro/core/error.hpp"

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

}  // namespace
}  // namespace erythro
