#pragma once
// Runs a study: the cases not yet in its results database, in parallel over the machine's cores
// or over the ranks of an MPI job (run_sweep, through CaseRunner), storing each finished case at once.
// A rerun skips every stored case (whatever its status, unless retried) and runs the rest, so a
// sweep killed at any moment resumes losing only the cases that were in flight.
#include <filesystem>
#include <functional>
#include <map>
#include <set>
#include <string>

#include "erythro/study/results_database.hpp"
#include "erythro/study/study_spec.hpp"

namespace erythro {

struct SweepProgress {
  long total = 0;      // cases of the study
  long skipped = 0;    // already stored when the sweep started
  long finished = 0;   // finished by this sweep
  long running = 0;
  long failed = 0;     // finished by this sweep with a status other than ok
  double elapsed_s = 0;
  const CaseRecord* last = nullptr;  // the case just finished (nullptr at start)
};

struct SweepOptions {
  std::filesystem::path executable;   // the erythro binary that runs each case (required)
  int jobs = 0;                       // concurrent cases (per rank under MPI); 0 = the machine's cores
  std::set<CaseStatus> retry;         // stored statuses to run again (e.g. error, timeout)
  long max_cases = -1;                // stop after starting this many cases (-1 = all): a partial sweep
  std::function<void(const SweepProgress&)> progress;  // after every finished case
  // Messages about other processes' work (cases claimed by another sweep of the same study that
  // this one waits for or takes over); none when unset.
  std::function<void(const std::string&)> log;
  void validate() const;              // throws InputError naming the field
};

struct SweepSummary {
  long total = 0, skipped = 0, ran = 0;
  long by_others = 0;     // cases another process (a concurrent sweep of the study) stored meanwhile
  std::map<CaseStatus, long> by_status;  // of the cases this sweep ran
  double wall_s = 0;
  int ranks = 1;
  int rank = 0;           // this process's rank (the summary's counts are rank 0's)
  std::filesystem::path database;
  bool all_ok() const;  // every case of the study stored with status ok
  bool complete = false;  // every case of the study is stored
};

// Runs the study's pending cases (locally, or under mpirun over every rank: CaseRunner) and
// writes the study's metadata (name, scenario, study file) to its database. Under MPI every rank
// calls it; ranks other than 0 return a summary with rank != 0 and no counts.
SweepSummary run_sweep(const StudySpec& spec, const SweepOptions& options);

// True when this process was started by mpirun/mpiexec (OpenMPI or PMI environment) and erythro
// was built with MPI.
bool mpi_launched();
bool built_with_mpi();

// The pending cases of a study against a database: positions in spec.expand() order.
std::vector<long> pending_cases(const std::vector<StudyCase>& cases, const std::map<std::string, CaseStatus>& stored,
                                const std::set<CaseStatus>& retry);

}  // namespace erythro
