// erythro measure: shape metrics of any shape file and its deviation from Evans-Fung and Ponder.
#include <cstdio>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "erythro/analysis/shape_metrics.hpp"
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
    j["diameter_um"] = s.diameter_um;
    if (m.dim == 3) j["diameter_minor_um"] = s.diameter_minor_um;
    j["thickness_max_um"] = s.thickness_max_um;
    j["thickness_min_um"] = s.thickness_min_um;
    if (m.dim == 3) {
      j["area_um2"] = s.area_um2;
      j["volume_um3"] = s.volume_um3;
    } else {
      j["perimeter_um"] = s.perimeter_um;
      j["section_area_um2"] = s.section_area_um2;
    }
    j["reduced_volume"] = s.reduced_volume;
    j["branch"] = s.branch;
    j["concavity"] = s.concavity;
    j["gyration_eigenvalues_um2"] = {s.gyration_eigenvalues[0], s.gyration_eigenvalues[1], s.gyration_eigenvalues[2]};
    j["evans_fung"] = {{"rms_um", ef.rms_um}, {"max_um", ef.max_um}};
    j["ponder"] = {{"rms_um", po.rms_um}, {"max_um", po.max_um}};
    std::puts(j.dump(2).c_str());
    return kExitOk;
  };
}

}  // namespace erythro::cli
