// SVG -> PNG with librsvg and cairo (see io/svg_to_png.hpp).
#include "erythro/io/svg_to_png.hpp"

#include <cmath>
#include <memory>

#include <cairo.h>
#include <librsvg/rsvg.h>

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

cairo_status_t append_to_string(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

std::string take_message(GError* error, const char* fallback) {
  std::string m = error != nullptr && error->message != nullptr ? error->message : fallback;
  if (error != nullptr) g_error_free(error);
  return m;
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
  if (cairo_surface_write_to_png_stream(surface.get(), append_to_string, &img.bytes) != CAIRO_STATUS_SUCCESS)
    throw Error("cairo could not encode the PNG");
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
