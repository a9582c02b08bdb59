#include "run_cli.hpp"

#include <cstdio>
#include <exception>
#include <map>
#include <memory>
#include <optional>

#include "commands.hpp"
#include "scenario_commands.hpp"
#include "erythro/core/error.hpp"
#include "erythro/core/parallel.hpp"
#include "erythro/minimize/minimizer.hpp"

namespace erythro::cli {
namespace {

// Minimisations started before the command now running: computation_begun() counts from here.
long minimisations_before = 0;

// Every command on one app, with the function that runs each.
struct CommandLine {
  CLI::App app{"erythro " ERYTHRO_VERSION ": coarse-grained particle model of red blood cell membrane mechanics"};
  std::optional<int> threads;
  std::map<CLI::App*, Runner> runners;

  CommandLine() {
    app.require_subcommand(1);
    app.set_version_flag("--version", ERYTHRO_VERSION);
    // Before or after the command's name (fallthrough): erythro --threads 1 rest ..., erythro rest ... --threads 1.
    app.add_option("--threads", threads,
                   "threads of each energy evaluation (default: OMP_NUM_THREADS, else the machine's cores); results are "
                   "identical for any number");
    app.fallthrough();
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
  }

  int run_parsed() {
    minimisations_before = minimizations_started();
    if (threads) set_num_threads(*threads);
    for (auto& [sub, run] : runners)
      if (sub->parsed()) return run();
    return kExitError;
  }

  CLI::App& subcommand(const std::string& name) {
    for (CLI::App* sub : app.get_subcommands({}))
      if (sub->get_name() == name) return *sub;
    std::string names;
    for (CLI::App* sub : app.get_subcommands({})) names += (names.empty() ? "" : ", ") + sub->get_name();
    throw InputError("command", name, "one of: " + names);
  }
};

// Exit 2 only for an input refused before computing; the same error raised by the computation
// (a shape the run produced that cannot be measured, ...) is a failure of the run: exit 1.
int refused_or_failed(const Error& e) {
  if (!computation_begun()) {
    std::fprintf(stderr, "erythro: %s\n", e.what());
    return kExitBadInput;
  }
  std::fprintf(stderr, "erythro: error: %s (found by the computation, after the inputs were accepted)\n", e.what());
  return kExitError;
}

}  // namespace

bool computation_begun() { return minimizations_started() > minimisations_before; }

int run_cli(int argc, char** argv) {
  CommandLine cl;
  try {
    cl.app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = cl.app.exit(e);
    return rc == 0 ? 0 : kExitBadInput;
  }
  try {
    return cl.run_parsed();
  } catch (const InputError& e) {
    return refused_or_failed(e);
  } catch (const MeshError& e) {
    return refused_or_failed(e);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "erythro: error: %s\n", e.what());
    return kExitError;
  }
}

int run_command(const std::vector<std::string>& args, const Console& console) {
  CommandLine cl;
  // CLI11 takes the arguments last first.
  std::vector<std::string> reversed(args.rbegin(), args.rend());
  try {
    cl.app.parse(reversed);
  } catch (const CLI::ParseError& e) {
    std::string joined;
    for (const std::string& a : args) joined += (joined.empty() ? "" : " ") + a;
    throw InputError("arguments", joined, e.what());
  }
  ConsoleScope scope(console);
  return cl.run_parsed();
}

std::vector<CommandOption> command_options(const std::string& command) {
  CommandLine cl;
  std::vector<CommandOption> out;
  for (const CLI::Option* o : cl.subcommand(command).get_options()) {
    if (o->get_lnames().empty()) continue;
    const std::string& name = o->get_lnames().front();
    if (name == "help") continue;
    CommandOption c;
    c.name = name;
    c.description = o->get_description();
    c.takes_value = o->get_items_expected_max() != 0;  // a flag expects none
    c.repeatable = o->get_items_expected_max() > 1;
    out.push_back(std::move(c));
  }
  return out;
}

std::string command_help(const std::string& command) {
  CommandLine cl;
  return cl.subcommand(command).help();
}

}  // namespace erythro::cli
