#pragma once
// Flags of every command that starts by computing a resting shape (rest, shape, indent, stretch):
// the preset or case file, model overrides, the start and the rest minimisation, resolved into
// RestOptions and RestBranchOptions in one place.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "erythro/scenario/rest.hpp"
#include "erythro/scenario/rest_branches.hpp"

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
  std::string start;                      // --start sphere|preset:NAME|FILE
  bool compare_starts = false;            // --compare-starts
  std::string branch;                     // --branch first-expected|lowest
  std::string coarse_start;               // --coarse-start auto|off|N
  std::string multilevel;                 // --multilevel auto|off|N
};

// The rest's options (its start set: the user's or the preset's default) and the branch control's.
struct RestSetup {
  RestOptions rest;
  RestBranchOptions branches;
};

// Registers the flags on sub; `scope` prefixes the help of the minimiser flags (e.g. "rest shape: ").
void add_rest_flags(CLI::App* sub, RestFlags& flags, const std::string& scope);

// Preset (or the case file's), then the case file's [model] and [run], then the flags. A case
// file whose [case] scenario is another command's is refused (check_case_scenario). The start:
// --start (or one of its aliases --start-preset NAME, --rest-mesh FILE; two of them are refused),
// else the case file's [run] start, else the preset's default; resolved (preset found, file
// loaded) before anything is computed.
RestSetup rest_setup_from(const RestFlags& flags);
RestOptions rest_options_from(const RestFlags& flags);  // rest_setup_from(flags).rest

// "preset:T3.3 (preset default)": the start the setup runs first, for a command's first line.
std::string start_text(const RestSetup& setup);
// "coefficients moduli (table N=1922)", "coefficients literal", ...: how the run reads its coefficients.
std::string coefficients_text(const ModelParameters& params);

// The branch control's account on stderr: which start the rest used (and every start tried when
// there were several), and its warning when the shape is not the expected class.
void print_rest_start(const char* command, const RestResult& result);

// A progress line on stderr (at most 4 per second), or an empty function when `show` is false.
std::function<void(const RestProgress&)> rest_progress_line(bool show);

}  // namespace erythro::cli
