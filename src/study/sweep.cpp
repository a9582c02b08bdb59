#include "erythro/study/sweep.hpp"

#include <chrono>
#include <cstdlib>
#include <thread>

#include <fmt/format.h>

#include "erythro/core/error.hpp"
#include "erythro/study/case_pool.hpp"
#include "erythro/study/case_runner.hpp"
#include "sweep_detail.hpp"

namespace erythro {

void SweepOptions::validate() const {
  if (executable.empty() || !std::filesystem::exists(executable))
    throw InputError("sweep executable", executable.string(), "the path of the erythro binary that runs the cases");
  if (jobs < 0) throw InputError("--jobs", std::to_string(jobs), "a number of concurrent cases >= 1 (0 = the machine's cores)");
  if (max_cases < -1 || max_cases == 0)
    throw InputError("--max-cases", std::to_string(max_cases), "a number of cases >= 1 (-1 = all)");
}

bool SweepSummary::all_ok() const {
  if (!complete) return false;
  for (const auto& [s, n] : by_status)
    if (s != CaseStatus::Ok && n > 0) return false;
  return true;
}

std::vector<long> pending_cases(const std::vector<StudyCase>& cases, const std::map<std::string, CaseStatus>& stored,
                                const std::set<CaseStatus>& retry) {
  std::vector<long> out;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const auto it = stored.find(cases[i].hash);
    if (it == stored.end() || retry.count(it->second)) out.push_back(static_cast<long>(i));
  }
  return out;
}

namespace sweep_detail {

int resolve_jobs(int jobs) {
  if (jobs > 0) return jobs;
  const unsigned hc = std::thread::hardware_concurrency();
  return hc == 0 ? 1 : static_cast<int>(hc);
}

void write_study_meta(ResultsDatabase& db, const StudySpec& spec, long total) {
  if (const auto name = db.meta("study_name"); name && *name != spec.name)
    throw InputError("study database", db.path().string(),
                     fmt::format("the database of study \"{}\", not of \"{}\": give the study its own database", *name,
                                 spec.name));
  db.set_meta("study_name", spec.name);
  db.set_meta("scenario", spec.scenario);
  db.set_meta("study_file", spec.source_text);
  db.set_meta("cases", std::to_string(total));
}

void finish_summary(SweepSummary& s, const ResultsDatabase& db, const std::vector<StudyCase>& cases) {
  const auto stored = db.finished();
  s.complete = true;
  for (const StudyCase& c : cases)
    if (!stored.count(c.hash)) s.complete = false;
  // all_ok looks at the whole study, not only this sweep's cases
  s.by_status.clear();
  for (const StudyCase& c : cases)
    if (const auto it = stored.find(c.hash); it != stored.end()) ++s.by_status[it->second];
}

}  // namespace sweep_detail

SweepSummary run_sweep(const StudySpec& spec, const SweepOptions& options) {
  options.validate();
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<StudyCase> cases = spec.expand();
  std::unique_ptr<CaseRunner> runner = CaseRunner::create(options);
  SweepSummary summary;
  if (!runner) {  // an MPI rank other than 0: it has served its cases
    summary.rank = 1;
    return summary;
  }
  summary.ranks = runner->ranks();
  ResultsDatabase db(spec.database_path());
  sweep_detail::write_study_meta(db, spec, static_cast<long>(cases.size()));
  const std::vector<long> pending = pending_cases(cases, db.finished(), options.retry);
  summary.total = static_cast<long>(cases.size());
  summary.skipped = summary.total - static_cast<long>(pending.size());
  summary.database = db.path();
  SweepProgress p;
  p.total = summary.total;
  p.skipped = summary.skipped;
  if (options.progress) options.progress(p);

  std::vector<BatchCase> batch;
  for (long i : pending) {
    if (options.max_cases > 0 && static_cast<long>(batch.size()) >= options.max_cases) break;
    batch.push_back(BatchCase{&spec, cases[static_cast<std::size_t>(i)], i});
  }
  summary.by_others = runner->run(batch, db, [&](const CaseRecord& r, long running) {
    ++summary.ran;
    ++p.finished;
    if (r.status != CaseStatus::Ok) ++p.failed;
    p.running = running;
    p.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    p.last = &r;
    if (options.progress) options.progress(p);
  });
  runner.reset();  // MPI: stops the other ranks
  sweep_detail::finish_summary(summary, db, cases);
  summary.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return summary;
}

bool mpi_launched() {
  if (!built_with_mpi()) return false;
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "MPI_LOCALNRANKS"})
    if (std::getenv(v)) return true;
  return false;
}

}  // namespace erythro
