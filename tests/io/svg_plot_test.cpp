#include "erythro/io/svg_plot.hpp"

#include <cmath>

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

namespace erythro {
namespace {

// Bars: one <rect> per finite value with the series' colour; a NaN leaves a gap.
TEST(SvgPlot, BarChartDrawsOneBarPerFiniteValue) {
  PlotSpec spec{"F7", "case", "force (pN)"};
  const std::string svg = render_bar_chart_svg(spec, {"base", "k_L=0.1", "k_L=10"},
                                               {{"F", {}, {247.4, std::nan(""), 1886}, "#123456"}, {"G", {}, {1, 2, 3}, "#654321"}});
  auto count = [&](const std::string& needle) {
    size_t n = 0;
    for (size_t p = svg.find(needle); p != std::string::npos; p = svg.find(needle, p + 1)) ++n;
    return n;
  };
  // Each series also has one legend swatch.
  EXPECT_EQ(count("fill=\"#123456\""), 2u + 1u);
  EXPECT_EQ(count("fill=\"#654321\""), 3u + 1u);
  EXPECT_NE(svg.find(">k_L=0.1</text>"), std::string::npos);
}

// The taller value gets the taller bar (heights proportional to the values on a linear axis from 0).
TEST(SvgPlot, BarHeightsAreProportionalToValues) {
  const std::string svg = render_bar_chart_svg({"t", "x", "y"}, {"a", "b"}, {{"s", {}, {1.0, 3.0}, "#aa0000"}});
  std::vector<double> heights;
  for (size_t p = svg.find("fill=\"#aa0000\""); p != std::string::npos; p = svg.find("fill=\"#aa0000\"", p + 1)) {
    const size_t r = svg.rfind("<rect", p);
    const size_t h = svg.find("height=\"", r) + 8;
    heights.push_back(std::stod(svg.substr(h)));
  }
  ASSERT_EQ(heights.size(), 3u);  // two bars, one legend swatch (height 10)
  EXPECT_NEAR(heights[1] / heights[0], 3.0, 1e-3);
}

}  // namespace
}  // namespace erythro

namespace erythro {
namespace {

// A level series is a horizontal line across each group at its value (the top of a bar of the same
// value), not a bar: the bars keep their slots and widths as without it.
TEST(SvgPlot, BarChartLevelsAreLinesAtTheirValues) {
  PlotSeries bars{"value", {}, {2.0, 4.0}, "#aa0000"};
  PlotSeries level{"experiment", {}, {4.0, 2.0}, "#00aa00"};
  level.level = true;
  level.dashed = true;
  const std::string svg = render_bar_chart_svg({"t", "x", "y"}, {"a", "b"}, {bars, level});
  const std::string plain = render_bar_chart_svg({"t", "x", "y"}, {"a", "b"}, {bars});
  auto rects = [](const std::string& s, const std::string& fill) {
    std::vector<std::pair<double, double>> out;  // (y, height)
    for (size_t p = s.find("fill=\"" + fill + "\""); p != std::string::npos; p = s.find("fill=\"" + fill + "\"", p + 1)) {
      const size_t r = s.rfind("<rect", p);
      out.push_back({std::stod(s.substr(s.find("y=\"", r) + 3)), std::stod(s.substr(s.find("height=\"", r) + 8))});
    }
    return out;
  };
  EXPECT_EQ(rects(svg, "#00aa00").size(), 0u);  // no bar, no swatch for a level
  EXPECT_EQ(rects(svg, "#aa0000"), rects(plain, "#aa0000"));
  // Level rows: category a at 4 (the top of b's bar), category b at 2 (the top of a's bar).
  std::vector<double> rows;
  for (size_t p = svg.find("stroke=\"#00aa00\""); p != std::string::npos; p = svg.find("stroke=\"#00aa00\"", p + 1)) {
    const size_t l = svg.rfind("<line", p);
    rows.push_back(std::stod(svg.substr(svg.find("y1=\"", l) + 4)));
  }
  ASSERT_EQ(rows.size(), 3u);  // two levels and the legend's line
  const auto r = rects(svg, "#aa0000");
  EXPECT_NEAR(rows[0], r[1].first, 0.01);
  EXPECT_NEAR(rows[1], r[0].first, 0.01);
  EXPECT_NE(svg.find("stroke-dasharray"), std::string::npos);
}

}  // namespace
}  // namespace erythro
