// erythro render: pictures (SVG) of shapes from mesh files, side by side at one scale.
#include <cstdio>

#include <fmt/format.h>

#include "commands.hpp"
#include "erythro/analysis/shape_metrics.hpp"
#include "erythro/core/error.hpp"
#include "erythro/core/limits.hpp"
#include "erythro/io/mesh_io.hpp"
#include "erythro/io/shape_render.hpp"
#include "erythro/io/output_path.hpp"

namespace erythro::cli {
namespace {

struct RenderArgs {
  std::vector<std::string> files, labels;
  std::string out = "shapes.svg", title;
  bool top_and_side = false, edges = false;
  double azimuth = 30, elevation = 20;
  int width = 400;
};

int run_render_command(const RenderArgs& a) {
  check_output_file(a.out, "--out");
  if (a.width < 1 || a.width > limits::kMaxRenderWidthPx)
    throw InputError("--width", std::to_string(a.width), fmt::format("a column width of 1 to {} px", limits::kMaxRenderWidthPx));
  if (!a.labels.empty() && a.labels.size() != a.files.size())
    throw InputError("--labels", std::to_string(a.labels.size()) + " labels", "one label per file (" + std::to_string(a.files.size()) + ")");
  std::vector<std::pair<std::string, Membrane>> shapes;
  for (std::size_t i = 0; i < a.files.size(); ++i) {
    MeshData mesh = read_mesh(a.files[i]);
    Membrane m;
    m.dim = mesh.dim;
    m.surface = mesh.surface;
    m.positions = std::move(mesh.positions);
    m.reference = m.positions;
    // Drawn in the shape's principal frame: symmetry axis up, largest extent across.
    shapes.emplace_back(a.labels.empty() ? a.files[i] : a.labels[i], to_principal_frame(m, measure_shape(m)));
  }
  ShapeRenderOptions o;
  o.title = a.title;
  o.top_and_side = a.top_and_side;
  o.draw_edges = a.edges;
  o.azimuth_deg = a.azimuth;
  o.elevation_deg = a.elevation;
  o.width_px = a.width;
  write_shape_panel_svg(a.out, shapes, o);
  std::fprintf(stderr, "erythro render: %zu shape(s) in %s\n", shapes.size(), a.out.c_str());
  return kExitOk;
}

}  // namespace

Runner add_render_command(CLI::App& app) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* sub = app.add_subcommand("render", "Pictures of shapes (.vtp/.off files) side by side at one scale, as SVG");
  sub->add_option("files", args->files, "mesh files (e.g. runs' shape.vtp)")->required();
  sub->add_option("--labels", args->labels, "one label per file (default: the file names)");
  sub->add_option("--title", args->title, "title above the picture");
  sub->add_flag("--top-and-side", args->top_and_side, "two rows: top view above side view");
  sub->add_flag("--edges", args->edges, "outline the triangles");
  sub->add_option("--azimuth", args->azimuth, "view azimuth, degrees")->capture_default_str();
  sub->add_option("--elevation", args->elevation, "view elevation, degrees (90 = top)")->capture_default_str();
  sub->add_option("--width", args->width, "width of one shape's column, px")->capture_default_str();
  sub->add_option("--out", args->out, "output .svg")->capture_default_str();
  return [args] { return run_render_command(*args); };
}

}  // namespace erythro::cli
