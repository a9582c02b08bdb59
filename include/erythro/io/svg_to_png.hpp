#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace erythro {

// Rasterises an SVG document (as erythro's plots and shape pictures write them) to PNG with
// librsvg + cairo (Debian librsvg2-dev). The picture keeps the SVG's intrinsic size in px
// (width/height attributes) times `scale`, on an opaque white background.
// Implementation: src/io/svg_to_png.cpp.
struct PngImage {
  std::string bytes;  // the PNG file's content
  int width = 0, height = 0;  // px
};

// Throws erythro::Error when the SVG cannot be parsed or has no size; scale in (0, 8].
PngImage svg_to_png(std::string_view svg, double scale = 1.0);

// svg_to_png, then the PNG written atomically to `path`.
void write_png_from_svg(const std::filesystem::path& path, std::string_view svg, double scale = 1.0);

// Width and height (px) read from a PNG's IHDR chunk; {0, 0} when `bytes` is not a PNG.
std::pair<int, int> png_size(std::string_view bytes);

// Fraction of the pixels of a PNG that are not (near) white: 0 for a blank picture. Decodes with
// cairo; throws erythro::Error when `bytes` is not a PNG.
double png_ink_fraction(std::string_view bytes);

}  // namespace erythro
