#include "erythro/report/hertz_fit_report.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "erythro/core/units.hpp"
#include "erythro/report/run_report.hpp"

namespace erythro {

void write_hertz_fit_report(const std::filesystem::path& dir, const HertzFitReport& in) {
  std::filesystem::create_directories(dir);
  RunReport report;
  report.title = "erythro hertz-fit: " + in.curve;
  report.subtitle = fmt::format("{} points; depth {}, force {}; {} model{}", in.depths_um.size(), in.depth_column,
                                in.force_column, in.fits.size(), in.fits.size() == 1 ? "" : "s");
  report.summary = in.summary;

  const double deepest = in.depths_um.empty() ? 0.0 : *std::max_element(in.depths_um.begin(), in.depths_um.end());
  ReportFigure curve{"fits", {"Force against depth, with every fitted model (legend: E in kPa)", "depth (nm)", "force (nN)"}, {}, {}, "", {}};
  PlotSeries data{"data", {}, {}, "#000000"};
  data.points = true;
  data.line = false;
  for (std::size_t i = 0; i < in.depths_um.size(); ++i) {
    data.x.push_back(in.depths_um[i] * 1e3);
    data.y.push_back(units::to_nanonewton(in.forces_pN[i]));
  }
  curve.series.push_back(data);
  ReportFigure residuals{"residuals", {"Residuals: model minus data", "depth (nm)", "model - data (nN)"}, {}, {}, "", {}};
  curve.spec.width = residuals.spec.width = 900;  // room for the legend's model names
  ReportTable table{"Fits", "Least-squares Young's modulus of each model over its depth range (src/analysis/hertz.cpp "
                            "names each formula's source).",
                    {"model", "E (kPa)", "RMS (nN)", "RMS / RMS(F)", "points", "depths (nm)"}, {}, -1, 0};
  for (std::size_t k = 0; k < in.fits.size(); ++k) {
    const HertzFit& f = in.fits[k];
    const std::string colour = series_colour(k);
    PlotSeries model{fmt::format("{}: {:.3g}", to_string(f.model), units::to_kilopascal(f.youngs_modulus)), {}, {}, colour};
    constexpr int kSamples = 100;
    for (int s = 0; s <= kSamples; ++s) {
      const double d = f.depth_min_um + (std::max(f.depth_max_um, f.depth_min_um) - f.depth_min_um) * s / kSamples;
      model.x.push_back(d * 1e3);
      model.y.push_back(units::to_nanonewton(hertz_force(f.model, f.geometry, f.youngs_modulus, d)));
    }
    curve.series.push_back(std::move(model));
    PlotSeries r{to_string(f.model), {}, {}, colour};
    r.points = true;
    for (std::size_t i = 0; i < in.depths_um.size(); ++i) {
      const double d = in.depths_um[i];
      if (d < f.depth_min_um || d > f.depth_max_um) continue;
      r.x.push_back(d * 1e3);
      r.y.push_back(units::to_nanonewton(hertz_force(f.model, f.geometry, f.youngs_modulus, d) - in.forces_pN[i]));
    }
    residuals.series.push_back(std::move(r));
    table.rows.push_back({to_string(f.model), units::to_kilopascal(f.youngs_modulus), units::to_nanonewton(f.rms_pN),
                          f.rms_relative, f.points, fmt::format("{:.1f}-{:.1f}", f.depth_min_um * 1e3, f.depth_max_um * 1e3)});
  }
  curve.caption = fmt::format("The curve ({} points to {:.1f} nm) with each model's least-squares force over its fitted range.",
                              in.depths_um.size(), deepest * 1e3);
  residuals.caption = "Each model's force minus the curve's, at the points it was fitted to.";
  report.figures.push_back(write_figure(dir, std::move(curve)));
  report.figures.push_back(write_figure(dir, std::move(residuals)));
  report.tables.push_back(std::move(table));
  write_report_html(dir / "report.html", report);
}

}  // namespace erythro
