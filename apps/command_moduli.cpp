// erythro moduli: the continuum moduli equivalent to a parameter set (analysis/physical_moduli.hpp).
#include <cstdio>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "rest_flags.hpp"
#include "erythro/analysis/physical_moduli.hpp"
#include "erythro/analysis/physical_moduli_json.hpp"
#include "erythro/core/error.hpp"
#include "erythro/io/run_json.hpp"
#include "erythro/mesh/generators.hpp"

namespace erythro::cli {
namespace {

int run_moduli_command(const RestFlags& flags) {
  const RestOptions o = rest_options_from(flags);
  o.params.validate();
  if (o.refine < 0 || o.refine > 4)
    throw InputError("refine", std::to_string(o.refine), "an integer from 0 to 4 (each refinement ~4x the particles in 3D, 2x in 2D)");
  Membrane m = o.params.dim == 2 ? make_ring(o.params.n, o.params.radius_um)
                                 : make_sphere_with_count(o.params.n, o.params.radius_um);
  for (int i = 0; i < o.refine; ++i) m = refine(m);
  nlohmann::ordered_json j;
  j["erythro_version"] = ERYTHRO_VERSION;
  j["preset"] = o.preset;
  j["dim"] = o.params.dim;
  j["n"] = m.num_particles();
  j["mesh"] = o.params.dim == 2 ? "ring of " + std::to_string(m.num_particles()) + " particles"
                                : describe_sphere_count(m.num_particles());
  j["model"] = model_parameters_json(o.params);
  j["physical_moduli"] = physical_moduli_json(physical_moduli(o.params, m));
  std::fputs((j.dump(2) + "\n").c_str(), stdout);
  return kExitOk;
}

}  // namespace

Runner add_moduli_command(CLI::App& app) {
  auto flags = std::make_shared<RestFlags>();
  CLI::App* sub = app.add_subcommand("moduli", "Continuum moduli (shear, area, Young, Poisson, bending, volume) of a parameter set, as JSON");
  sub->add_option("--preset", flags->preset, "parameter set (erythro presets lists them)");
  sub->add_option("--case", flags->case_file, "TOML case file with [case], [model] (flags override it)");
  sub->add_option("--n", flags->n, "particles (3D: a geodesic count, e.g. 122, 482, 1922); the k/N switch counts them");
  sub->add_option("--refine", flags->refine, "refinements of the initial mesh (each 3D refinement: N -> 4N - 6)");
  sub->add_option("--set", flags->sets,
                  "model value KEY=VALUE with its unit, e.g. k_B=5.3e-15J/rad, or a modulus, e.g. mu=6uN/m, kappa=2e-19J (repeatable)");
  sub->add_option("--scale", flags->scales, "multiply a coefficient, KEY=FACTOR, e.g. k_L=0.1 (repeatable)");
  sub->add_option("--scaling", flags->scaling, "k/N convention: none (default), multiply_by_n, divide_by_n");
  sub->add_option("--coefficients", flags->coefficients,
                  "moduli (default), literal or thesis_transfer: how the preset's coefficients meet this N");
  return [flags] { return run_moduli_command(*flags); };
}

}  // namespace erythro::cli
