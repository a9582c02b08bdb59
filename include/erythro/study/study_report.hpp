#pragma once
// A study's report: report.html with one bar chart per summary number (the thesis's parametric
// bar charts, e.g. Figs. 4.9, 4.10, 6.9: one bar per case; and, when the study has a base case,
// the change from it in percent), the cases' table, and the study file. Implementation:
// src/study/study_report.cpp.
#include <filesystem>
#include <string>
#include <vector>

#include "erythro/study/results_database.hpp"

namespace erythro {

// Writes report.html and the figures (<column>.svg, .png; <column>_change.svg, .png) into dir
// (created). columns: summary numbers by dotted path; empty = headline_columns(scenario).
// Returns the path of report.html.
std::filesystem::path write_study_report(const ResultsDatabase& db, const std::filesystem::path& dir,
                                         const std::vector<std::string>& columns = {});

}  // namespace erythro
