#include "erythro/io/svg_to_png.hpp"

#include <gtest/gtest.h>

#include "erythro/core/error.hpp"
#include "erythro/io/svg_plot.hpp"
#include "io_test_util.hpp"

namespace erythro {
namespace {

TEST(SvgToPng, KeepsTheSvgSizeTimesTheScaleAndDrawsThePlot) {
  const std::string svg = render_line_plot_svg({"t", "x (um)", "y (um)", false, false, 400, 300}, {{"a", {0, 1, 2}, {0, 1, 0}}});
  const PngImage img = svg_to_png(svg, 1.5);
  EXPECT_EQ(img.width, 600);
  EXPECT_EQ(img.height, 450);
  EXPECT_EQ(png_size(img.bytes), std::make_pair(600, 450));
  const double ink = png_ink_fraction(img.bytes);
  EXPECT_GT(ink, 0.01);  // axes, labels and the line
  EXPECT_LT(ink, 0.5);
}

TEST(SvgToPng, AWhiteSvgGivesNoInk) {
  const PngImage img = svg_to_png(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"50\" height=\"40\"><rect width=\"100%\" height=\"100%\" fill=\"white\"/></svg>");
  EXPECT_EQ(png_size(img.bytes), std::make_pair(50, 40));
  EXPECT_EQ(png_ink_fraction(img.bytes), 0.0);
}

TEST(SvgToPng, RefusesBrokenInput) {
  EXPECT_THROW(svg_to_png("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"50\""), Error);
  EXPECT_THROW(svg_to_png("<svg/>", 0.0), Error);
  EXPECT_EQ(png_size("not a png"), std::make_pair(0, 0));
  EXPECT_THROW(png_ink_fraction("not a png at all, not even close"), Error);
}

TEST(SvgToPng, WritesTheFileAtomically) {
  const auto dir = test::scratch_dir();
  write_png_from_svg(dir / "a.png", render_line_plot_svg({"t", "x", "y"}, {{"a", {0, 1}, {0, 1}}}));
  const std::string bytes = test::read_raw(dir / "a.png");
  EXPECT_EQ(png_size(bytes), std::make_pair(720, 480));
  for (const auto& e : std::filesystem::directory_iterator(dir)) EXPECT_EQ(e.path().filename(), "a.png");  // no temporary left
}

}  // namespace
}  // namespace erythro
