#include "loading_flags.hpp"

#include "commands.hpp"

#include <cmath>

#include <fmt/format.h>

#include "erythro/config/quantity.hpp"
#include "erythro/core/error.hpp"

namespace erythro::cli {

void add_loading_flags(CLI::App* sub, LoadingFlags& f, const std::string& what, double default_factor) {
  sub->add_option("--contact-stiffness", f.contact_stiffness,
                  "contact penalty k_con, e.g. 10N/m (default: factor x k_b / (edge x radius))");
  sub->add_option("--contact-factor", f.contact_factor,
                  fmt::format("factor of the default contact stiffness rule, k_con = factor x k_b / (edge x radius) (default {:g})",
                              default_factor));
  sub->add_option("--loading-minimizer", f.loading_minimizer,
                  "minimiser of the " + what + " (default newton; a step far from equilibrium starts with lbfgs)");
  sub->add_option("--loading-force-tolerance", f.loading_force_tolerance,
                  what + ": max particle force / bending force scale (default 1e-8)");
  sub->add_option("--lbfgs-memory", f.lbfgs_memory, "L-BFGS history length of the " + what + " (default 20)");
}

LoadingSettings loading_settings_from(const LoadingFlags& f, MinimizerKind default_kind, MinimizerOptions defaults) {
  LoadingSettings s{!f.loading_minimizer.empty() ? parse_minimizer(f.loading_minimizer, "--loading-minimizer") : default_kind,
                    std::move(defaults)};
  if (f.loading_force_tolerance) {
    if (!(*f.loading_force_tolerance > 0) || !(*f.loading_force_tolerance <= kMaxForceTolerance))
      throw InputError("--loading-force-tolerance", fmt::format("{}", *f.loading_force_tolerance),
                       fmt::format("a number in (0, {:g}] (relative to the bending force scale)", kMaxForceTolerance));
    s.options.force_tolerance = *f.loading_force_tolerance;
  }
  if (f.lbfgs_memory) {
    if (*f.lbfgs_memory < 1) throw InputError("--lbfgs-memory", std::to_string(*f.lbfgs_memory), "an integer >= 1");
    s.options.lbfgs_memory = *f.lbfgs_memory;
  }
  if (!f.contact_stiffness.empty()) {
    if (f.contact_factor) throw InputError("--contact-factor", "given with --contact-stiffness", "one of the two");
    s.contact_stiffness = parse_quantity(f.contact_stiffness, QuantityKind::StretchStiffness, "--contact-stiffness");
    if (!(s.contact_stiffness > 0)) throw InputError("--contact-stiffness", f.contact_stiffness, "a stiffness > 0");
  }
  if (f.contact_factor) {
    if (!(*f.contact_factor > 0) || !std::isfinite(*f.contact_factor))
      throw InputError("--contact-factor", fmt::format("{}", *f.contact_factor), "a factor > 0");
    s.contact_factor = *f.contact_factor;
  }
  return s;
}

}  // namespace erythro::cli
