#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "erythro/io/svg_plot.hpp"

namespace erythro {

// A figure of a report: drawn three ways from the same data, the static SVG and PNG files
// (write_figure) and the interactive plot of report.html (Chart.js). Every label names its unit.
struct ReportFigure {
  std::string name;            // file stem, e.g. "force_depth" (-> force_depth.svg, .png)
  PlotSpec spec;               // title, axis labels, log_y, equal_aspect, size of the static files
  std::vector<PlotSeries> series;
  std::vector<std::string> categories;  // non-empty: a bar chart, series[k].y[i] for categories[i]
  std::string caption;         // what the figure shows and where its reference data come from
  std::vector<std::string> files;  // the static files, relative to the report (set by write_figure)
};

// A table shown as is (e.g. erythro validate's), cells strings or numbers; status_column >= 0
// marks the column whose "pass"/"fail" cells are coloured.
struct ReportTable {
  std::string title, caption;
  std::vector<std::string> columns;
  std::vector<std::vector<nlohmann::ordered_json>> rows;  // rows[i].size() == columns.size()
  int status_column = -1;
  int note_columns = 0;  // the last columns hold long notes (sources, bases): drawn small
};

// The shapes of a run for the 3D view: frames (rest, each loading step) of one mesh (3D: its
// triangles; 2D: a ring, particle i linked to i + 1) or each with its own (a refined rest run),
// per-particle fields per frame.
struct ReportSphere {
  double center[3] = {0, 0, 0};  // um
  double radius = 0;             // um
  std::string color = "#888888";
  std::string label;
};
struct ReportFrame {
  std::string label;               // e.g. "depth 100 nm"
  std::vector<double> positions;   // 3 per particle, um (2D rings: z = 0)
  std::vector<ReportSphere> spheres;  // probe, beads
  std::vector<int> triangles;      // 3D, when this frame has its own mesh (refinement); else shared
};
struct ReportField {
  std::string name, unit;                  // e.g. "displacement", "um"
  std::vector<std::vector<double>> values;  // [frame][particle]
};
struct ReportShapes {
  int dim = 3;
  std::vector<int> triangles;  // 3D: 3 particle indices per triangle, outward order (shared)
  std::vector<ReportFrame> frames;
  std::vector<ReportField> fields;
  std::string title;
};

// Everything report.html shows.
struct RunReport {
  std::string title, subtitle;
  nlohmann::ordered_json settings = nlohmann::ordered_json::object();  // the run's inputs
  nlohmann::ordered_json summary = nlohmann::ordered_json::object();   // summary.json's content
  std::vector<ReportTable> tables;
  std::vector<ReportFigure> figures;
  ReportShapes shapes;  // shown when it has frames
};

// The colour of the k-th series of a figure (matplotlib's "tab10" order, cycled).
const char* series_colour(std::size_t k);

// One series per energy term against x, for a log-axis figure: series t is labels[t] with the
// points (x[k], energies_pN_um[k][t] converted to J), coloured series_colour(t).
std::vector<PlotSeries> energy_term_series(const std::vector<std::string>& labels, const std::vector<double>& x,
                                           const std::vector<std::vector<double>>& energies_pN_um);

// Writes figure.name.svg and figure.name.png into dir, and returns the figure with `files` set to
// those names (relative to dir), ready for RunReport::figures. Bar charts when categories is set.
ReportFigure write_figure(const std::filesystem::path& dir, ReportFigure figure);

// write_figure for each figure, the pictures rasterised on up to `threads` threads side by side
// (0: the machine's cores) and the files then written in order on the calling thread (so that a
// DeferredFlush there covers them). Returns the figures in their order, `files` set. The same
// files as one write_figure after another; for a report of many figures (erythro validate's ~35)
// whose writer has the cores to itself. Throws the first figure's error, writing no file, when one
// cannot be drawn.
std::vector<ReportFigure> write_figures(const std::filesystem::path& dir, std::vector<ReportFigure> figures, int threads = 0);

// The report as the JSON the page reads (schema at the top of web/src/report.js). Throws
// erythro::Error when the report is inconsistent (array sizes, indices), so no broken page is
// written.
nlohmann::ordered_json report_json(const RunReport& report);

// The whole page: style, data, script; opens offline from a file (no network).
std::string report_html(const RunReport& report);

// report_html written atomically to path.
void write_report_html(const std::filesystem::path& path, const RunReport& report);

}  // namespace erythro
