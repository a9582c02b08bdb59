#pragma once
// The results of a study in an embedded SQLite database (one file, by default
// <study dir>/<study name>.sqlite). A case's row is written in one transaction when the case has
// finished, so a sweep killed at any moment (kill -9 included) loses at most the cases in flight.
//
// Tables:
//   meta(key, value)                     study name, scenario, study file text, schema version
//   cases(hash PRIMARY KEY, position, label, scenario, inputs_json, args_json, status, exit_code,
//         message, summary_json, erythro_version)
//   scalars(hash, key, value)            every number of summary_json by its dotted path (no arrays)
//   curves(hash, name, csv)              the CSV tables the case wrote (curve.csv, profile.csv, ...)
//   timing(hash PRIMARY KEY, wall_s, started_utc, finished_utc, worker, timing_json)
//   claims(hash PRIMARY KEY, host, pid, pid_start, claimed_utc, lease_until)
//                                        the cases a sweep process is running now (see claim())
// Schema 2: every row of cases, scalars, curves and timing carries a checksum (FNV-1a 64, hex)
// of its own columns, written with it and verified on every read: a mismatch throws
// DamagedDatabaseError naming the case and the table. A schema-1 database (before checksums) is
// migrated when opened for writing (the checksum columns added, empty): its old rows are
// "unverified" (counted by unverified_rows()), rows stored afterwards are checked. Every open runs
// SQLite's `PRAGMA quick_check` and refuses a damaged file the same way.
// "Content" (content_digest, and what a resumed or MPI sweep must reproduce) is cases + scalars +
// curves; timing holds what differs between two runs of the same case (wall times, the worker,
// the summary's own timing fields, which are removed from summary_json into timing_json).
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "erythro/core/error.hpp"

struct sqlite3;

namespace erythro {

// How a case ended. Every status but "running" (never stored) is final: a rerun skips it unless
// asked to retry that status.
enum class CaseStatus { Ok, NotConverged, Diverged, Refused, Error, Timeout };
std::string to_string(CaseStatus s);
CaseStatus case_status_from_string(const std::string& s);  // throws InputError

// A finished case as stored.
struct CaseRecord {
  std::string hash;
  long position = 0;               // index in the study's expansion
  std::string label, scenario;
  std::string inputs_json;         // {"key": "value" or ["a", "b"] or true}
  std::string args_json;           // the command line, ["indent", "--preset", ...]
  CaseStatus status = CaseStatus::Error;
  int exit_code = 0;               // the case process's exit code; 128 + signal when killed
  std::string message;             // last line of the case's stderr (why it failed)
  std::string summary_json;        // summary.json without its timing fields ("" if none)
  std::string erythro_version;
  std::map<std::string, std::string> curves;  // file name -> CSV text
  // timing
  double wall_s = 0;
  std::string started_utc, finished_utc, worker;
  std::string timing_json;         // the summary's timing fields, {"path": value}
};

// A study database whose content is damaged (quick_check failed, or a row does not match its
// checksum). The message names the file, the case and the table, and says what to do.
class DamagedDatabaseError : public Error {
 public:
  using Error::Error;
};

// Who runs a case now: a sweep process, by host name, pid and the process's start time (so a
// reused pid is not taken for the claimant).
struct ClaimOwner {
  std::string host;
  long pid = 0;
  std::string pid_start;  // /proc/<pid>/stat starttime (clock ticks since boot), "" where unknown
  bool operator==(const ClaimOwner&) const = default;
};
ClaimOwner this_process();
struct CaseClaim {
  std::string hash;
  ClaimOwner owner;
  std::string claimed_utc;
  double lease_until = 0;  // Unix time (s) until which the claim holds on another host
};
// Whether a claim's owner is still at work: on this host, its process exists (kill(pid, 0) and
// the same start time, not a zombie); on another host, its lease has not expired.
bool claim_is_live(const CaseClaim& c, double now_unix);
double unix_now();

enum class ClaimResult {
  Claimed,  // this process runs the case (a claim of a dead owner or an expired lease is taken over)
  Stored,   // the case is stored with a status not to retry: nothing to do
  Busy      // another live process has claimed it
};

class ResultsDatabase {
 public:
  enum class Mode {
    ReadWrite,  // creates the file and erythro's tables when missing, migrates schema 1
    ReadOnly    // opens an existing study database without writing it (SQLite read-only; a WAL
                // database in a directory where its -shm cannot be created is opened immutable)
  };
  // Opens the database at path; throws erythro::Error naming the path, InputError (exit 2) when
  // the file is not an erythro study database, DamagedDatabaseError when quick_check fails.
  explicit ResultsDatabase(const std::filesystem::path& path, Mode mode = Mode::ReadWrite);
  ~ResultsDatabase();
  ResultsDatabase(const ResultsDatabase&) = delete;
  ResultsDatabase& operator=(const ResultsDatabase&) = delete;

  // Study metadata; set_meta replaces.
  void set_meta(const std::string& key, const std::string& value);
  std::optional<std::string> meta(const std::string& key) const;

  // Stores (or replaces) a finished case, its scalars and curves and its timing, atomically, and
  // drops its claim.
  void store(const CaseRecord& record);

  // Claims a case for this process, atomically (BEGIN IMMEDIATE): Stored when it is stored with a
  // status not in retry, Busy when another live process holds its claim, else Claimed (the
  // claim is this process's, lease_s from now). Concurrent sweeps of one study so share the work.
  ClaimResult claim(const std::string& hash, const std::set<CaseStatus>& retry, double lease_s, CaseClaim* holder = nullptr);
  // Extends the lease of this process's claims (a heartbeat); drops them (after an error).
  void renew_claims(double lease_s);
  void release_claims();
  std::vector<CaseClaim> claims() const;
  // Reads every row of the content and timing tables and checks it against its checksum (done
  // by the constructor: every command that opens a study database refuses a damaged one);
  // throws DamagedDatabaseError.
  void verify_content() const;
  // Rows that carry no checksum (stored by erythro before schema 2): not verified.
  long unverified_rows() const;
  // The hashes stored, with their status.
  std::map<std::string, CaseStatus> finished() const;
  // Every stored case, by position; with curves when asked.
  std::vector<CaseRecord> cases(bool with_curves = false) const;
  // One stored case with its curves, or nullopt.
  std::optional<CaseRecord> find(const std::string& hash) const;
  // The scalar columns of every case: hash -> (key -> value).
  std::map<std::string, std::map<std::string, double>> scalars() const;

  // A digest (FNV-1a 64, hex) of the content tables in a canonical order: equal for two runs
  // of the same study that computed the same results, whatever order and timing.
  std::string content_digest() const;

  const std::filesystem::path& path() const { return path_; }

 private:
  void exec(const char* sql) const;
  void open_checked();
  void open(const std::string& uri, int flags);
  void check_integrity();
  void check_tables(bool allow_empty) const;
  void create_or_migrate();
  void verify(const std::string& table, const std::string& hash, const std::string& what, const std::string& stored,
              const std::string& computed) const;
  std::vector<CaseRecord> read_cases() const;
  std::filesystem::path path_;
  Mode mode_ = Mode::ReadWrite;
  bool checksums_ = true;  // the tables have checksum columns
  sqlite3* db_ = nullptr;
};

// Splits a summary.json text into the summary without its timing fields (keys "wall_s",
// "*_wall_s", "evaluation_us", "*_us" and "timing", in objects and arrays) and those fields as
// {"dotted.path": value};
// and lists its numbers by dotted path (objects only, arrays skipped).
struct SplitSummary {
  std::string summary_json, timing_json;
  std::map<std::string, double> scalars;
};
SplitSummary split_summary(const std::string& summary_json);

}  // namespace erythro
