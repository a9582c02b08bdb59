// SVG -> PNG with librsvg and cairo, encoded with libpng (see io/svg_to_png.hpp).
#include "erythro/io/svg_to_png.hpp"

#include <csetjmp>
#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include <cairo.h>
#include <librsvg/rsvg.h>
#include <png.h>

#include "erythro/core/error.hpp"
#include "erythro/io/atomic_file.hpp"

namespace erythro {
namespace {

struct HandleDeleter {
  void operator()(RsvgHandle* h) const { g_object_unref(h); }
};
struct SurfaceDeleter {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct ContextDeleter {
  void operator()(cairo_t* c) const { cairo_destroy(c); }
};

std::string take_message(GError* error, const char* fallback) {
  std::string m = error != nullptr && error->message != nullptr ? error->message : fallback;
  if (error != nullptr) g_error_free(error);
  return m;
}

// The PNG is encoded with libpng directly (cairo's own writer takes zlib's default level):
// opaque RGB, the Sub filter on every row, zlib level 1: less than a third of the encoding time
// for files ~1.1-1.3x the size (measured in docs/performance.md, issue 17).
constexpr int kPngZlibLevel = 1;

struct PngSink {
  std::string* out;
  bool failed = false;
};

extern "C" void png_sink_write(png_structp png, png_bytep data, png_size_t n) {
  auto* sink = static_cast<PngSink*>(png_get_io_ptr(png));
  try {
    sink->out->append(reinterpret_cast<const char*>(data), n);
  } catch (...) {
    sink->failed = true;
  }
  if (sink->failed) png_error(png, "cannot grow the PNG buffer");  // outside the handler: longjmp
}

extern "C" void png_sink_flush(png_structp) {}

// rows[y]: row y of width x 3 bytes (RGB). False on a libpng error. Nothing with a destructor
// lives between setjmp and a longjmp from libpng.
bool encode_rgb_png(PngSink* sink, png_bytep* rows, png_uint_32 width, png_uint_32 height) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (png == nullptr) return false;
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_set_write_fn(png, sink, png_sink_write, png_sink_flush);
  png_set_compression_level(png, kPngZlibLevel);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);  // one filter: no per-row trial of five
  png_set_IHDR(png, info, width, height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

struct ReadState {
  std::string_view bytes;
  std::size_t offset = 0;
};

cairo_status_t read_from_view(void* closure, unsigned char* data, unsigned int length) {
  auto* s = static_cast<ReadState*>(closure);
  if (s->offset + length > s->bytes.size()) return CAIRO_STATUS_READ_ERROR;
  for (unsigned int i = 0; i < length; ++i) data[i] = static_cast<unsigned char>(s->bytes[s->offset + i]);
  s->offset += length;
  return CAIRO_STATUS_SUCCESS;
}

}  // namespace

PngImage svg_to_png(std::string_view svg, double scale) {
  if (!(scale > 0 && scale <= 8)) throw Error("svg_to_png: scale must be in (0, 8]");
  GError* error = nullptr;
  std::unique_ptr<RsvgHandle, HandleDeleter> handle(
      rsvg_handle_new_from_data(reinterpret_cast<const guint8*>(svg.data()), svg.size(), &error));
  if (!handle) throw Error("cannot read the SVG for the PNG: " + take_message(error, "librsvg gave no reason"));
  double w = 0, h = 0;
  if (!rsvg_handle_get_intrinsic_size_in_pixels(handle.get(), &w, &h) || !(w > 0) || !(h > 0))
    throw Error("cannot make a PNG of an SVG without width and height in px");
  PngImage img;
  img.width = static_cast<int>(std::lround(w * scale));
  img.height = static_cast<int>(std::lround(h * scale));
  std::unique_ptr<cairo_surface_t, SurfaceDeleter> surface(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, img.width, img.height));
  std::unique_ptr<cairo_t, ContextDeleter> cr(cairo_create(surface.get()));
  cairo_set_source_rgb(cr.get(), 1, 1, 1);
  cairo_paint(cr.get());
  const RsvgRectangle viewport{0, 0, static_cast<double>(img.width), static_cast<double>(img.height)};
  if (!rsvg_handle_render_document(handle.get(), cr.get(), &viewport, &error))
    throw Error("cannot render the SVG to PNG: " + take_message(error, "librsvg gave no reason"));
  cairo_surface_flush(surface.get());
  // cairo's ARGB32 (native-endian words, premultiplied alpha) to RGB over the white background.
  const unsigned char* data = cairo_image_surface_get_data(surface.get());
  const int stride = cairo_image_surface_get_stride(surface.get());
  if (data == nullptr) throw Error("cairo gave no pixels for the PNG");
  const auto cols = static_cast<std::size_t>(img.width), nrows = static_cast<std::size_t>(img.height);
  std::vector<unsigned char> rgb(3 * cols * nrows);
  std::vector<png_bytep> rows(nrows);
  for (std::size_t y = 0; y < nrows; ++y) {
    rows[y] = rgb.data() + 3 * cols * y;
    const auto* px = reinterpret_cast<const std::uint32_t*>(data + static_cast<std::size_t>(stride) * y);
    for (std::size_t x = 0; x < cols; ++x) {
      const std::uint32_t v = px[x];
      const unsigned white = 255u - (v >> 24);  // premultiplied: colour + (1 - alpha) white
      rows[y][3 * x] = static_cast<unsigned char>(((v >> 16) & 0xffu) + white);
      rows[y][3 * x + 1] = static_cast<unsigned char>(((v >> 8) & 0xffu) + white);
      rows[y][3 * x + 2] = static_cast<unsigned char>((v & 0xffu) + white);
    }
  }
  PngSink sink{&img.bytes};
  if (!encode_rgb_png(&sink, rows.data(), static_cast<png_uint_32>(cols), static_cast<png_uint_32>(nrows)))
    throw Error("libpng could not encode the PNG");
  return img;
}

void write_png_from_svg(const std::filesystem::path& path, std::string_view svg, double scale) {
  write_file_atomic(path, svg_to_png(svg, scale).bytes);
}

std::pair<int, int> png_size(std::string_view b) {
  static constexpr unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (b.size() < 24) return {0, 0};
  for (int i = 0; i < 8; ++i)
    if (static_cast<unsigned char>(b[static_cast<std::size_t>(i)]) != kSignature[i]) return {0, 0};
  if (b.substr(12, 4) != "IHDR") return {0, 0};
  auto be32 = [&](std::size_t at) {
    std::uint32_t v = 0;
    for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(b[at + i]);
    return static_cast<int>(v);
  };
  return {be32(16), be32(20)};
}

double png_ink_fraction(std::string_view bytes) {
  ReadState state{bytes, 0};
  std::unique_ptr<cairo_surface_t, SurfaceDeleter> s(cairo_image_surface_create_from_png_stream(read_from_view, &state));
  if (cairo_surface_status(s.get()) != CAIRO_STATUS_SUCCESS) throw Error("not a PNG cairo can read");
  cairo_surface_flush(s.get());
  const int w = cairo_image_surface_get_width(s.get()), h = cairo_image_surface_get_height(s.get());
  const int stride = cairo_image_surface_get_stride(s.get());
  const unsigned char* data = cairo_image_surface_get_data(s.get());
  if (data == nullptr || w <= 0 || h <= 0) return 0.0;
  const cairo_format_t format = cairo_image_surface_get_format(s.get());
  long ink = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint32_t px = 0;
      for (int k = 0; k < 4; ++k) px |= static_cast<std::uint32_t>(data[y * stride + 4 * x + k]) << (8 * k);
      const unsigned r = (px >> 16) & 0xff, g = (px >> 8) & 0xff, bl = px & 0xff, a = px >> 24;
      const bool has_alpha = format == CAIRO_FORMAT_ARGB32;
      if (has_alpha && a < 16) continue;  // transparent: background
      if (r < 240 || g < 240 || bl < 240) ++ink;
    }
  return static_cast<double>(ink) / (static_cast<double>(w) * h);
}

}  // namespace erythro
