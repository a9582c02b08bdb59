// Benchmark: the PNG copy of a figure (io/svg_to_png), the part of a run's outputs that costs
// most: a line plot as a run's energy figure draws it (two series of 2 000 points) and the 3D
// shape picture of a 1922-particle cell (top and side views, ~3 800 shaded triangles), each
// rasterised at erythro's scale 1.5 and encoded. Arg: 0 line plot, 1 shape. Counters: the
// picture's pixels and the PNG's bytes.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <unistd.h>

#include <benchmark/benchmark.h>

#include "erythro/io/shape_render.hpp"
#include "erythro/io/svg_plot.hpp"
#include "erythro/io/svg_to_png.hpp"
#include "erythro/mesh/generators.hpp"

namespace {

using namespace erythro;

std::string line_plot_svg() {
  PlotSeries a{"total", {}, {}, "#1f77b4"}, b{"bending", {}, {}, "#ff7f0e"};
  for (int i = 0; i < 2000; ++i) {
    a.x.push_back(i);
    a.y.push_back(1e-13 * (1 + std::exp(-i / 300.0)));
    b.x.push_back(i);
    b.y.push_back(4e-14 * (1 + 0.5 * std::exp(-i / 200.0)));
  }
  return render_line_plot_svg({"energy against iteration", "iteration", "energy (J)", true}, {a, b});
}

std::string shape_svg() {
  // A flattened sphere: a discocyte's outline and shading, without a rest run in the benchmark.
  Membrane m = make_sphere_with_count(1922, 3.9);
  for (int i = 0; i < m.num_particles(); ++i) m.positions[3 * i + 2] *= 0.35;
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("erythro_png_bench_" + std::to_string(::getpid()));
  ShapeRenderOptions o;  // as the shape scenario draws it: two views, a colour field
  o.top_and_side = true;
  o.elevation_deg = 0;
  o.title = "a flattened sphere, N 1922";
  for (int i = 0; i < m.num_particles(); ++i) o.colour_field.push_back(m.positions[3 * i]);
  write_shape_svg(dir / "shape.svg", m, o);
  std::stringstream text;
  text << std::ifstream(dir / "shape.svg").rdbuf();
  std::filesystem::remove_all(dir);
  return text.str();
}

void BM_SvgToPng(benchmark::State& state) {
  const std::string svg = state.range(0) == 0 ? line_plot_svg() : shape_svg();
  PngImage png;
  for (auto _ : state) {
    png = svg_to_png(svg, 1.5);
    benchmark::DoNotOptimize(png.bytes.data());
  }
  state.counters["pixels"] = static_cast<double>(png.width) * png.height;
  state.counters["png_bytes"] = static_cast<double>(png.bytes.size());
  state.SetLabel(state.range(0) == 0 ? "line plot" : "3D shape, N 1922");
}
BENCHMARK(BM_SvgToPng)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
