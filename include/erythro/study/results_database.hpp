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
// "Content" (content_digest, and what a resumed or MPI sweep must reproduce) is cases + scalars +
// curves; timing holds what differs between two runs of the same case (wall times, the worker,
// the summary's own timing fields, which are removed from summary_json into timing_json).
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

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

class ResultsDatabase {
 public:
  // Opens (creating when missing) the database at path; throws erythro::Error naming the path.
  explicit ResultsDatabase(const std::filesystem::path& path);
  ~ResultsDatabase();
  ResultsDatabase(const ResultsDatabase&) = delete;
  ResultsDatabase& operator=(const ResultsDatabase&) = delete;

  // Study metadata; set_meta replaces.
  void set_meta(const std::string& key, const std::string& value);
  std::optional<std::string> meta(const std::string& key) const;

  // Stores (or replaces) a finished case, its scalars and curves and its timing, atomically.
  void store(const CaseRecord& record);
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
  std::filesystem::path path_;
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
