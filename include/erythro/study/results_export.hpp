#pragma once
// What `erythro results` shows of a study's database: one CSV row per stored case, and the
// cases' curves as files.
#include <filesystem>
#include <string>
#include <vector>

#include "erythro/study/results_database.hpp"

namespace erythro {

// CSV text: position, hash, status, exit_code, label, then one column per input parameter
// ("in:<key>", the value as given, units included), one per summary number (its dotted path,
// whose name carries its unit, e.g. "force_200nm_nN"; union over the cases, sorted), then
// wall_s, worker and message. Text cells are quoted when they hold a comma, quote or newline.
// `columns` (optional) keeps only those summary numbers, in that order.
std::string results_csv(const ResultsDatabase& db, const std::vector<std::string>& columns = {});

// Writes each case's stored CSV tables to <dir>/<hash>/<name> (atomically); returns the count.
int export_curves(const ResultsDatabase& db, const std::filesystem::path& dir);

// The summary numbers worth a glance for a scenario (used by the listing): its registry row's
// headline_columns (config/scenario_registry.hpp), e.g. indent: force_200nm_nN, height_um,
// contact_diameter_um, hertz.hertz.E_kPa; an unknown scenario gets the first row's (rest).
std::vector<std::string> headline_columns(const std::string& scenario);

}  // namespace erythro
