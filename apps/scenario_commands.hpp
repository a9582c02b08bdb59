#pragma once
// The one map from a scenario of the registry (config/scenario_registry.hpp) to the adder of its
// command: main.cpp adds the scenario subcommands from it, and the study commands use it to check
// a study's parameters against the command's options. A new scenario adds its adder here (and
// declares it in commands.hpp).
#include <string_view>
#include <vector>

#include "commands.hpp"

namespace erythro::cli {

using CommandAdder = Runner (*)(CLI::App&);

struct ScenarioCommand {
  std::string_view name;  // a registry name; the subcommand the adder registers
  CommandAdder add;
};

// One entry per scenario of the registry, in its order.
const std::vector<ScenarioCommand>& scenario_commands();
// The adder of a scenario's command, or nullptr when the name is no scenario.
CommandAdder scenario_command_adder(std::string_view scenario);

}  // namespace erythro::cli
