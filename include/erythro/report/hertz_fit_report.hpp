#pragma once
// The figures and report.html of `erythro hertz-fit CURVE --out DIR`: the curve with every fitted
// Hertz-family model (fits.svg/.png) and each model's residuals (residuals.svg/.png), and the fits
// as a table.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "erythro/analysis/hertz.hpp"

namespace erythro {

struct HertzFitReport {
  std::string curve;                        // the file fitted (the report's title)
  std::string depth_column, force_column;   // as read
  std::vector<double> depths_um, forces_pN; // the whole curve
  std::vector<HertzFit> fits;               // each over its own depth range (fit.depth_min_um .. max)
  nlohmann::ordered_json summary;           // fit.json's content, shown in the report
};

// Writes fits.svg/.png, residuals.svg/.png and report.html into dir (created if missing).
void write_hertz_fit_report(const std::filesystem::path& dir, const HertzFitReport& report);

}  // namespace erythro
