#pragma once
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "erythro/mesh/membrane.hpp"

namespace erythro {

// Pictures of membrane shapes as standalone SVG (no dependencies; any browser opens them).
// Implementation: src/io/shape_render.cpp.
//
// Definitions.
// - View (3D): azimuth phi, elevation eps. The unit vector toward the viewer is
//     c = (cos eps cos phi, cos eps sin phi, sin eps),
//   the screen's right and up directions are
//     e_r = (-sin phi, cos phi, 0),  e_u = c x e_r = (-sin eps cos phi, -sin eps sin phi, cos eps).
//   Orthographic projection: a point p is drawn at (p . e_r, p . e_u) (screen y grows upwards
//   before the flip into SVG's downward y); its depth is p . c (larger = nearer the viewer).
//   eps = 90 deg is the top view (looking down -z), eps = 0 a side view.
// - Triangles: only front-facing ones are drawn (back-face culling: outward normal n with
//   n . c > 0), one <polygon> each, farthest first (painter's algorithm on the mean depth of the
//   three vertices; exact for convex shapes, approximate where a non-convex shape overlaps itself).
//   Flat Lambert shading: brightness = ambient + (1 - ambient) max(0, n_hat . L), ambient = 0.35,
//   L the fixed unit light direction normalise(-0.3 e_r + 0.5 e_u + 0.8 c) (upper left, in front),
//   so every view is lit the same way. The brightness multiplies the base colour.
// - 2D rings: drawn in their own plane (x right, y up) as one closed, filled <polygon> with N points;
//   the view angles do not apply.
// - Base colour: uniform #c8463c (red) when colour_field is empty; otherwise per triangle the mean
//   of its three vertices' values (2D: the ring's links are drawn over the fill as segments coloured
//   by the mean of their end values) through a blue-white-red diverging map: value v in the range
//   [lo, hi] maps to t = (2 v - lo - hi) / (hi - lo) in [-1, 1] (clamped), t = -1 blue #3b4cc0,
//   t = 0 white, t = +1 red #b40426, linear in between. Range: [colour_min, colour_max] when
//   colour_min < colour_max; when both are 0, [-M, M] with M = max |value| (M = 1 if all are 0).
//   A colour bar labelled with lo and hi is drawn at the bottom right.
// - Layout: one column per shape, one row per view (one row; two with top_and_side: the top view
//   eps = 90 deg above the side view eps = 0, both at the given azimuth; a 2D ring is drawn in the
//   first row only). W, H = the extents of a shape's projected vertices along screen x and y (um).
//   One scale for the whole picture:
//     scale (px/um) = (width_px - 2 margin_px) / W_max,
//   W_max the largest W over all shapes and rows (the largest H if every W is 0), so the widest
//   drawing spans its column between the margins and every shape is drawn at the same scale.
//   Column width = width_px; row height = (largest H in the row) * scale + 2 margin_px; each
//   drawing is centred in its cell. Above the cells: the title band (30 px, only with a title)
//   and the label band (20 px, only in panels); below them the scale-bar band (40 px).
// - Scale bar: a <line class="scale-bar"> of length scale px (1 um; coordinates written to 3
//   decimals), bottom left, starting at x = margin_px, labelled "1 um".
// - Files are written atomically (write_file_atomic): a reader never sees a half-written picture.
//   Beside the SVG, the same picture as PNG (librsvg, 1.5 px per SVG px; same name, .png).
struct ShapeRenderOptions {
  double azimuth_deg = 30;    // deg, finite: rotation of the view about +z, from +x
  double elevation_deg = 20;  // deg, in [-90, 90]: height of the viewer above the x-y plane
  int width_px = 600;         // px, > 2 margin_px: width of one shape's column
  double margin_px = 20;      // px, >= 0: blank border around each drawing
  std::string title;          // drawn at the top; empty: no title band
  // Per-particle scalar coloured through the diverging map (e.g. mean curvature, 1/um):
  // size N (one value per particle, finite), or empty for the uniform colour.
  std::vector<double> colour_field;
  double colour_min = 0, colour_max = 0;  // colour map range, see above (both 0: symmetric, automatic)
  bool draw_edges = false;    // outline every triangle thinly (#333, 0.3 px)
  bool top_and_side = false;  // two rows: top view (eps = 90 deg) above side view (eps = 0 deg)
};

// One shape (3D projected as defined above, or a 2D ring) as an SVG picture at `path`.
// Throws InputError naming the field for: an empty or malformed membrane ("positions": fewer
// than 3 particles, a size not a multiple of dim, non-finite values; "dim" not 2 or 3), a
// colour_field of the wrong size or with non-finite values ("colour_field"), bad options
// ("azimuth_deg", "elevation_deg", "width_px", "margin_px", "colour_min" for the range pair); MeshError
// for a 3D membrane without a matching surface; Error when the file cannot be written.
void write_shape_svg(const std::filesystem::path& path, const Membrane& membrane, const ShapeRenderOptions& options = {});

// Several shapes side by side at one scale, each labelled with its name above its column
// (e.g. {"Discocyte", ...}, {"Echinocyte I", ...}). Throws as write_shape_svg, and InputError
// for an empty list ("shapes") or a non-empty colour_field ("colour_field": a per-particle field
// cannot serve several shapes).
void write_shape_panel_svg(const std::filesystem::path& path, const std::vector<std::pair<std::string, Membrane>>& shapes,
                           const ShapeRenderOptions& options = {});

}  // namespace erythro
