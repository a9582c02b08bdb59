// erythro measure: shape metrics of any shape file and its deviation from Evans-Fung and Ponder.
#include <cstdio>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "erythro/analysis/shape_metrics_json.hpp"
#include "erythro/io/mesh_io.hpp"

namespace erythro::cli {

Runner add_measure_command(CLI::App& app) {
  auto shape = std::make_shared<std::string>();
  CLI::App* sub = app.add_subcommand("measure", "Diameter, thicknesses, area, volume, branch and Evans-Fung/Ponder deviation of a shape");
  sub->add_option("--shape", *shape, "shape file (.off or .vtp; a 2D ring as .vtp)")->required();
  return [shape] {
    const MeshData d = read_mesh(*shape);
    Membrane m;
    m.dim = d.dim;
    m.surface = d.surface;
    m.positions = d.positions;
    m.reference = d.positions;
    const ShapeMetrics s = measure_shape(m);
    const ProfileDeviation ef = compare_to_reference(s.section, evans_fung_1972());
    const ProfileDeviation po = compare_to_reference(s.section, ponder_fit());
    nlohmann::ordered_json j;
    j["shape"] = *shape;
    j["dim"] = m.dim;
    j["n"] = m.num_particles();
    add_shape_metrics_json(j, s, ef, po);
    std::puts(j.dump(2).c_str());
    return kExitOk;
  };
}

}  // namespace erythro::cli
