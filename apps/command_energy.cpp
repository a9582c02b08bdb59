// erythro energy: each term's energy of a shape against a reference of the same connectivity.
#include <cstdio>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "erythro/core/error.hpp"
#include "erythro/config/presets.hpp"
#include "erythro/core/units.hpp"
#include "erythro/energy/build_energy_model.hpp"
#include "erythro/io/mesh_io.hpp"

namespace erythro::cli {

Runner add_energy_command(CLI::App& app) {
  struct Args {
    std::string shape, reference, preset, scaling;
  };
  auto a = std::make_shared<Args>();
  CLI::App* sub = app.add_subcommand("energy", "Energy per term (J) and max particle force (pN) of a shape");
  sub->add_option("--shape", a->shape, "deformed shape (.off or .vtp)")->required();
  sub->add_option("--reference", a->reference, "stress-free reference of the same connectivity (.off or .vtp)")->required();
  sub->add_option("--preset", a->preset, "parameter set (coefficients, R_A/R_V)")->required();
  sub->add_option("--scaling", a->scaling, "k/N convention: none (default), multiply_by_n, divide_by_n");
  return [a] {
    const Preset& preset = find_preset(a->preset);
    const MeshData shape = read_mesh(a->shape), ref = read_mesh(a->reference);
    if (shape.dim != preset.params.dim)
      throw InputError("--shape", a->shape, "a " + std::to_string(preset.params.dim) + "D shape for preset " + preset.name);
    if (ref.dim != shape.dim || ref.positions.size() != shape.positions.size() ||
        (shape.dim == 3 && shape.surface->triangles() != ref.surface->triangles()))
      throw InputError("--reference", a->reference, "a reference with the same particles and connectivity as --shape");
    ModelParameters p = preset.params;
    if (!a->scaling.empty()) p.scaling = parse_coefficient_scaling(a->scaling, "--scaling");
    p.n = static_cast<int>(shape.positions.size()) / shape.dim;  // the file decides N (may be any mesh)
    Membrane m;
    m.dim = shape.dim;
    m.surface = shape.surface;
    m.positions = shape.positions;
    m.reference = ref.positions;
    const EnergyModel model = build_energy_model(m, p);
    std::vector<double> per(model.num_terms());
    Eigen::VectorXd g(m.positions.size());
    const double e = model.evaluate({m.positions.data(), static_cast<std::size_t>(m.positions.size())},
                                    {g.data(), static_cast<std::size_t>(g.size())}, per);
    nlohmann::ordered_json j, ej;
    j["preset"] = preset.name;
    j["dim"] = m.dim;
    j["n"] = p.n;
    for (std::size_t i = 0; i < per.size(); ++i) ej[std::string(model.term(i).name())] = units::to_joule(per[i]);
    ej["total"] = units::to_joule(e);
    j["energy_J"] = ej;
    j["max_force_pN"] = model.max_particle_force({g.data(), static_cast<std::size_t>(g.size())});
    std::puts(j.dump(2).c_str());
    return kExitOk;
  };
}

}  // namespace erythro::cli
