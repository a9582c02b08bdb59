// A study's report (see study/study_report.hpp).
#include "erythro/study/study_report.hpp"

#include <cctype>
#include <cmath>
#include <map>
#include <limits>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "erythro/io/run_json.hpp"
#include "erythro/report/run_report.hpp"
#include "erythro/study/results_export.hpp"

namespace erythro {
namespace {

using nlohmann::ordered_json;

std::string file_stem(const std::string& column) {
  std::string s;
  for (char c : column) s += (std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_') ? c : '_';
  return s;
}

}  // namespace

std::filesystem::path write_study_report(const ResultsDatabase& db, const std::filesystem::path& dir, const std::vector<std::string>& columns) {
  std::filesystem::create_directories(dir);
  const std::vector<CaseRecord> cases = db.cases();
  const auto scalars = db.scalars();
  const std::string scenario = db.meta("scenario").value_or("rest");
  const std::string name = db.meta("study_name").value_or("study");
  const std::vector<std::string> cols = columns.empty() ? headline_columns(scenario) : columns;
  RunReport report;
  report.title = fmt::format("erythro study {}: {} cases of `erythro {}`", name, cases.size(), scenario);
  std::map<std::string, long> by;
  for (const CaseRecord& c : cases) ++by[to_string(c.status)];
  std::string counts;
  for (const auto& [s, n] : by) counts += fmt::format("{}{} {}", counts.empty() ? "" : ", ", n, s);
  report.subtitle = fmt::format("{} of {} cases stored ({}); database {}", cases.size(), db.meta("cases").value_or("?"), counts,
                                db.path().string());
  std::vector<std::string> labels;
  long base = -1;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    labels.push_back(cases[i].label.empty() ? "base" : cases[i].label);
    if (cases[i].label.empty() || cases[i].label == "base") base = static_cast<long>(i);
  }
  auto value = [&](const CaseRecord& c, const std::string& col) {
    const auto it = scalars.find(c.hash);
    if (it == scalars.end() || c.status == CaseStatus::Error || c.status == CaseStatus::Timeout) return std::nan("");
    const auto v = it->second.find(col);
    return v == it->second.end() ? std::nan("") : v->second;
  };
  std::size_t k = 0;
  for (const std::string& col : cols) {
    PlotSeries s{col, {}, {}, series_colour(k++)};
    for (const CaseRecord& c : cases) s.y.push_back(value(c, col));
    const int w = std::max(720, 60 + 34 * static_cast<int>(cases.size()) + 250);
    report.figures.push_back(write_figure(
        dir, {file_stem(col), {fmt::format("{}: {}", name, col), "case", col, false, false, w, 520}, {s}, labels,
              "One bar per case (the varied values label it); cases that did not finish (error, timeout) have no bar; "
              "not-converged cases are shown (see the table).",
              {}}));
    if (base >= 0 && std::isfinite(s.y[static_cast<std::size_t>(base)]) && s.y[static_cast<std::size_t>(base)] != 0) {
      const double b = s.y[static_cast<std::size_t>(base)];
      PlotSeries d{col + " change from base (%)", {}, {}, s.color};
      for (double v : s.y) d.y.push_back(100 * (v - b) / std::abs(b));
      report.figures.push_back(write_figure(
          dir, {file_stem(col) + "_change", {fmt::format("{}: {}, change from the base case", name, col), "case", "change (%)", false, false, w, 520},
                {d}, labels, fmt::format("100 x (case - base) / |base|, base = {:.6g}.", b), {}}));
    }
  }
  ReportTable t{"Cases", "", {"position", "case", "status", "wall (s)"}, {}, 2};
  for (const std::string& col : cols) t.columns.push_back(col);
  t.columns.push_back("message");
  for (std::size_t i = 0; i < cases.size(); ++i) {
    std::vector<ordered_json> row = {cases[i].position, labels[i], to_string(cases[i].status),
                                     cases[i].wall_s};
    for (const std::string& col : cols) {
      const double v = value(cases[i], col);
      row.push_back(number_or_null(v));
    }
    row.push_back(cases[i].message);
    t.rows.push_back(std::move(row));
  }
  report.tables.push_back(std::move(t));
  report.settings["study"] = name;
  report.settings["scenario"] = scenario;
  report.settings["study_file"] = db.meta("study_file").value_or("");
  report.summary["counts"] = by;
  const std::filesystem::path out = dir / "report.html";
  write_report_html(out, report);
  return out;
}

}  // namespace erythro
