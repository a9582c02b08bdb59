#include "erythro/io/shape_render.hpp"
#include "erythro/io/svg_to_png.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <regex>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/input_error.hpp"

#include "erythro/core/error.hpp"
#include "erythro/mesh/generators.hpp"
#include "io/io_test_util.hpp"

namespace erythro {
namespace {

using Eigen::Vector3d;
constexpr double kPi = std::numbers::pi;

std::size_t count(const std::string& text, const std::string& part) {
  std::size_t n = 0;
  for (auto p = text.find(part); p != std::string::npos; p = text.find(part, p + 1)) ++n;
  return n;
}

// The view frame as the header defines it: toward-viewer c and screen-right e_r.
Vector3d toward(double az_deg, double el_deg) {
  const double a = az_deg * kPi / 180, e = el_deg * kPi / 180;
  return {std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e)};
}
Vector3d right(double az_deg) {
  const double a = az_deg * kPi / 180;
  return {-std::sin(a), std::cos(a), 0};
}

Vector3d pos3(const Membrane& m, int i) { return m.positions.segment<3>(3 * i); }

int front_facing(const Membrane& m, const Vector3d& c) {
  int n = 0;
  for (const auto& t : m.surface->triangles())
    if ((pos3(m, t[1]) - pos3(m, t[0])).cross(pos3(m, t[2]) - pos3(m, t[0])).dot(c) > 0) ++n;
  return n;
}

// Extent of the projected vertices along screen x (um).
double screen_width(const Membrane& m, const Vector3d& er) {
  double lo = 1e300, hi = -1e300;
  for (int i = 0; i < m.num_particles(); ++i) {
    lo = std::min(lo, pos3(m, i).dot(er));
    hi = std::max(hi, pos3(m, i).dot(er));
  }
  return hi - lo;
}

// Length in px of the <line class="scale-bar">.
double scale_bar_px(const std::string& svg) {
  std::smatch mt;
  const std::regex re("<line class=\"scale-bar\" x1=\"([-0-9.]+)\" y1=\"[-0-9.]+\" x2=\"([-0-9.]+)\"");
  if (!std::regex_search(svg, mt, re)) return -1;
  return std::stod(mt[2].str()) - std::stod(mt[1].str());
}

void expect_well_formed(const std::string& svg) {
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  std::string tail = svg;
  while (!tail.empty() && std::isspace(static_cast<unsigned char>(tail.back()))) tail.pop_back();
  ASSERT_GE(tail.size(), 6u);
  EXPECT_EQ(tail.substr(tail.size() - 6), "</svg>");
  EXPECT_EQ(count(svg, "<svg"), 1u);
  EXPECT_EQ(count(svg, "</svg>"), 1u);
}


TEST(ShapeRender, SphereDrawsItsFrontFacingTriangles) {
  const auto dir = test::scratch_dir();
  const Membrane m = make_sphere_with_count(1922, 3.3);
  const int total = m.surface->num_triangles();
  const double views[][2] = {{30, 20}, {0, 90}, {-120, -45}, {200, 5}, {77, -90}};
  for (const auto& v : views) {
    ShapeRenderOptions o;
    o.azimuth_deg = v[0];
    o.elevation_deg = v[1];
    o.title = "sphere";
    const auto path = dir / "sphere.svg";
    write_shape_svg(path, m, o);
    const std::string svg = test::read_raw(path);
    expect_well_formed(svg);
    const int expected = front_facing(m, toward(v[0], v[1]));
    EXPECT_EQ(static_cast<int>(count(svg, "<polygon")), expected) << v[0] << " " << v[1];
    // A closed convex surface shows about half its triangles.
    EXPECT_GE(expected, 0.4 * total);
    EXPECT_LE(expected, 0.6 * total);
    EXPECT_TRUE(test::contains(svg, ">sphere</text>"));
  }
  // Written atomically: nothing but the picture (SVG, and its PNG copy) is left in the directory.
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator()), 2);
  std::filesystem::path png = dir / "sphere.svg";
  const std::string svg = test::read_raw(dir / "sphere.svg");
  const double w = std::stod(svg.substr(svg.find(" width=\"") + 8)), h = std::stod(svg.substr(svg.find(" height=\"") + 9));
  EXPECT_EQ(png_size(test::read_raw(png.replace_extension(".png"))),
            std::make_pair(static_cast<int>(std::lround(1.5 * w)), static_cast<int>(std::lround(1.5 * h))))
      << "the PNG: the SVG at 1.5 px per SVG px";
}

// scale = (width_px - 2 margin_px) / W, W the projected width of the shape (header): the bar is
// 1 um at that scale.
TEST(ShapeRender, ScaleBarIsOneMicrometre) {
  const auto dir = test::scratch_dir();
  Membrane m = make_sphere_with_count(482, 3.0);
  for (int i = 0; i < m.num_particles(); ++i) m.positions[3 * i + 1] *= 1.5;  // ellipsoid 3 x 4.5 x 3 um
  ShapeRenderOptions o;
  o.width_px = 800;
  o.margin_px = 30;
  o.azimuth_deg = 50;
  o.elevation_deg = 10;
  write_shape_svg(dir / "a.svg", m, o);
  const double expected = (800 - 2 * 30) / screen_width(m, right(50));
  EXPECT_NEAR(scale_bar_px(test::read_raw(dir / "a.svg")), expected, 2e-3);  // written with 3 decimals
  EXPECT_TRUE(test::contains(test::read_raw(dir / "a.svg"), ">1 um</text>"));

  // Defaults (600 px, 20 px margins, azimuth 30 deg).
  write_shape_svg(dir / "b.svg", m);
  EXPECT_NEAR(scale_bar_px(test::read_raw(dir / "b.svg")), 560 / screen_width(m, right(30)), 2e-3);

  // A panel shares one scale, set by the widest drawing: here the sphere of radius 4.
  const Membrane big = make_sphere_with_count(482, 4.0);
  write_shape_panel_svg(dir / "c.svg", {{"small", m}, {"big", big}});
  EXPECT_NEAR(scale_bar_px(test::read_raw(dir / "c.svg")),
              560 / std::max(screen_width(m, right(30)), screen_width(big, right(30))), 2e-3);
}

TEST(ShapeRender, RingIsOneFilledPolygonWithAllParticles) {
  const auto dir = test::scratch_dir();
  const int n = 100;
  const Membrane ring = make_ring(n, 3.0);
  write_shape_svg(dir / "ring.svg", ring);
  const std::string svg = test::read_raw(dir / "ring.svg");
  expect_well_formed(svg);
  ASSERT_EQ(count(svg, "<polygon"), 1u);
  const auto p = svg.find("points=\"", svg.find("<polygon")) + 8;
  const std::string pts = svg.substr(p, svg.find('"', p) - p);
  EXPECT_EQ(std::count(pts.begin(), pts.end(), ','), n);
  EXPECT_EQ(svg.compare(p + pts.size(), 7, "\" fill="), 0);  // filled
  // Particles 0 and 50 sit at x = +3 and -3: W = 6 um.
  EXPECT_NEAR(scale_bar_px(svg), 560.0 / 6.0, 2e-3);
}

// The diverging map: +hi red, lo blue, the midpoint white (grey once shaded).
TEST(ShapeRender, ColourFieldFollowsTheDivergingMap) {
  const auto dir = test::scratch_dir();
  const Membrane m = make_sphere_with_count(122, 3.0);
  auto fills = [&](double value) {
    ShapeRenderOptions o;
    o.colour_field.assign(m.num_particles(), value);
    o.colour_min = -2;
    o.colour_max = 2;
    write_shape_svg(dir / "c.svg", m, o);
    const std::string svg = test::read_raw(dir / "c.svg");
    EXPECT_TRUE(test::contains(svg, "linearGradient"));  // the colour bar
    std::vector<std::array<int, 3>> out;
    const std::regex re("<polygon points=\"[^\"]*\" fill=\"#([0-9a-f]{2})([0-9a-f]{2})([0-9a-f]{2})\"");
    for (auto it = std::sregex_iterator(svg.begin(), svg.end(), re); it != std::sregex_iterator(); ++it)
      out.push_back({std::stoi((*it)[1].str(), nullptr, 16), std::stoi((*it)[2].str(), nullptr, 16),
                     std::stoi((*it)[3].str(), nullptr, 16)});
    EXPECT_FALSE(out.empty());
    return out;
  };
  for (const auto& c : fills(2.0)) EXPECT_GT(c[0], 2 * std::max(c[1], c[2]));  // red
  for (const auto& c : fills(-2.0)) EXPECT_GT(c[2], std::max(c[0], c[1]));     // blue
  for (const auto& c : fills(0.0)) {                                          // white, shaded
    EXPECT_EQ(c[0], c[1]);
    EXPECT_EQ(c[1], c[2]);
  }
}

TEST(ShapeRender, PanelOfShapesInTopAndSideViews) {
  const auto dir = test::scratch_dir();
  const Membrane a = make_sphere_with_count(272, 3.0);
  Membrane b = make_sphere_with_count(482, 3.5);
  for (int i = 0; i < b.num_particles(); ++i) b.positions[3 * i + 2] *= 0.4;  // flattened
  ShapeRenderOptions o;
  o.top_and_side = true;
  o.draw_edges = true;
  o.title = "Shapes";
  write_shape_panel_svg(dir / "panel.svg", {{"Discocyte", b}, {"Echinocyte I & II", a}, {"ring", make_ring(40, 2.0)}}, o);
  const std::string svg = test::read_raw(dir / "panel.svg");
  expect_well_formed(svg);
  EXPECT_TRUE(test::contains(svg, "width=\"1800\""));  // three columns of 600 px
  EXPECT_TRUE(test::contains(svg, ">Discocyte</text>"));
  EXPECT_TRUE(test::contains(svg, ">Echinocyte I &amp; II</text>"));
  EXPECT_TRUE(test::contains(svg, ">Shapes</text>"));
  EXPECT_TRUE(test::contains(svg, "stroke=\"#333\" stroke-width=\"0.3\""));
  // Top view (elevation 90) and side view (elevation 0) of each surface, plus the ring once.
  const std::size_t expected = static_cast<std::size_t>(front_facing(a, toward(30, 90)) + front_facing(a, toward(30, 0)) +
                                                        front_facing(b, toward(30, 90)) + front_facing(b, toward(30, 0))) + 1;
  EXPECT_EQ(count(svg, "<polygon"), expected);
  // One scale: the widest drawing is the flattened sphere (3.5 um radius) in either view.
  const double w = std::max({screen_width(a, right(30)), screen_width(b, right(30)), 4.0});
  EXPECT_NEAR(scale_bar_px(svg), 560 / w, 2e-3);
}

TEST(ShapeRender, RefusesBadInputNamingTheField) {
  const auto dir = test::scratch_dir();
  const auto path = dir / "x.svg";
  const Membrane m = make_sphere_with_count(122, 3.0);
  EXPECT_EQ(erythro::test::input_error_field([&] { write_shape_svg(path, Membrane{}); }), "positions");
  ShapeRenderOptions wrong;
  wrong.colour_field.assign(121, 0.0);
  EXPECT_EQ(erythro::test::input_error_field([&] { write_shape_svg(path, m, wrong); }), "colour_field");
  ShapeRenderOptions nan_field;
  nan_field.colour_field.assign(122, 0.0);
  nan_field.colour_field[5] = std::nan("");
  EXPECT_EQ(erythro::test::input_error_field([&] { write_shape_svg(path, m, nan_field); }), "colour_field");
  ShapeRenderOptions elevation;
  elevation.elevation_deg = 95;
  EXPECT_EQ(erythro::test::input_error_field([&] { write_shape_svg(path, m, elevation); }), "elevation_deg");
  ShapeRenderOptions narrow;
  narrow.width_px = 40;
  EXPECT_EQ(erythro::test::input_error_field([&] { write_shape_svg(path, m, narrow); }), "width_px");
  ShapeRenderOptions range;
  range.colour_min = 1;
  range.colour_max = -1;
  EXPECT_EQ(erythro::test::input_error_field([&] { write_shape_svg(path, m, range); }), "colour_min");
  EXPECT_EQ(erythro::test::input_error_field([&] { write_shape_panel_svg(path, {}); }), "shapes");
  ShapeRenderOptions field;
  field.colour_field.assign(122, 0.0);
  EXPECT_EQ(erythro::test::input_error_field([&] { write_shape_panel_svg(path, {{"a", m}}, field); }), "colour_field");
  Membrane no_surface = m;
  no_surface.surface.reset();
  EXPECT_THROW(write_shape_svg(path, no_surface), MeshError);
  EXPECT_FALSE(std::filesystem::exists(path));  // nothing written by a refused call
}

}  // namespace
}  // namespace erythro
