#pragma once
// Private to src/study: what the local and the MPI sweep share.
#include <vector>

#include "erythro/study/sweep.hpp"

namespace erythro::sweep_detail {

int resolve_jobs(int jobs);  // 0 -> the machine's cores
// Records the study in the database; refuses a database that belongs to another study.
void write_study_meta(ResultsDatabase& db, const StudySpec& spec, long total);
// complete and by_status from what the database holds for the study's cases.
void finish_summary(SweepSummary& s, const ResultsDatabase& db, const std::vector<StudyCase>& cases);

}  // namespace erythro::sweep_detail
