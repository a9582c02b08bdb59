#pragma once
// Test helper: the tables of a study database as erythro wrote them before schema 2 (no
// checksums, no claims): the old databases that schema 2 must read as unverified and migrate.
namespace erythro::test {

inline constexpr const char* kSchema1Tables = R"(
CREATE TABLE meta(key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE cases(hash TEXT PRIMARY KEY, position INTEGER NOT NULL, label TEXT NOT NULL, scenario TEXT NOT NULL,
  inputs_json TEXT NOT NULL, args_json TEXT NOT NULL, status TEXT NOT NULL, exit_code INTEGER NOT NULL,
  message TEXT NOT NULL, summary_json TEXT NOT NULL, erythro_version TEXT NOT NULL);
CREATE TABLE scalars(hash TEXT NOT NULL, key TEXT NOT NULL, value REAL, PRIMARY KEY(hash, key));
CREATE TABLE curves(hash TEXT NOT NULL, name TEXT NOT NULL, csv TEXT NOT NULL, PRIMARY KEY(hash, name));
CREATE TABLE timing(hash TEXT PRIMARY KEY, wall_s REAL, started_utc TEXT, finished_utc TEXT, worker TEXT, timing_json TEXT);
)";

}  // namespace erythro::test
