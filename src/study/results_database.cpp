#include "erythro/study/results_database.hpp"

#include <cstdint>
#include <utility>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <sqlite3.h>

#include "erythro/core/error.hpp"

namespace erythro {
namespace {

constexpr const char* kSchema = R"sql(
PRAGMA journal_mode = WAL;
PRAGMA synchronous = FULL;
CREATE TABLE IF NOT EXISTS meta(key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS cases(
  hash TEXT PRIMARY KEY, position INTEGER NOT NULL, label TEXT NOT NULL, scenario TEXT NOT NULL,
  inputs_json TEXT NOT NULL, args_json TEXT NOT NULL, status TEXT NOT NULL, exit_code INTEGER NOT NULL,
  message TEXT NOT NULL, summary_json TEXT NOT NULL, erythro_version TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS scalars(hash TEXT NOT NULL, key TEXT NOT NULL, value REAL, PRIMARY KEY(hash, key));
CREATE TABLE IF NOT EXISTS curves(hash TEXT NOT NULL, name TEXT NOT NULL, csv TEXT NOT NULL, PRIMARY KEY(hash, name));
CREATE TABLE IF NOT EXISTS timing(hash TEXT PRIMARY KEY, wall_s REAL, started_utc TEXT, finished_utc TEXT,
  worker TEXT, timing_json TEXT);
)sql";

// A prepared statement, finalised on scope exit.
class Statement {
 public:
  Statement(sqlite3* db, const char* sql, const std::filesystem::path& path) : db_(db) {
    if (sqlite3_prepare_v2(db, sql, -1, &stmt_, nullptr) != SQLITE_OK)
      throw Error(fmt::format("results database {}: {} (in: {})", path.string(), sqlite3_errmsg(db), sql));
  }
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  void bind(int i, const std::string& s) { sqlite3_bind_text(stmt_, i, s.data(), static_cast<int>(s.size()), SQLITE_TRANSIENT); }
  void bind(int i, double v) { sqlite3_bind_double(stmt_, i, v); }
  void bind(int i, long v) { sqlite3_bind_int64(stmt_, i, v); }
  void bind(int i, int v) { sqlite3_bind_int(stmt_, i, v); }
  // SQLITE_ROW -> true, SQLITE_DONE -> false, anything else throws.
  bool step(const std::filesystem::path& path) {
    const int rc = sqlite3_step(stmt_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) {
      sqlite3_reset(stmt_);
      sqlite3_clear_bindings(stmt_);
      return false;
    }
    throw Error(fmt::format("results database {}: {}", path.string(), sqlite3_errmsg(db_)));
  }
  std::string text(int col) const {
    const unsigned char* t = sqlite3_column_text(stmt_, col);
    return t ? std::string(reinterpret_cast<const char*>(t), static_cast<std::size_t>(sqlite3_column_bytes(stmt_, col))) : "";
  }
  double number(int col) const { return sqlite3_column_double(stmt_, col); }
  long integer(int col) const { return static_cast<long>(sqlite3_column_int64(stmt_, col)); }

 private:
  sqlite3* db_;
  sqlite3_stmt* stmt_ = nullptr;
};

// The ten case columns position .. erythro_version, from column c0 of a row of s.
void read_case_columns(const Statement& s, int c0, CaseRecord& r) {
  r.position = s.integer(c0);
  r.label = s.text(c0 + 1);
  r.scenario = s.text(c0 + 2);
  r.inputs_json = s.text(c0 + 3);
  r.args_json = s.text(c0 + 4);
  r.status = case_status_from_string(s.text(c0 + 5));
  r.exit_code = static_cast<int>(s.integer(c0 + 6));
  r.message = s.text(c0 + 7);
  r.summary_json = s.text(c0 + 8);
  r.erythro_version = s.text(c0 + 9);
}
constexpr const char* kCaseColumns =
    "position, label, scenario, inputs_json, args_json, status, exit_code, message, summary_json, erythro_version";

bool is_timing_key(const std::string& k) {
  auto ends = [&k](std::string_view s) { return k.size() >= s.size() && k.compare(k.size() - s.size(), s.size(), s) == 0; };
  return k == "timing" || k == "wall_s" || ends("_wall_s") || ends("_us");
}

void split(nlohmann::json& j, const std::string& prefix, nlohmann::json& timing, std::map<std::string, double>* scalars) {
  if (j.is_array()) {  // timing inside arrays (e.g. per-stage wall times) goes too; no scalars from arrays
    for (std::size_t i = 0; i < j.size(); ++i) split(j[i], prefix + "." + std::to_string(i), timing, nullptr);
    return;
  }
  if (!j.is_object()) return;
  for (auto it = j.begin(); it != j.end();) {
    const std::string path = prefix.empty() ? it.key() : prefix + "." + it.key();
    if (is_timing_key(it.key())) {
      timing[path] = *it;
      it = j.erase(it);
      continue;
    }
    if (it->is_object() || it->is_array()) split(*it, path, timing, scalars);
    else if (scalars && it->is_number()) (*scalars)[path] = it->get<double>();
    else if (scalars && it->is_boolean()) (*scalars)[path] = it->get<bool>() ? 1.0 : 0.0;
    ++it;
  }
}

struct Fnv {
  std::uint64_t h = 14695981039346656037ull;
  void feed(std::string_view s) {
    for (unsigned char c : s) {
      h ^= c;
      h *= 1099511628211ull;
    }
    h ^= 0x1e;
    h *= 1099511628211ull;
  }
};

}  // namespace

std::string to_string(CaseStatus s) {
  switch (s) {
    case CaseStatus::Ok: return "ok";
    case CaseStatus::NotConverged: return "not_converged";
    case CaseStatus::Diverged: return "diverged";
    case CaseStatus::Refused: return "refused";
    case CaseStatus::Error: return "error";
    case CaseStatus::Timeout: return "timeout";
  }
  return "error";
}

CaseStatus case_status_from_string(const std::string& s) {
  for (CaseStatus c : {CaseStatus::Ok, CaseStatus::NotConverged, CaseStatus::Diverged, CaseStatus::Refused,
                       CaseStatus::Error, CaseStatus::Timeout})
    if (to_string(c) == s) return c;
  throw InputError("status", s, "one of: ok, not_converged, diverged, refused, error, timeout");
}

SplitSummary split_summary(const std::string& summary_json) {
  SplitSummary out;
  if (summary_json.empty()) return out;
  nlohmann::json j = nlohmann::json::parse(summary_json);
  nlohmann::json timing = nlohmann::json::object();
  split(j, "", timing, &out.scalars);
  out.summary_json = j.dump();
  out.timing_json = timing.dump();
  return out;
}

ResultsDatabase::ResultsDatabase(const std::filesystem::path& path) : path_(path) {
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  if (sqlite3_open_v2(path.string().c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr) != SQLITE_OK) {
    const std::string msg = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw Error(fmt::format("results database {}: cannot open: {}", path.string(), msg));
  }
  sqlite3_busy_timeout(db_, 30000);
  exec(kSchema);
  set_meta("schema_version", "1");
}

ResultsDatabase::~ResultsDatabase() { sqlite3_close(db_); }

void ResultsDatabase::exec(const char* sql) const {
  char* err = nullptr;
  if (sqlite3_exec(db_, sql, nullptr, nullptr, &err) != SQLITE_OK) {
    const std::string msg = err ? err : "unknown error";
    sqlite3_free(err);
    throw Error(fmt::format("results database {}: {}", path_.string(), msg));
  }
}

void ResultsDatabase::set_meta(const std::string& key, const std::string& value) {
  Statement s(db_, "INSERT OR REPLACE INTO meta(key, value) VALUES(?, ?)", path_);
  s.bind(1, key);
  s.bind(2, value);
  s.step(path_);
}

std::optional<std::string> ResultsDatabase::meta(const std::string& key) const {
  Statement s(db_, "SELECT value FROM meta WHERE key = ?", path_);
  s.bind(1, key);
  if (s.step(path_)) return s.text(0);
  return std::nullopt;
}

void ResultsDatabase::store(const CaseRecord& r) {
  exec("BEGIN IMMEDIATE");
  try {
    for (const char* sql : {"DELETE FROM scalars WHERE hash = ?", "DELETE FROM curves WHERE hash = ?"}) {
      Statement d(db_, sql, path_);
      d.bind(1, r.hash);
      d.step(path_);
    }
    {
      Statement s(db_,
                  "INSERT OR REPLACE INTO cases(hash, position, label, scenario, inputs_json, args_json, status, "
                  "exit_code, message, summary_json, erythro_version) VALUES(?,?,?,?,?,?,?,?,?,?,?)",
                  path_);
      s.bind(1, r.hash);
      s.bind(2, r.position);
      s.bind(3, r.label);
      s.bind(4, r.scenario);
      s.bind(5, r.inputs_json);
      s.bind(6, r.args_json);
      s.bind(7, to_string(r.status));
      s.bind(8, r.exit_code);
      s.bind(9, r.message);
      s.bind(10, r.summary_json);
      s.bind(11, r.erythro_version);
      s.step(path_);
    }
    if (!r.summary_json.empty()) {
      // Scalars from the stored (timing-free) summary.
      const SplitSummary sp = split_summary(r.summary_json);
      Statement s(db_, "INSERT INTO scalars(hash, key, value) VALUES(?,?,?)", path_);
      for (const auto& [k, v] : sp.scalars) {
        s.bind(1, r.hash);
        s.bind(2, k);
        s.bind(3, v);
        s.step(path_);
      }
    }
    {
      Statement s(db_, "INSERT INTO curves(hash, name, csv) VALUES(?,?,?)", path_);
      for (const auto& [name, csv] : r.curves) {
        s.bind(1, r.hash);
        s.bind(2, name);
        s.bind(3, csv);
        s.step(path_);
      }
    }
    {
      Statement s(db_,
                  "INSERT OR REPLACE INTO timing(hash, wall_s, started_utc, finished_utc, worker, timing_json) "
                  "VALUES(?,?,?,?,?,?)",
                  path_);
      s.bind(1, r.hash);
      s.bind(2, r.wall_s);
      s.bind(3, r.started_utc);
      s.bind(4, r.finished_utc);
      s.bind(5, r.worker);
      s.bind(6, r.timing_json);
      s.step(path_);
    }
    exec("COMMIT");
  } catch (...) {
    sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
}

std::map<std::string, CaseStatus> ResultsDatabase::finished() const {
  std::map<std::string, CaseStatus> out;
  Statement s(db_, "SELECT hash, status FROM cases", path_);
  while (s.step(path_)) out[s.text(0)] = case_status_from_string(s.text(1));
  return out;
}

std::vector<CaseRecord> ResultsDatabase::cases(bool with_curves) const {
  std::vector<CaseRecord> out;
  Statement s(db_,
              "SELECT c.hash, c.position, c.label, c.scenario, c.inputs_json, c.args_json, c.status, c.exit_code, "
              "c.message, c.summary_json, c.erythro_version, t.wall_s, t.started_utc, t.finished_utc, t.worker, "
              "t.timing_json FROM cases c LEFT JOIN timing t ON t.hash = c.hash ORDER BY c.position, c.hash",
              path_);
  while (s.step(path_)) {
    CaseRecord r;
    r.hash = s.text(0);
    read_case_columns(s, 1, r);
    r.wall_s = s.number(11);
    r.started_utc = s.text(12);
    r.finished_utc = s.text(13);
    r.worker = s.text(14);
    r.timing_json = s.text(15);
    out.push_back(std::move(r));
  }
  if (with_curves) {
    Statement c(db_, "SELECT name, csv FROM curves WHERE hash = ? ORDER BY name", path_);
    for (CaseRecord& r : out) {
      c.bind(1, r.hash);
      while (c.step(path_)) r.curves[c.text(0)] = c.text(1);
    }
  }
  return out;
}

std::optional<CaseRecord> ResultsDatabase::find(const std::string& hash) const {
  const std::string sql = std::string("SELECT ") + kCaseColumns + " FROM cases WHERE hash = ?";
  Statement s(db_, sql.c_str(), path_);
  s.bind(1, hash);
  if (!s.step(path_)) return std::nullopt;
  CaseRecord r;
  r.hash = hash;
  read_case_columns(s, 0, r);
  Statement c(db_, "SELECT name, csv FROM curves WHERE hash = ? ORDER BY name", path_);
  c.bind(1, hash);
  while (c.step(path_)) r.curves[c.text(0)] = c.text(1);
  return r;
}

std::map<std::string, std::map<std::string, double>> ResultsDatabase::scalars() const {
  std::map<std::string, std::map<std::string, double>> out;
  Statement s(db_, "SELECT hash, key, value FROM scalars", path_);
  while (s.step(path_)) out[s.text(0)][s.text(1)] = s.number(2);
  return out;
}

std::string ResultsDatabase::content_digest() const {
  Fnv f;
  {
    Statement s(db_,
                "SELECT hash, position, label, scenario, inputs_json, args_json, status, exit_code, message, "
                "summary_json, erythro_version FROM cases ORDER BY hash",
                path_);
    while (s.step(path_))
      for (int i = 0; i < 11; ++i) f.feed(s.text(i));
  }
  {
    Statement s(db_, "SELECT hash, key, quote(value) FROM scalars ORDER BY hash, key", path_);
    while (s.step(path_))
      for (int i = 0; i < 3; ++i) f.feed(s.text(i));
  }
  {
    Statement s(db_, "SELECT hash, name, csv FROM curves ORDER BY hash, name", path_);
    while (s.step(path_))
      for (int i = 0; i < 3; ++i) f.feed(s.text(i));
  }
  return fmt::format("{:016x}", f.h);
}

}  // namespace erythro
