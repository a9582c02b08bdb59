#pragma once
// Flags of every command that starts by computing a resting shape (rest, indent): the preset or
// case file, model overrides and the rest minimisation, resolved into RestOptions in one place.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "erythro/scenario/rest.hpp"

namespace erythro::cli {

struct RestFlags {
  std::string preset, start_preset, case_file, minimizer, scaling, coefficients, perturbation;
  std::optional<int> n, refine;
  std::optional<double> force_tolerance;
  std::optional<long> max_iterations;
  std::optional<std::uint64_t> seed;
  std::vector<std::string> sets, scales;  // "KEY=VALUE" model settings, "KEY=FACTOR" multipliers
  std::string stage, rest_mesh;           // morphology stage; start the rest from this mesh file
  std::vector<std::string> morphology;    // "KEY=VALUE" [morphology] settings
  std::string command;                    // the subcommand (add_rest_flags): what --case FILE's [case] scenario must be for
};

// Registers the flags on sub; `scope` prefixes the help of the minimiser flags (e.g. "rest shape: ").
void add_rest_flags(CLI::App* sub, RestFlags& flags, const std::string& scope);

// Preset (or the case file's), then the case file's [model] and [run], then the flags. A case
// file whose [case] scenario is another command's is refused (check_case_scenario).
RestOptions rest_options_from(const RestFlags& flags);

// A progress line on stderr (at most 4 per second), or an empty function when `show` is false.
std::function<void(const RestProgress&)> rest_progress_line(bool show);

}  // namespace erythro::cli
