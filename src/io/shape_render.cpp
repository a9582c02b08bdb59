#include "erythro/io/shape_render.hpp"
#include "erythro/io/svg_to_png.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include <Eigen/Dense>
#include <fmt/format.h>

#include "erythro/core/error.hpp"
#include "erythro/io/atomic_file.hpp"
#include "xml_escape.hpp"

namespace erythro {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

// ---- Fixed look (see the header) ----
constexpr double kAmbient = 0.35;
constexpr double kTitleBandPx = 30, kLabelBandPx = 20, kScaleBandPx = 40;
constexpr std::array<double, 3> kUniform{200, 70, 60};  // #c8463c
constexpr std::array<double, 3> kBlue{59, 76, 192};     // #3b4cc0
constexpr std::array<double, 3> kRed{180, 4, 38};       // #b40426
constexpr std::array<double, 3> kWhite{255, 255, 255};

struct View {
  Vector3d toward, right, up;  // c, e_r, e_u
  Vector3d light;
};

View make_view(double azimuth_deg, double elevation_deg) {
  const double phi = azimuth_deg * std::numbers::pi / 180, eps = elevation_deg * std::numbers::pi / 180;
  View v;
  v.toward = Vector3d(std::cos(eps) * std::cos(phi), std::cos(eps) * std::sin(phi), std::sin(eps));
  v.right = Vector3d(-std::sin(phi), std::cos(phi), 0);
  v.up = v.toward.cross(v.right);
  v.light = (-0.3 * v.right + 0.5 * v.up + 0.8 * v.toward).normalized();
  return v;
}

std::string hex(const std::array<double, 3>& rgb) {
  auto byte = [](double x) { return static_cast<int>(std::lround(std::clamp(x, 0.0, 255.0))); };
  return fmt::format("#{:02x}{:02x}{:02x}", byte(rgb[0]), byte(rgb[1]), byte(rgb[2]));
}

std::array<double, 3> scaled(const std::array<double, 3>& rgb, double f) { return {rgb[0] * f, rgb[1] * f, rgb[2] * f}; }

// The colour map's range and lookup.
struct ColourMap {
  double lo = -1, hi = 1;
  std::array<double, 3> operator()(double value) const {
    const double t = std::clamp((2 * value - lo - hi) / (hi - lo), -1.0, 1.0);
    const std::array<double, 3>& end = t < 0 ? kBlue : kRed;
    const double a = std::abs(t);
    return {kWhite[0] + a * (end[0] - kWhite[0]), kWhite[1] + a * (end[1] - kWhite[1]), kWhite[2] + a * (end[2] - kWhite[2])};
  }
};

void validate_options(const ShapeRenderOptions& o) {
  if (!std::isfinite(o.azimuth_deg)) throw InputError("azimuth_deg", fmt::format("{}", o.azimuth_deg), "a finite angle (deg)");
  if (!(o.elevation_deg >= -90 && o.elevation_deg <= 90))
    throw InputError("elevation_deg", fmt::format("{}", o.elevation_deg), "an angle in [-90, 90] (deg)");
  if (!(o.margin_px >= 0) || !std::isfinite(o.margin_px))
    throw InputError("margin_px", fmt::format("{}", o.margin_px), "a finite width >= 0 (px)");
  if (!(o.width_px > 2 * o.margin_px))
    throw InputError("width_px", std::to_string(o.width_px), fmt::format("more than 2 margin_px = {} (px)", 2 * o.margin_px));
  const bool automatic = o.colour_min == 0 && o.colour_max == 0;
  if (!automatic && !(std::isfinite(o.colour_min) && std::isfinite(o.colour_max) && o.colour_min < o.colour_max))
    throw InputError("colour_min", fmt::format("{} (colour_max = {})", o.colour_min, o.colour_max),
                     "finite colour_min < colour_max, or both 0 for a range symmetric about 0");
}

void validate_membrane(const Membrane& m, const std::vector<double>& field) {
  if (m.dim != 2 && m.dim != 3) throw InputError("dim", std::to_string(m.dim), "2 or 3");
  if (m.positions.size() % m.dim != 0)
    throw InputError("positions", fmt::format("{} values", m.positions.size()), "a multiple of dim");
  const int n = m.num_particles();
  if (n < 3) throw InputError("positions", fmt::format("{} particles", n), "at least 3 particles");
  if (!m.positions.allFinite()) throw InputError("positions", "non-finite", "finite coordinates (um)");
  if (m.dim == 3) {
    if (!m.surface) throw MeshError("shape render: a 3D membrane needs its surface topology");
    if (m.surface->num_vertices() != n)
      throw MeshError(fmt::format("shape render: surface has {} vertices but the membrane {} particles",
                                  m.surface->num_vertices(), n));
  }
  if (!field.empty() && static_cast<int>(field.size()) != n)
    throw InputError("colour_field", fmt::format("{} values", field.size()),
                     fmt::format("empty, or one value per particle ({})", n));
  for (double v : field)
    if (!std::isfinite(v)) throw InputError("colour_field", "non-finite", "finite values");
}

ColourMap colour_map(const ShapeRenderOptions& o) {
  ColourMap map;
  if (o.colour_min == 0 && o.colour_max == 0) {
    double m = 0;
    for (double v : o.colour_field) m = std::max(m, std::abs(v));
    if (m == 0) m = 1;
    map.lo = -m;
    map.hi = m;
  } else {
    map.lo = o.colour_min;
    map.hi = o.colour_max;
  }
  return map;
}

// A shape as seen in one cell: its projected points (um, screen y up) and bounding box.
struct Projection {
  std::vector<Vector2d> points;
  Vector2d lo{0, 0}, hi{0, 0};
  double width() const { return hi.x() - lo.x(); }
  double height() const { return hi.y() - lo.y(); }
};

Projection project(const Membrane& m, const View& view) {
  Projection p;
  const int n = m.num_particles();
  p.points.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    if (m.dim == 3) {
      const Vector3d x = m.positions.segment<3>(3 * static_cast<Eigen::Index>(i));
      p.points[static_cast<std::size_t>(i)] = Vector2d(x.dot(view.right), x.dot(view.up));
    } else {
      p.points[static_cast<std::size_t>(i)] = m.positions.segment<2>(2 * static_cast<Eigen::Index>(i));
    }
  }
  p.lo = p.hi = p.points.front();
  for (const auto& q : p.points) {
    p.lo = p.lo.cwiseMin(q);
    p.hi = p.hi.cwiseMax(q);
  }
  return p;
}

struct Cell {
  const Membrane* membrane = nullptr;  // null: empty cell
  View view;
  Projection projection;
};

// Draws one shape into the cell whose drawing area centre is (cx, cy) px.
void draw_cell(std::string& svg, const Cell& cell, double scale, double cx, double cy, const ShapeRenderOptions& o,
               const ColourMap& map) {
  const Membrane& m = *cell.membrane;
  const Projection& p = cell.projection;
  const Vector2d mid = 0.5 * (p.lo + p.hi);
  auto px = [&](const Vector2d& q) { return Vector2d(cx + (q.x() - mid.x()) * scale, cy - (q.y() - mid.y()) * scale); };
  const std::vector<double>& field = o.colour_field;
  auto point_list = [&](auto begin, auto end) {
    std::string pts;
    for (auto it = begin; it != end; ++it) {
      const Vector2d s = px(p.points[static_cast<std::size_t>(*it)]);
      if (!pts.empty()) pts += ' ';
      pts += fmt::format("{:.2f},{:.2f}", s.x(), s.y());
    }
    return pts;
  };

  if (m.dim == 2) {
    std::vector<int> order(p.points.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
    svg += fmt::format("<polygon points=\"{}\" fill=\"{}\" stroke=\"#333\" stroke-width=\"1\"/>\n",
                       point_list(order.begin(), order.end()), hex(kUniform));
    if (!field.empty()) {
      const std::size_t n = p.points.size();
      for (std::size_t i = 0; i < n; ++i) {
        const std::size_t j = (i + 1) % n;
        const Vector2d a = px(p.points[i]), b = px(p.points[j]);
        svg += fmt::format("<line x1=\"{:.2f}\" y1=\"{:.2f}\" x2=\"{:.2f}\" y2=\"{:.2f}\" stroke=\"{}\" stroke-width=\"3\"/>\n",
                           a.x(), a.y(), b.x(), b.y(), hex(map(0.5 * (field[i] + field[j]))));
      }
    }
    return;
  }

  struct Face {
    double depth;
    int index;
    double brightness;
  };
  const auto& tris = m.surface->triangles();
  auto at = [&](int v) -> Vector3d { return m.positions.segment<3>(3 * static_cast<Eigen::Index>(v)); };
  std::vector<Face> faces;
  for (std::size_t t = 0; t < tris.size(); ++t) {
    const Vector3d a = at(tris[t][0]), b = at(tris[t][1]), c = at(tris[t][2]);
    const Vector3d normal = (b - a).cross(c - a);
    if (!(normal.dot(cell.view.toward) > 0)) continue;  // back-facing (or edge-on)
    const double lambert = std::max(0.0, normal.normalized().dot(cell.view.light));
    faces.push_back({(a + b + c).dot(cell.view.toward) / 3, static_cast<int>(t), kAmbient + (1 - kAmbient) * lambert});
  }
  std::stable_sort(faces.begin(), faces.end(), [](const Face& x, const Face& y) { return x.depth < y.depth; });
  for (const Face& f : faces) {
    const auto& tri = tris[static_cast<std::size_t>(f.index)];
    std::array<double, 3> base = kUniform;
    if (!field.empty())
      base = map((field[static_cast<std::size_t>(tri[0])] + field[static_cast<std::size_t>(tri[1])] +
                  field[static_cast<std::size_t>(tri[2])]) / 3);
    const std::string fill = hex(scaled(base, f.brightness));
    const std::string stroke = o.draw_edges ? "stroke=\"#333\" stroke-width=\"0.3\"" : fmt::format("stroke=\"{}\" stroke-width=\"0.6\"", fill);
    svg += fmt::format("<polygon points=\"{}\" fill=\"{}\" {} stroke-linejoin=\"round\"/>\n", point_list(tri.begin(), tri.end()),
                       fill, stroke);
  }
}

// Lays out shapes (columns) x views (rows) as described in the header and writes the file.
void render(const std::filesystem::path& path, const std::vector<std::pair<std::string, const Membrane*>>& shapes,
            bool labelled, const ShapeRenderOptions& o) {
  validate_options(o);
  for (const auto& s : shapes) validate_membrane(*s.second, o.colour_field);
  std::vector<View> views;
  if (o.top_and_side) {
    views = {make_view(o.azimuth_deg, 90), make_view(o.azimuth_deg, 0)};
  } else {
    views = {make_view(o.azimuth_deg, o.elevation_deg)};
  }
  const std::size_t cols = shapes.size(), rows = views.size();
  std::vector<Cell> cells(cols * rows);
  double w_max = 0, h_max = 0;
  for (std::size_t r = 0; r < rows; ++r)
    for (std::size_t c = 0; c < cols; ++c) {
      const Membrane& m = *shapes[c].second;
      if (m.dim == 2 && r > 0) continue;  // one view of a ring
      Cell& cell = cells[r * cols + c];
      cell.membrane = &m;
      cell.view = views[r];
      cell.projection = project(m, views[r]);
      w_max = std::max(w_max, cell.projection.width());
      h_max = std::max(h_max, cell.projection.height());
    }
  const double extent = w_max > 0 ? w_max : h_max;
  if (!(extent > 0)) throw InputError("positions", "all particles at one point", "a shape with a non-zero extent (um)");
  const double width = static_cast<double>(o.width_px);
  const double scale = (width - 2 * o.margin_px) / extent;

  std::vector<double> row_height(rows, 2 * o.margin_px);
  for (std::size_t r = 0; r < rows; ++r)
    for (std::size_t c = 0; c < cols; ++c)
      if (cells[r * cols + c].membrane)
        row_height[r] = std::max(row_height[r], cells[r * cols + c].projection.height() * scale + 2 * o.margin_px);
  const double top = (o.title.empty() ? 0.0 : kTitleBandPx) + (labelled ? kLabelBandPx : 0.0);
  double total_h = top + kScaleBandPx;
  for (double h : row_height) total_h += h;
  const double total_w = width * static_cast<double>(cols);

  std::string svg = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0:.0f}\" height=\"{1:.0f}\" viewBox=\"0 0 {0:.0f} {1:.0f}\" "
      "font-family=\"sans-serif\" font-size=\"13\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n",
      std::ceil(total_w), std::ceil(total_h));
  if (!o.title.empty())
    svg += fmt::format("<text x=\"{:.2f}\" y=\"21\" font-size=\"16\" text-anchor=\"middle\">{}</text>\n", total_w / 2,
                       io_detail::xml_escape(o.title));
  if (labelled)
    for (std::size_t c = 0; c < cols; ++c)
      svg += fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\" text-anchor=\"middle\">{}</text>\n",
                         width * (static_cast<double>(c) + 0.5), top - 5, io_detail::xml_escape(shapes[c].first));
  const ColourMap map = colour_map(o);
  double y = top;
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t c = 0; c < cols; ++c) {
      const Cell& cell = cells[r * cols + c];
      if (cell.membrane) draw_cell(svg, cell, scale, width * (static_cast<double>(c) + 0.5), y + row_height[r] / 2, o, map);
    }
    y += row_height[r];
  }

  // Scale bar: 1 um.
  const double bar_y = total_h - 14;
  svg += fmt::format("<line class=\"scale-bar\" x1=\"{:.3f}\" y1=\"{:.2f}\" x2=\"{:.3f}\" y2=\"{:.2f}\" stroke=\"black\" "
                     "stroke-width=\"3\"/>\n<text x=\"{:.2f}\" y=\"{:.2f}\" text-anchor=\"middle\">1 um</text>\n",
                     o.margin_px, bar_y, o.margin_px + scale, bar_y, o.margin_px + scale / 2, bar_y - 8);
  if (!o.colour_field.empty()) {
    const double bw = std::min(160.0, total_w / 3), bx = total_w - o.margin_px - bw - 40;
    svg += fmt::format(
        "<linearGradient id=\"colour-map\"><stop offset=\"0\" stop-color=\"{}\"/><stop offset=\"0.5\" stop-color=\"#ffffff\"/>"
        "<stop offset=\"1\" stop-color=\"{}\"/></linearGradient>\n"
        "<rect x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"10\" fill=\"url(#colour-map)\" stroke=\"#333\" stroke-width=\"0.5\"/>\n"
        "<text x=\"{:.2f}\" y=\"{:.2f}\" text-anchor=\"end\">{:.3g}</text><text x=\"{:.2f}\" y=\"{:.2f}\">{:.3g}</text>\n",
        hex(kBlue), hex(kRed), bx, bar_y - 9, bw, bx - 4, bar_y, map.lo, bx + bw + 4, bar_y, map.hi);
  }
  svg += "</svg>\n";
  write_file_atomic(path, svg);
  std::filesystem::path png = path;
  write_png_from_svg(png.replace_extension(".png"), svg, 1.5);
}

}  // namespace

void write_shape_svg(const std::filesystem::path& path, const Membrane& membrane, const ShapeRenderOptions& options) {
  render(path, {{std::string(), &membrane}}, false, options);
}

void write_shape_panel_svg(const std::filesystem::path& path, const std::vector<std::pair<std::string, Membrane>>& shapes,
                           const ShapeRenderOptions& options) {
  if (shapes.empty()) throw InputError("shapes", "an empty list", "at least one shape");
  if (!options.colour_field.empty())
    throw InputError("colour_field", fmt::format("{} values", options.colour_field.size()),
                     "empty in a panel (one per-particle field cannot colour several shapes)");
  std::vector<std::pair<std::string, const Membrane*>> refs;
  refs.reserve(shapes.size());
  for (const auto& s : shapes) refs.emplace_back(s.first, &s.second);
  render(path, refs, true, options);
}

}  // namespace erythro
