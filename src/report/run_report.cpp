// report.html and the figures' static files (see report/run_report.hpp).
#include "erythro/report/run_report.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <thread>

#include <fmt/format.h>

#include "erythro/core/error.hpp"
#include "erythro/core/units.hpp"
#include "erythro/io/atomic_file.hpp"
#include "erythro/io/run_json.hpp"
#include "erythro/io/svg_to_png.hpp"
#include "erythro/report/report_assets.hpp"
#include "../io/xml_escape.hpp"

namespace erythro {
namespace {

using nlohmann::ordered_json;

ordered_json numbers(const std::vector<double>& v) {
  ordered_json a = ordered_json::array();
  for (double x : v) a.push_back(number_or_null(x));
  return a;
}

// Per-particle field values to 6 significant digits: what a colour map can show, at a third of
// the text of full precision.
ordered_json field_numbers(const std::vector<double>& v) {
  ordered_json a = ordered_json::array();
  for (double x : v) {
    if (!std::isfinite(x) || x == 0) {
      a.push_back(number_or_null(x));
      continue;
    }
    const double scale = std::pow(10.0, 5 - std::floor(std::log10(std::abs(x))));
    a.push_back(std::round(x * scale) / scale);
  }
  return a;
}

// JSON inside <script type="application/json">: "</" would end the element early.
std::string script_safe(std::string json) {
  std::string out;
  out.reserve(json.size());
  for (std::size_t i = 0; i < json.size(); ++i) {
    if (json[i] == '<' && i + 1 < json.size() && json[i + 1] == '/') {
      out += "<\\/";
      ++i;
    } else {
      out += json[i];
    }
  }
  return out;
}

ordered_json figure_json(const ReportFigure& f) {
  ordered_json j;
  j["name"] = f.name;
  j["title"] = f.spec.title;
  j["x_label"] = f.spec.x_label;
  j["y_label"] = f.spec.y_label;
  j["log_y"] = f.spec.log_y;
  j["equal_aspect"] = f.spec.equal_aspect;
  j["kind"] = f.categories.empty() ? "line" : "bar";
  if (!f.categories.empty()) j["categories"] = f.categories;
  j["caption"] = f.caption;
  j["files"] = f.files;
  ordered_json series = ordered_json::array();
  for (const PlotSeries& s : f.series) {
    if (f.categories.empty() ? s.x.size() != s.y.size() : s.y.size() != f.categories.size())
      throw Error(fmt::format("report figure '{}', series '{}': {} x and {} y values ({} categories)", f.name, s.label, s.x.size(),
                              s.y.size(), f.categories.size()));
    ordered_json sj;
    sj["label"] = s.label;
    if (f.categories.empty()) sj["x"] = numbers(s.x);
    sj["y"] = numbers(s.y);
    sj["color"] = s.color;
    sj["dashed"] = s.dashed;
    sj["points"] = s.points;
    sj["line"] = s.line;
    if (!f.categories.empty() && s.level) sj["level"] = true;
    series.push_back(sj);
  }
  j["series"] = series;
  return j;
}

void check_triangles(const std::vector<int>& triangles, std::size_t n, const std::string& where) {
  if (triangles.empty() || triangles.size() % 3 != 0) throw Error("report shapes, " + where + ": 3 indices per triangle");
  for (int t : triangles)
    if (t < 0 || static_cast<std::size_t>(t) >= n)
      throw Error(fmt::format("report shapes, {}: triangle index {} of {} particles", where, t, n));
}

ordered_json shapes_json(const ReportShapes& s) {
  if (s.dim != 2 && s.dim != 3) throw Error(fmt::format("report shapes: dim {} (2 or 3)", s.dim));
  ordered_json j;
  j["dim"] = s.dim;
  j["title"] = s.title;
  if (s.dim == 3 && !s.triangles.empty()) j["triangles"] = s.triangles;
  ordered_json frames = ordered_json::array();
  std::vector<std::size_t> counts;
  for (const ReportFrame& f : s.frames) {
    if (f.positions.empty() || f.positions.size() % 3 != 0)
      throw Error(fmt::format("report shapes: frame '{}' has {} coordinates (3 per particle)", f.label, f.positions.size()));
    const std::size_t n = f.positions.size() / 3;
    counts.push_back(n);
    if (s.dim == 3) check_triangles(f.triangles.empty() ? s.triangles : f.triangles, n, "frame '" + f.label + "'");
    ordered_json fj;
    fj["label"] = f.label;
    ordered_json p = ordered_json::array();
    for (double x : f.positions) p.push_back(std::round(x * 1e5) / 1e5);  // 10 pm: far below any length shown
    fj["positions"] = p;
    if (!f.triangles.empty()) fj["triangles"] = f.triangles;
    if (!f.spheres.empty()) {
      ordered_json sp = ordered_json::array();
      for (const ReportSphere& b : f.spheres)
        sp.push_back({{"center", {b.center[0], b.center[1], b.center[2]}}, {"radius", b.radius}, {"color", b.color}, {"label", b.label}});
      fj["spheres"] = sp;
    }
    frames.push_back(fj);
  }
  j["frames"] = frames;
  ordered_json fields = ordered_json::array();
  for (const ReportField& f : s.fields) {
    if (f.values.size() != s.frames.size())
      throw Error(fmt::format("report field '{}': {} frames of values for {} frames", f.name, f.values.size(), s.frames.size()));
    ordered_json v = ordered_json::array();
    for (std::size_t k = 0; k < f.values.size(); ++k) {
      if (f.values[k].size() != counts[k])
        throw Error(fmt::format("report field '{}', frame {}: {} values for {} particles", f.name, k, f.values[k].size(), counts[k]));
      v.push_back(field_numbers(f.values[k]));
    }
    fields.push_back({{"name", f.name}, {"unit", f.unit}, {"values", v}});
  }
  j["fields"] = fields;
  return j;
}

}  // namespace

const char* series_colour(std::size_t k) {
  static constexpr const char* kTab10[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                                           "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};
  return kTab10[k % 10];
}

std::vector<PlotSeries> energy_term_series(const std::vector<std::string>& labels, const std::vector<double>& x,
                                           const std::vector<std::vector<double>>& energies_pN_um) {
  if (energies_pN_um.size() != x.size())
    throw Error(fmt::format("energy_term_series: {} x values and {} energy rows", x.size(), energies_pN_um.size()));
  std::vector<PlotSeries> series;
  for (std::size_t t = 0; t < labels.size(); ++t) {
    PlotSeries s{labels[t], x, {}, series_colour(t)};
    for (const std::vector<double>& row : energies_pN_um) s.y.push_back(t < row.size() ? units::to_joule(row[t]) : std::nan(""));
    series.push_back(std::move(s));
  }
  return series;
}

namespace {

constexpr double kPngScale = 1.5;

std::string figure_svg(const ReportFigure& f) {
  return f.categories.empty() ? render_line_plot_svg(f.spec, f.series) : render_bar_chart_svg(f.spec, f.categories, f.series);
}

}  // namespace

std::vector<ReportFigure> write_figures(const std::filesystem::path& dir, std::vector<ReportFigure> figures, int threads) {
  if (threads < 0) throw Error(fmt::format("write_figures: threads = {}, expected 0 (the cores) or more", threads));
  const std::size_t n = figures.size();
  std::vector<std::string> svg(n), png(n);
  std::vector<std::exception_ptr> error(n);
  // Figure i on worker i mod T: the figures are alike in cost (erythro validate's checks).
  auto draw = [&](std::size_t first, std::size_t step) {
    for (std::size_t i = first; i < n; i += step) {
      try {
        svg[i] = figure_svg(figures[i]);
        png[i] = svg_to_png(svg[i], kPngScale).bytes;
      } catch (...) {
        error[i] = std::current_exception();
      }
    }
  };
  const std::size_t cores = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t workers = std::min(n, threads == 0 ? cores : static_cast<std::size_t>(threads));
  {
    std::vector<std::jthread> pool;
    for (std::size_t t = 1; t < workers; ++t) pool.emplace_back(draw, t, workers);
    draw(0, std::max<std::size_t>(workers, 1));
  }  // joined
  for (const std::exception_ptr& e : error)
    if (e) std::rethrow_exception(e);
  for (std::size_t i = 0; i < n; ++i) {
    ReportFigure& f = figures[i];
    write_file_atomic(dir / (f.name + ".svg"), svg[i]);
    write_file_atomic(dir / (f.name + ".png"), png[i]);
    f.files = {f.name + ".svg", f.name + ".png"};
  }
  return figures;
}

ReportFigure write_figure(const std::filesystem::path& dir, ReportFigure f) {
  std::vector<ReportFigure> one;
  one.push_back(std::move(f));
  return std::move(write_figures(dir, std::move(one), 1).front());  // on this thread alone
}

ordered_json report_json(const RunReport& r) {
  ordered_json j;
  j["title"] = r.title;
  j["subtitle"] = r.subtitle;
  j["erythro_version"] = ERYTHRO_VERSION;
  ordered_json tables = ordered_json::array();
  for (const ReportTable& t : r.tables) {
    for (const auto& row : t.rows)
      if (row.size() != t.columns.size())
        throw Error(fmt::format("report table '{}': a row of {} cells for {} columns", t.title, row.size(), t.columns.size()));
    ordered_json tj;
    tj["title"] = t.title;
    tj["caption"] = t.caption;
    tj["columns"] = t.columns;
    tj["rows"] = t.rows;
    if (t.status_column >= 0) tj["status_column"] = t.status_column;
    if (t.note_columns > 0) tj["note_columns"] = t.note_columns;
    tables.push_back(tj);
  }
  j["tables"] = tables;
  ordered_json figures = ordered_json::array();
  for (const ReportFigure& f : r.figures) figures.push_back(figure_json(f));
  j["figures"] = figures;
  if (!r.shapes.frames.empty()) j["shapes"] = shapes_json(r.shapes);
  j["summary"] = r.summary;
  j["settings"] = r.settings;
  return j;
}

std::string report_html(const RunReport& r) {
  const std::string data = script_safe(report_json(r).dump());
  std::string html;
  html.reserve(data.size() + report_script().size() + 4096);
  html += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  html += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  html += "<meta name=\"generator\" content=\"erythro " ERYTHRO_VERSION "\">\n";
  html += "<title>" + io_detail::xml_escape(r.title) + "</title>\n<style>\n";
  html += report_style();
  html += "</style>\n</head>\n<body>\n<main id=\"report\"><noscript>This report draws its plots and 3D view with JavaScript; "
          "the same plots are beside it as SVG and PNG files.</noscript></main>\n";
  html += "<script type=\"application/json\" id=\"erythro-report-data\">";
  html += data;
  html += "</script>\n<script>\n";
  html += report_script();
  html += "\n</script>\n</body>\n</html>\n";
  return html;
}

void write_report_html(const std::filesystem::path& path, const RunReport& r) { write_file_atomic(path, report_html(r)); }

}  // namespace erythro
