#pragma once
#include <string>
#include <vector>

namespace erythro {

// A minimal, dependency-free line plot as standalone SVG (for run outputs one can open in any
// browser). Richer interactive reports are a separate module.
struct PlotSeries {
  std::string label;
  std::vector<double> x, y;  // same length; non-finite points are skipped
  std::string color = "#1f77b4";
  bool dashed = false;
  bool points = false;  // a marker at each point (measured data)
  bool line = true;     // join the points (false: markers only)
  // Bar charts only: drawn as a level, a horizontal line across each category's group at y[i]
  // (e.g. an experiment's value and its tolerance band), not as a bar.
  bool level = false;
};

struct PlotSpec {
  std::string title, x_label, y_label;  // labels should name units, e.g. "x (um)"
  bool log_y = false;                   // log10 axis (non-positive values skipped)
  bool equal_aspect = false;            // same scale on both axes (cross-sections)
  int width = 720, height = 480;        // px
};

std::string render_line_plot_svg(const PlotSpec& spec, const std::vector<PlotSeries>& series);

// Grouped bar chart: one group per category, one bar per series (series[k].y[i] is category i's
// value; x is unused). Non-finite values leave a gap. log_y: bars from the axis' lower end.
// Series marked `level` are drawn as horizontal lines across each group instead (dashed if set).
std::string render_bar_chart_svg(const PlotSpec& spec, const std::vector<std::string>& categories,
                                 const std::vector<PlotSeries>& series);

}  // namespace erythro
