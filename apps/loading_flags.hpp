#pragma once
// Flags of every loading command (indent, stretch): the minimiser of the loading steps and the
// contact penalty's stiffness, resolved in one place.
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "erythro/minimize/minimizer.hpp"

namespace erythro::cli {

struct LoadingFlags {
  std::string loading_minimizer, contact_stiffness;
  std::optional<double> contact_factor, loading_force_tolerance;
  std::optional<int> lbfgs_memory;
};

// `what` names the loading steps in the help, e.g. "adhesion and loading steps"; `default_factor`
// is the scenario's default contact factor (shown in the help).
void add_loading_flags(CLI::App* sub, LoadingFlags& flags, const std::string& what, double default_factor);

struct LoadingSettings {
  MinimizerKind minimizer;
  MinimizerOptions options;
  double contact_stiffness = 0;  // pN/um; 0 = the scenario's default rule
  double contact_factor = 0;     // 0 = the scenario's default factor
};
// The scenario's minimiser defaults with the flags applied; throws InputError naming the flag.
LoadingSettings loading_settings_from(const LoadingFlags& flags, MinimizerKind default_kind, MinimizerOptions defaults);

}  // namespace erythro::cli
