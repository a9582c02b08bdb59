#include "erythro/study/results_database.hpp"

#include <array>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <ctime>
#include <fstream>
#include <sstream>
#include <thread>
#include <utility>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>
#include <sqlite3.h>

#include "erythro/core/error.hpp"

#include <signal.h>
#include <unistd.h>

namespace erythro {
namespace {

constexpr int kSchemaVersion = 2;
// Every table is created in one transaction (concurrent sweeps may open a new database at once).
constexpr const char* kSchema = R"sql(
CREATE TABLE IF NOT EXISTS meta(key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS cases(
  hash TEXT PRIMARY KEY, position INTEGER NOT NULL, label TEXT NOT NULL, scenario TEXT NOT NULL,
  inputs_json TEXT NOT NULL, args_json TEXT NOT NULL, status TEXT NOT NULL, exit_code INTEGER NOT NULL,
  message TEXT NOT NULL, summary_json TEXT NOT NULL, erythro_version TEXT NOT NULL, checksum TEXT);
CREATE TABLE IF NOT EXISTS scalars(hash TEXT NOT NULL, key TEXT NOT NULL, value REAL, checksum TEXT, PRIMARY KEY(hash, key));
CREATE TABLE IF NOT EXISTS curves(hash TEXT NOT NULL, name TEXT NOT NULL, csv TEXT NOT NULL, checksum TEXT, PRIMARY KEY(hash, name));
CREATE TABLE IF NOT EXISTS timing(hash TEXT PRIMARY KEY, wall_s REAL, started_utc TEXT, finished_utc TEXT,
  worker TEXT, timing_json TEXT, checksum TEXT);
CREATE TABLE IF NOT EXISTS claims(hash TEXT PRIMARY KEY, host TEXT NOT NULL, pid INTEGER NOT NULL, pid_start TEXT NOT NULL,
  claimed_utc TEXT NOT NULL, lease_until REAL NOT NULL);
)sql";
// The tables a study database has (claims is added by schema 2 and not required to read).
constexpr std::array<const char*, 5> kContentTables = {"meta", "cases", "scalars", "curves", "timing"};
constexpr std::array<const char*, 4> kChecksummedTables = {"cases", "scalars", "curves", "timing"};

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
// The kCaseColumns from column c0 on, all but the status (column c0 + 5): it is parsed only once
// the row's checksum is verified, so that a damaged status is reported as damage.
void read_case_columns(const Statement& s, int c0, CaseRecord& r) {
  r.position = s.integer(c0);
  r.label = s.text(c0 + 1);
  r.scenario = s.text(c0 + 2);
  r.inputs_json = s.text(c0 + 3);
  r.args_json = s.text(c0 + 4);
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

std::string hex(std::uint64_t h) { return fmt::format("{:016x}", h); }
std::string real_text(double v) { return fmt::format("{:.17g}", v); }

// The checksum of a row: FNV-1a 64 over its columns (as text, numbers as stored), in hex.
std::string checksum_of(std::initializer_list<std::string_view> columns) {
  Fnv f;
  for (std::string_view v : columns) f.feed(v);
  return hex(f.h);
}
std::string case_checksum(const CaseRecord& r, const std::string& status) {
  return checksum_of({r.hash, std::to_string(r.position), r.label, r.scenario, r.inputs_json, r.args_json, status,
                      std::to_string(r.exit_code), r.message, r.summary_json, r.erythro_version});
}
std::string scalar_checksum(const std::string& hash, const std::string& key, double value) {
  return checksum_of({hash, key, real_text(value)});
}
std::string curve_checksum(const std::string& hash, const std::string& name, const std::string& csv) {
  return checksum_of({hash, name, csv});
}
std::string timing_checksum(const CaseRecord& r) {
  return checksum_of({r.hash, real_text(r.wall_s), r.started_utc, r.finished_utc, r.worker, r.timing_json});
}

// "file:" URI of a path (percent-encoding what is not a plain path character).
std::string file_uri(const std::filesystem::path& p) {
  const std::string s = std::filesystem::absolute(p).string();
  std::string out = "file:";
  for (unsigned char c : s) {
    if (std::isalnum(c) || c == '/' || c == '-' || c == '_' || c == '.' || c == '~') out += static_cast<char>(c);
    else out += fmt::format("%{:02X}", static_cast<unsigned>(c));
  }
  return out;
}

std::string utc_text(std::time_t t) {
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::string host_name() {
  char buf[256] = {};
  if (gethostname(buf, sizeof buf - 1) != 0) return "localhost";
  return buf;
}

// State (field 3) and start time (field 22) of /proc/<pid>/stat; false when it cannot be read.
bool process_stat(const std::string& pid, char& state, std::string& start) {
  std::ifstream in("/proc/" + pid + "/stat");
  std::string text;
  if (!in || !std::getline(in, text)) return false;
  const std::size_t paren = text.rfind(')');
  if (paren == std::string::npos) return false;
  std::istringstream fields(text.substr(paren + 1));
  std::vector<std::string> f;
  for (std::string w; fields >> w;) f.push_back(w);
  if (f.size() < 20) return false;
  state = f[0].empty() ? '?' : f[0][0];
  start = f[19];
  return true;
}

constexpr const char* kWhatToDo =
    "remove the database (and its -wal, -shm files) and run `erythro sweep` again, which recomputes every case, or "
    "restore it from a copy";

}  // namespace

ClaimOwner this_process() {
  ClaimOwner o;
  o.host = host_name();
  o.pid = static_cast<long>(getpid());
  char state = 0;
  if (!process_stat("self", state, o.pid_start)) o.pid_start.clear();
  return o;
}

double unix_now() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

bool claim_is_live(const CaseClaim& c, double now_unix) {
  if (c.owner.host != host_name()) return c.lease_until > now_unix;
  if (c.owner.pid <= 0) return false;
  if (kill(static_cast<pid_t>(c.owner.pid), 0) != 0 && errno == ESRCH) return false;
  char state = 0;
  std::string start;
  if (process_stat(std::to_string(c.owner.pid), state, start)) {
    if (state == 'Z' || state == 'X') return false;                      // dead, not reaped yet
    if (!c.owner.pid_start.empty() && start != c.owner.pid_start) return false;  // the pid was reused
  }
  return true;
}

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

ResultsDatabase::ResultsDatabase(const std::filesystem::path& path, Mode mode) : path_(path), mode_(mode) {
  try {
    open_checked();
  } catch (...) {
    sqlite3_close(db_);  // the destructor does not run for a constructor that throws
    db_ = nullptr;
    throw;
  }
}

void ResultsDatabase::open_checked() {
  const std::filesystem::path& path = path_;
  if (mode_ == Mode::ReadOnly) {
    if (!std::filesystem::is_regular_file(path))
      throw InputError("study database", path.string(), "an existing erythro study database (the .sqlite of a swept study)");
    open(file_uri(path) + "?mode=ro", SQLITE_OPEN_READONLY | SQLITE_OPEN_URI);
    // A WAL database whose -shm cannot be created or used (read-only directory): with no -wal
    // file, or an empty one, there is nothing but the file to read, so it is read as immutable.
    const int rc = sqlite3_exec(db_, "SELECT count(*) FROM sqlite_master", nullptr, nullptr, nullptr);
    const int primary = rc & 0xff;
    std::error_code ec;
    const auto wal_size = std::filesystem::file_size(path.string() + "-wal", ec);
    if ((primary == SQLITE_CANTOPEN || primary == SQLITE_READONLY) && (ec || wal_size == 0)) {
      sqlite3_close(db_);
      db_ = nullptr;
      open(file_uri(path) + "?mode=ro&immutable=1", SQLITE_OPEN_READONLY | SQLITE_OPEN_URI);
    }
    check_integrity();
    check_tables(false);
    for (const char* t : kChecksummedTables) {
      Statement s(db_, fmt::format("SELECT 1 FROM pragma_table_info('{}') WHERE name = 'checksum'", t).c_str(), path_);
      if (!s.step(path_)) checksums_ = false;
      else while (s.step(path_)) {}
    }
    verify_content();
    return;
  }
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  open(path.string(), SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
  check_integrity();
  check_tables(true);
  create_or_migrate();
  verify_content();
}

long ResultsDatabase::unverified_rows() const {
  long n = 0;
  for (const char* t : kChecksummedTables) {
    Statement s(db_, fmt::format("SELECT count(*) FROM {}{}", t, checksums_ ? " WHERE checksum IS NULL" : "").c_str(), path_);
    if (s.step(path_)) n += s.integer(0);
    while (s.step(path_)) {}
  }
  return n;
}

void ResultsDatabase::verify_content() const {
  (void)content_digest();  // cases, scalars, curves
  (void)read_cases();      // cases and timing
}

void ResultsDatabase::open(const std::string& uri, int flags) {
  if (sqlite3_open_v2(uri.c_str(), &db_, flags, nullptr) != SQLITE_OK) {
    const std::string msg = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw Error(fmt::format("results database {}: cannot open: {}", path_.string(), msg));
  }
  // Writers wait for each other (BEGIN IMMEDIATE and every write) instead of failing at once.
  sqlite3_busy_timeout(db_, 60000);
}

void ResultsDatabase::check_integrity() {
  sqlite3_stmt* st = nullptr;
  int rc = sqlite3_prepare_v2(db_, "PRAGMA quick_check(5)", -1, &st, nullptr);
  std::vector<std::string> problems;
  if (rc == SQLITE_OK)
    while ((rc = sqlite3_step(st)) == SQLITE_ROW) {
      const unsigned char* t = sqlite3_column_text(st, 0);
        std::istringstream lines(t ? reinterpret_cast<const char*>(t) : "");
      for (std::string line; std::getline(lines, line);)
        if (line != "ok" && line.rfind("*** in database", 0) != 0) problems.push_back(line);
    }
  const std::string msg = sqlite3_errmsg(db_);
  sqlite3_finalize(st);
  const int primary = rc & 0xff;
  if (primary == SQLITE_NOTADB)
    throw InputError("study database", path_.string(),
                     "not an erythro study database (not an SQLite file: " + msg + "); give the .sqlite that `erythro sweep` wrote");
  if (primary == SQLITE_CORRUPT)
    throw DamagedDatabaseError(fmt::format("results database {} is damaged (SQLite: {}): {}", path_.string(), msg, kWhatToDo));
  if (rc != SQLITE_DONE && rc != SQLITE_OK)
    throw Error(fmt::format("results database {}: cannot read: {}", path_.string(), msg));
  if (!problems.empty())
    throw DamagedDatabaseError(fmt::format("results database {} is damaged (SQLite quick_check: {}): {}", path_.string(),
                                           fmt::join(problems, "; "), kWhatToDo));
}

void ResultsDatabase::check_tables(bool allow_empty) const {
  std::set<std::string> tables;
  {
    Statement s(db_, "SELECT name FROM sqlite_master WHERE type = 'table'", path_);
    while (s.step(path_)) tables.insert(s.text(0));
  }
  if (allow_empty && tables.empty()) return;  // a new database
  for (const char* t : kContentTables)
    if (!tables.count(t))
      throw InputError("study database", path_.string(),
                       fmt::format("not an erythro study database (no table {}); give the .sqlite that `erythro sweep` or "
                                   "`erythro calibrate` wrote",
                                   t));
}

void ResultsDatabase::create_or_migrate() {
  // Switching to WAL needs the file to itself and SQLite does not wait for that (no busy
  // handler): with another process reading it (a concurrent sweep opening the same new
  // database) it is retried until the busy timeout.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  for (;;) {
    std::string mode;
    char* err = nullptr;
    const int rc = sqlite3_exec(
        db_, "PRAGMA journal_mode = WAL",
        [](void* out, int n, char** values, char**) {
          if (n > 0 && values[0]) *static_cast<std::string*>(out) = values[0];
          return 0;
        },
        &mode, &err);
    const std::string msg = err ? err : "";
    sqlite3_free(err);
    if (rc == SQLITE_OK && mode == "wal") break;
    const bool busy = (rc & 0xff) == SQLITE_BUSY || (rc & 0xff) == SQLITE_LOCKED || (rc == SQLITE_OK && mode != "wal");
    if (!busy || std::chrono::steady_clock::now() > deadline)
      throw Error(fmt::format("results database {}: cannot switch to WAL mode: {}", path_.string(),
                              msg.empty() ? "journal_mode " + mode : msg));
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  exec("PRAGMA synchronous = FULL");
  exec("BEGIN IMMEDIATE");
  try {
    exec(kSchema);
    // Schema 1 (no checksums): the columns are added; the rows stored before stay unverified.
    for (const char* t : kChecksummedTables) {
      bool has = false;
      {
        Statement s(db_, fmt::format("SELECT 1 FROM pragma_table_info('{}') WHERE name = 'checksum'", t).c_str(), path_);
        while (s.step(path_)) has = true;
      }
      if (!has) exec(fmt::format("ALTER TABLE {} ADD COLUMN checksum TEXT", t).c_str());
    }
    set_meta("schema_version", std::to_string(kSchemaVersion));
    exec("COMMIT");
  } catch (...) {
    sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
}

void ResultsDatabase::verify(const std::string& table, const std::string& hash, const std::string& what,
                             const std::string& stored, const std::string& computed) const {
  if (stored.empty()) return;  // stored before schema 2: unverified (unverified_rows())
  if (stored == computed) return;
  throw DamagedDatabaseError(fmt::format(
      "results database {} is damaged: case {}{}: its row in table {} does not match the checksum stored with it "
      "(the file was changed outside erythro or by a disk fault); {}",
      path_.string(), hash, what.empty() ? "" : " (" + what + ")", table, kWhatToDo));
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
  if (s.step(path_)) {
    std::string v = s.text(0);
    while (s.step(path_)) {}
    return v;
  }
  return std::nullopt;
}

void ResultsDatabase::store(const CaseRecord& r) {
  exec("BEGIN IMMEDIATE");
  try {
    for (const char* sql : {"DELETE FROM scalars WHERE hash = ?", "DELETE FROM curves WHERE hash = ?", "DELETE FROM claims WHERE hash = ?"}) {
      Statement d(db_, sql, path_);
      d.bind(1, r.hash);
      d.step(path_);
    }
    {
      Statement s(db_,
                  "INSERT OR REPLACE INTO cases(hash, position, label, scenario, inputs_json, args_json, status, "
                  "exit_code, message, summary_json, erythro_version, checksum) VALUES(?,?,?,?,?,?,?,?,?,?,?,?)",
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
      s.bind(12, case_checksum(r, to_string(r.status)));
      s.step(path_);
    }
    if (!r.summary_json.empty()) {
      // Scalars from the stored (timing-free) summary.
      const SplitSummary sp = split_summary(r.summary_json);
      Statement s(db_, "INSERT INTO scalars(hash, key, value, checksum) VALUES(?,?,?,?)", path_);
      for (const auto& [k, v] : sp.scalars) {
        s.bind(1, r.hash);
        s.bind(2, k);
        s.bind(3, v);
        s.bind(4, scalar_checksum(r.hash, k, v));
        s.step(path_);
      }
    }
    {
      Statement s(db_, "INSERT INTO curves(hash, name, csv, checksum) VALUES(?,?,?,?)", path_);
      for (const auto& [name, csv] : r.curves) {
        s.bind(1, r.hash);
        s.bind(2, name);
        s.bind(3, csv);
        s.bind(4, curve_checksum(r.hash, name, csv));
        s.step(path_);
      }
    }
    {
      Statement s(db_,
                  "INSERT OR REPLACE INTO timing(hash, wall_s, started_utc, finished_utc, worker, timing_json, checksum) "
                  "VALUES(?,?,?,?,?,?,?)",
                  path_);
      s.bind(1, r.hash);
      s.bind(2, r.wall_s);
      s.bind(3, r.started_utc);
      s.bind(4, r.finished_utc);
      s.bind(5, r.worker);
      s.bind(6, r.timing_json);
      s.bind(7, timing_checksum(r));
      s.step(path_);
    }
    exec("COMMIT");
  } catch (...) {
    sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
}

ClaimResult ResultsDatabase::claim(const std::string& hash, const std::set<CaseStatus>& retry, double lease_s,
                                   CaseClaim* holder) {
  const ClaimOwner me = this_process();
  const double now = unix_now();
  exec("BEGIN IMMEDIATE");
  try {
    ClaimResult result = ClaimResult::Claimed;
    {
      Statement s(db_, "SELECT status FROM cases WHERE hash = ?", path_);
      s.bind(1, hash);
      if (s.step(path_)) {
        if (!retry.count(case_status_from_string(s.text(0)))) result = ClaimResult::Stored;
        while (s.step(path_)) {}
      }
    }
    if (result == ClaimResult::Claimed) {
      Statement s(db_, "SELECT host, pid, pid_start, claimed_utc, lease_until FROM claims WHERE hash = ?", path_);
      s.bind(1, hash);
      if (s.step(path_)) {
        CaseClaim c{hash, ClaimOwner{s.text(0), s.integer(1), s.text(2)}, s.text(3), s.number(4)};
        while (s.step(path_)) {}
        if (!(c.owner == me) && claim_is_live(c, now)) {
          result = ClaimResult::Busy;
          if (holder) *holder = c;
        }
      }
    }
    if (result == ClaimResult::Claimed) {
      Statement s(db_,
                  "INSERT OR REPLACE INTO claims(hash, host, pid, pid_start, claimed_utc, lease_until) VALUES(?,?,?,?,?,?)",
                  path_);
      s.bind(1, hash);
      s.bind(2, me.host);
      s.bind(3, me.pid);
      s.bind(4, me.pid_start);
      s.bind(5, utc_text(std::time(nullptr)));
      s.bind(6, now + lease_s);
      s.step(path_);
    }
    exec("COMMIT");
    return result;
  } catch (...) {
    sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
}

void ResultsDatabase::renew_claims(double lease_s) {
  const ClaimOwner me = this_process();
  Statement s(db_, "UPDATE claims SET lease_until = ? WHERE host = ? AND pid = ? AND pid_start = ?", path_);
  s.bind(1, unix_now() + lease_s);
  s.bind(2, me.host);
  s.bind(3, me.pid);
  s.bind(4, me.pid_start);
  s.step(path_);
}

void ResultsDatabase::release_claims() {
  const ClaimOwner me = this_process();
  Statement s(db_, "DELETE FROM claims WHERE host = ? AND pid = ? AND pid_start = ?", path_);
  s.bind(1, me.host);
  s.bind(2, me.pid);
  s.bind(3, me.pid_start);
  s.step(path_);
}

std::vector<CaseClaim> ResultsDatabase::claims() const {
  std::vector<CaseClaim> out;
  Statement s(db_, "SELECT hash, host, pid, pid_start, claimed_utc, lease_until FROM claims ORDER BY hash", path_);
  while (s.step(path_)) out.push_back(CaseClaim{s.text(0), ClaimOwner{s.text(1), s.integer(2), s.text(3)}, s.text(4), s.number(5)});
  return out;
}

std::vector<CaseRecord> ResultsDatabase::read_cases() const {
  std::vector<CaseRecord> out;
  const char* ck = checksums_ ? "c.checksum" : "NULL";
  const char* tk = checksums_ ? "t.checksum" : "NULL";
  const std::string sql = fmt::format(
      "SELECT c.hash, c.position, c.label, c.scenario, c.inputs_json, c.args_json, c.status, c.exit_code, "
      "c.message, c.summary_json, c.erythro_version, t.wall_s, t.started_utc, t.finished_utc, t.worker, "
      "t.timing_json, {}, t.hash, {} FROM cases c LEFT JOIN timing t ON t.hash = c.hash ORDER BY c.position, c.hash",
      ck, tk);
  Statement s(db_, sql.c_str(), path_);
  while (s.step(path_)) {
    CaseRecord r;
    r.hash = s.text(0);
    read_case_columns(s, 1, r);
    verify("cases", r.hash, r.label, s.text(16), case_checksum(r, s.text(6)));
    r.status = case_status_from_string(s.text(6));
    r.wall_s = s.number(11);
    r.started_utc = s.text(12);
    r.finished_utc = s.text(13);
    r.worker = s.text(14);
    r.timing_json = s.text(15);
    if (!s.text(17).empty()) verify("timing", r.hash, r.label, s.text(18), timing_checksum(r));
    out.push_back(std::move(r));
  }
  return out;
}

std::map<std::string, CaseStatus> ResultsDatabase::finished() const {
  std::map<std::string, CaseStatus> out;
  for (const CaseRecord& r : read_cases()) out[r.hash] = r.status;
  return out;
}

std::vector<CaseRecord> ResultsDatabase::cases(bool with_curves) const {
  std::vector<CaseRecord> out = read_cases();
  if (with_curves) {
    const std::string sql =
        fmt::format("SELECT name, csv, {} FROM curves WHERE hash = ? ORDER BY name", checksums_ ? "checksum" : "NULL");
    Statement c(db_, sql.c_str(), path_);
    for (CaseRecord& r : out) {
      c.bind(1, r.hash);
      while (c.step(path_)) {
        const std::string name = c.text(0), csv = c.text(1);
        verify("curves", r.hash, r.label + ", " + name, c.text(2), curve_checksum(r.hash, name, csv));
        r.curves[name] = csv;
      }
    }
  }
  return out;
}

std::optional<CaseRecord> ResultsDatabase::find(const std::string& hash) const {
  const std::string sql = fmt::format("SELECT {}, {} FROM cases WHERE hash = ?", kCaseColumns, checksums_ ? "checksum" : "NULL");
  Statement s(db_, sql.c_str(), path_);
  s.bind(1, hash);
  if (!s.step(path_)) return std::nullopt;
  CaseRecord r;
  r.hash = hash;
  read_case_columns(s, 0, r);
  verify("cases", hash, r.label, s.text(10), case_checksum(r, s.text(5)));
  r.status = case_status_from_string(s.text(5));
  while (s.step(path_)) {}
  const std::string csql =
      fmt::format("SELECT name, csv, {} FROM curves WHERE hash = ? ORDER BY name", checksums_ ? "checksum" : "NULL");
  Statement c(db_, csql.c_str(), path_);
  c.bind(1, hash);
  while (c.step(path_)) {
    const std::string name = c.text(0), csv = c.text(1);
    verify("curves", hash, r.label + ", " + name, c.text(2), curve_checksum(hash, name, csv));
    r.curves[name] = csv;
  }
  return r;
}

std::map<std::string, std::map<std::string, double>> ResultsDatabase::scalars() const {
  std::map<std::string, std::map<std::string, double>> out;
  const std::string sql = fmt::format("SELECT hash, key, value, {} FROM scalars", checksums_ ? "checksum" : "NULL");
  Statement s(db_, sql.c_str(), path_);
  while (s.step(path_)) {
    const std::string hash = s.text(0), key = s.text(1);
    const double v = s.number(2);
    verify("scalars", hash, key, s.text(3), scalar_checksum(hash, key, v));
    out[hash][key] = v;
  }
  return out;
}

std::string ResultsDatabase::content_digest() const {
  Fnv f;
  std::map<std::string, std::string> labels;  // hash -> label, for the messages
  const auto what = [&labels](const std::string& hash, const std::string& item) {
    const auto it = labels.find(hash);
    return it == labels.end() ? item : it->second + ", " + item;
  };
  const char* ck = checksums_ ? "checksum" : "NULL";
  {
    const std::string sql = fmt::format(
        "SELECT hash, position, label, scenario, inputs_json, args_json, status, exit_code, message, "
        "summary_json, erythro_version, {} FROM cases ORDER BY hash",
        ck);
    Statement s(db_, sql.c_str(), path_);
    while (s.step(path_)) {
      for (int i = 0; i < 11; ++i) f.feed(s.text(i));
      verify("cases", s.text(0), s.text(2), s.text(11),
             checksum_of({s.text(0), s.text(1), s.text(2), s.text(3), s.text(4), s.text(5), s.text(6), s.text(7), s.text(8),
                          s.text(9), s.text(10)}));
      labels[s.text(0)] = s.text(2);
    }
  }
  {
    const std::string sql = fmt::format("SELECT hash, key, quote(value), value, {} FROM scalars ORDER BY hash, key", ck);
    Statement s(db_, sql.c_str(), path_);
    while (s.step(path_)) {
      for (int i = 0; i < 3; ++i) f.feed(s.text(i));
      verify("scalars", s.text(0), what(s.text(0), s.text(1)), s.text(4), scalar_checksum(s.text(0), s.text(1), s.number(3)));
    }
  }
  {
    const std::string sql = fmt::format("SELECT hash, name, csv, {} FROM curves ORDER BY hash, name", ck);
    Statement s(db_, sql.c_str(), path_);
    while (s.step(path_)) {
      for (int i = 0; i < 3; ++i) f.feed(s.text(i));
      verify("curves", s.text(0), what(s.text(0), s.text(1)), s.text(3), curve_checksum(s.text(0), s.text(1), s.text(2)));
    }
  }
  return fmt::format("{:016x}", f.h);
}

}  // namespace erythro
