#pragma once
// Runs batches of study cases and stores each finished case in a results database at once:
// locally over the machine's cores, or, under mpirun, over every rank (rank 0 writes the
// database: the one writer). The sweep runs its study as one batch; the calibration runs one
// batch per optimiser step (the point and its finite-difference neighbours).
#include <functional>
#include <memory>
#include <vector>

#include "erythro/study/results_database.hpp"
#include "erythro/study/study_spec.hpp"

namespace erythro {

struct SweepOptions;

// A case with the study it belongs to (its scenario, case directory, timeout, keep_outputs).
struct BatchCase {
  const StudySpec* spec = nullptr;
  StudyCase c;
  long position = 0;
};

class CaseRunner {
 public:
  // Local, or MPI when launched under mpirun (and built with MPI). Under MPI every rank calls
  // it; on ranks other than 0 it serves cases until rank 0's runner is destroyed, then returns
  // nullptr (the caller has nothing more to do).
  static std::unique_ptr<CaseRunner> create(const SweepOptions& options);
  virtual ~CaseRunner() = default;
  // Runs every case of the batch, calling on_done (after storing it in db) as each finishes.
  // Each case is claimed in db before it starts (ResultsDatabase::claim): a case another live
  // process has claimed is not run but waited for, so that on return every case of the batch is
  // stored (by this process or another); a claim whose process has died (or whose lease has
  // expired, on another host) is taken over. Returns the cases another process stored.
  virtual long run(const std::vector<BatchCase>& batch, ResultsDatabase& db,
                   const std::function<void(const CaseRecord&, long running)>& on_done) = 0;
  virtual int ranks() const { return 1; }
};

// A case's description for another rank, and back (the spec's scenario, case directory,
// timeout, keep_outputs travel with it).
std::string batch_case_to_json(const BatchCase& b);
struct OwnedBatchCase {
  std::unique_ptr<StudySpec> spec;
  BatchCase b;
};
OwnedBatchCase batch_case_from_json(const std::string& text);

}  // namespace erythro
