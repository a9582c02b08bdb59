// erythro: coarse-grained particle simulation of red-blood-cell membrane mechanics.
#include <cstdio>
#include <exception>
#include <map>
#include <optional>

#include "commands.hpp"
#include "scenario_commands.hpp"
#include "erythro/core/error.hpp"
#include "erythro/core/parallel.hpp"

namespace {

// Exit 2 only for an input refused before computing; the same error raised by the computation
// (a shape the run produced that cannot be measured, ...) is a failure of the run: exit 1.
int refused_or_failed(const erythro::Error& e) {
  using namespace erythro::cli;
  if (!computation_begun()) {
    std::fprintf(stderr, "erythro: %s\n", e.what());
    return kExitBadInput;
  }
  std::fprintf(stderr, "erythro: error: %s (found by the computation, after the inputs were accepted)\n",
               e.what());
  return kExitError;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace erythro::cli;
  CLI::App app{"erythro " ERYTHRO_VERSION ": coarse-grained particle model of red blood cell membrane mechanics"};
  app.require_subcommand(1);
  app.set_version_flag("--version", ERYTHRO_VERSION);
  // Before or after the command's name (fallthrough): erythro --threads 1 rest ..., erythro rest ... --threads 1.
  std::optional<int> threads;
  app.add_option("--threads", threads,
                 "threads of each energy evaluation (default: OMP_NUM_THREADS, else the machine's cores); results are "
                 "identical for any number");
  app.fallthrough();
  std::map<CLI::App*, Runner> runners;
  auto add = [&](CommandAdder adder) {
    Runner r = adder(app);
    runners[app.get_subcommands({}).back()] = std::move(r);
  };
  // The scenarios (the registry's, through their one adder map), then the other commands.
  for (const ScenarioCommand& c : scenario_commands()) add(c.add);
  for (CommandAdder adder : {add_mesh_command, add_energy_command, add_measure_command, add_compare_profiles_command,
                             add_presets_command, add_hertz_fit_command, add_render_command, add_moduli_command,
                             add_sweep_command, add_results_command, add_calibrate_command, add_validate_command})
    add(adder);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : kExitBadInput;
  }
  try {
    if (threads) erythro::set_num_threads(*threads);
    for (auto& [sub, run] : runners)
      if (sub->parsed()) return run();
  } catch (const erythro::InputError& e) {
    return refused_or_failed(e);
  } catch (const erythro::MeshError& e) {
    return refused_or_failed(e);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "erythro: error: %s\n", e.what());
    return kExitError;
  }
  return kExitError;
}
