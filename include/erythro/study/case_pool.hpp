#pragma once
// Runs study cases as child processes of the erythro executable, a fixed number at a time, and
// turns each finished child into a CaseRecord. Each case runs as
//   <executable> <case.args...> --out <case dir> --quiet
// with stdout and stderr to <case dir>/stdout.txt and stderr.txt; the case directory is emptied
// first (a case left half-done by a killed sweep is redone from nothing). A child dies with its
// sweep (Linux parent-death signal), so a killed sweep leaves no case running.
#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include <sys/types.h>

#include "erythro/study/results_database.hpp"
#include "erythro/study/study_spec.hpp"

namespace erythro {

class CasePool {
 public:
  // executable: the erythro binary; slots >= 1; worker names the stored timing rows (e.g.
  // "local" or "rank 1"). A case running longer than its study's timeout_s (> 0) is killed.
  CasePool(std::filesystem::path executable, int slots, std::string worker);
  ~CasePool();  // kills what still runs
  CasePool(const CasePool&) = delete;
  CasePool& operator=(const CasePool&) = delete;

  bool has_free_slot() const { return static_cast<int>(running_.size()) < slots_; }
  // The evaluation threads each case gets (its OMP_NUM_THREADS): the machine's cores over the
  // slots, at least 1, so that the cases side by side do not oversubscribe the cores.
  int threads_per_case() const;
  int running() const { return static_cast<int>(running_.size()); }
  // Starts one case (position: its index in the study's expansion) in dir; needs a free slot.
  // spec must outlive the case.
  void start(const StudySpec& spec, const StudyCase& c, long position, const std::filesystem::path& dir);
  // The cases that have finished since the last call (waits up to wait_ms for one when none has).
  std::vector<CaseRecord> collect(int wait_ms);
  // Kills every running case (SIGKILL) and reaps it.
  void kill_all();

 private:
  struct Running {
    pid_t pid;
    std::chrono::steady_clock::time_point start;
    std::string started_utc;
    const StudySpec* spec;
    StudyCase c;
    long position;
    std::filesystem::path dir;
    bool timed_out = false;
  };
  CaseRecord finish(Running& r, int wait_status) const;

  std::filesystem::path executable_;
  int slots_;
  std::string worker_;
  std::vector<Running> running_;
};

// The current time as ISO 8601 UTC, e.g. "2026-12-15T07:30:00Z".
std::string utc_now();

// The case directory of a case: <study dir>/<study name>.runs/<hash>.
std::filesystem::path case_directory(const StudySpec& spec, const StudyCase& c);

// A record as JSON text and back (how MPI workers send results to the writer).
std::string record_to_json(const CaseRecord& r);
CaseRecord record_from_json(const std::string& text);

}  // namespace erythro
