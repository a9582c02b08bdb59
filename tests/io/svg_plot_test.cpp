#include "erythro/io/svg_plot.hpp"

#include <gtest/gtest.h>

namespace erythro {
namespace {

TEST(SvgPlot, ContainsOnePolylinePerSeriesAndEscapedLabels) {
  PlotSpec spec{"a < b", "x (um)", "y (um)", false, true};
  const std::string svg = render_line_plot_svg(spec, {{"one", {0, 1, 2}, {0, 1, 0}}, {"two & three", {0, 2}, {1, 1}, "#d62728", true}});
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  size_t count = 0;
  for (size_t p = svg.find("<polyline"); p != std::string::npos; p = svg.find("<polyline", p + 1)) ++count;
  EXPECT_EQ(count, 2u);
  EXPECT_NE(svg.find("a &lt; b"), std::string::npos);
  EXPECT_NE(svg.find("two &amp; three"), std::string::npos);
  EXPECT_NE(svg.find("stroke-dasharray"), std::string::npos);
}

TEST(SvgPlot, LogAxisSkipsNonPositiveValues) {
  PlotSpec spec{"energy", "iteration", "E (J)", true};
  const std::string svg = render_line_plot_svg(spec, {{"E", {0, 1, 2}, {1e-14, 0.0, 1e-16}}});
  // Two valid points -> two coordinate pairs in the polyline.
  const auto p = svg.find("points=\"");
  const auto q = svg.find('"', p + 8);
  const std::string pts = svg.substr(p + 8, q - p - 8);
  EXPECT_EQ(std::count(pts.begin(), pts.end(), ','), 2);
}

}  // namespace
}  // namespace erythro
