#pragma once
// What the study commands (sweep, calibrate) share: the option check of a study's parameters
// against the scenario commands, the executable that runs the cases, the sweep flags.
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "erythro/study/sweep.hpp"

namespace erythro::cli {

// Whether `erythro <scenario>` has the option --<option> (the StudySpec validator).
bool scenario_has_option(std::string_view scenario, std::string_view option);
// "erythro ARG ..." with arguments that hold a space in single quotes (for --list).
std::string command_line(const std::vector<std::string>& args);
// This process's executable (runs the cases).
std::filesystem::path own_executable();

struct SweepFlags {
  int jobs = 0;
  long max_cases = -1;
  std::vector<std::string> retry;
  bool quiet = false;
};
void add_sweep_flags(CLI::App* sub, SweepFlags& flags);
SweepOptions sweep_options_from(const SweepFlags& flags);
// A progress line on stderr (rewritten on a terminal; otherwise every 10 cases and every failure).
std::function<void(const SweepProgress&)> sweep_progress_line(bool show, const std::string& prefix);

}  // namespace erythro::cli
