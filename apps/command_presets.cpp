// erythro presets: list the named parameter sets, with the physical moduli of each at its table's N.
#include <cstdio>
#include <memory>
#include <string>

#include <fmt/format.h>

#include "commands.hpp"
#include "erythro/config/presets.hpp"
#include "erythro/core/units.hpp"
#include "erythro/energy/interaction_coefficients.hpp"

namespace erythro::cli {
namespace {

// The moduli the preset's coefficients are at its table N: what moduli mode keeps at any N.
std::string moduli_line(const ModelParameters& params) {
  if (params.family != ModelFamily::Cgpm) {
    const FieldModel& f = params.field;
    return fmt::format("model {}: mu = {:.4g} uN/m, kappa = {:.4g} J, area_global = {:.4g} N/m, volume = {:.4g} Pa, reference {}",
                       to_string(params.family), f.mu, f.kappa / units::J, f.area_global / 1e6, f.volume, to_string(f.reference));
  }
  ModelParameters p = params;
  p.mode = CoefficientMode::Moduli;
  const InteractionCoefficients c =
      interaction_coefficients(p, initial_reference_geometry(p.dim, p.coefficient_n(), p.radius_um));
  const MembraneModuli& m = c.moduli;
  if (p.dim == 3)
    return fmt::format("mu = {:.4g} uN/m, K_A = {:.4g} N/m, kappa = {:.4g} J, beta_V = {:.4g} Pa", m.mu.value_or(0),
                       m.K_A.value_or(0) / 1e6, m.kappa.value_or(0) / units::J, m.beta_V.value_or(0));
  return fmt::format("K_l = {:.4g} N, B = {:.4g} J*m, beta_A = {:.4g} N/m", m.K_l.value_or(0) / units::N,
                     m.B.value_or(0) / 1e24, m.beta_A.value_or(0) / 1e6);
}

// Everything a preset says about itself: `erythro presets --show NAME`.
void show_preset(const Preset& p) {
  std::printf("preset      %s\ntitle       %s\nprovenance  %s\n", p.name.c_str(), p.title.c_str(), p.provenance.c_str());
  if (!p.notes.empty()) std::printf("notes       %s\n", p.notes.c_str());
  std::printf("dim %d, N %d, radius %g um, %s %g\n", p.params.dim, p.params.n, p.params.radius_um, p.params.dim == 3 ? "R_V" : "R_A",
              p.params.reduction);
  std::printf("start       %s; expected shape %s\n", p.start.label().c_str(),
              p.expected_shape ? p.expected_shape->text().c_str() : "(none)");
  std::printf("moduli at N=%d: %s\n", p.params.coefficient_n(), moduli_line(p.params).c_str());
  if (!p.fit) {
    std::printf("fit         none: a published parameter set, not fitted by erythro\n");
    return;
  }
  const PresetFit& f = *p.fit;
  std::printf("fit         erythro calibrate %s (erythro %s, N %d, %s, %.0f s)\n", f.calibration.c_str(), f.erythro_version.c_str(), f.n,
              f.machine.c_str(), f.wall_s);
  std::printf("  chi2/dof      %.3g\n  residuals     %s\n", f.chi2_per_dof, f.residuals.c_str());
  if (!f.held_back.empty()) std::printf("  held back     %s\n", f.held_back.c_str());
  std::printf("  uncertainty   %s\n  correlation   %s\n", f.uncertainties.c_str(), f.correlation.c_str());
  if (!f.checked_at.empty()) std::printf("  checked at    %s\n", f.checked_at.c_str());
}

}  // namespace

Runner add_presets_command(CLI::App& app) {
  auto show = std::make_shared<std::string>();
  CLI::App* sub = app.add_subcommand("presets",
                                     "List the named parameter sets (thesis tables, the field's models, erythro's fitted sets) with "
                                     "their provenance and their physical moduli at their table's N (what --coefficients moduli, "
                                     "the default, keeps at any N)");
  sub->add_option("--show", *show, "print one preset whole: provenance, notes, moduli and, for a fitted set, its fit");
  return [show] {
    if (!show->empty()) {
      show_preset(find_preset(*show));  // an unknown name: InputError naming the presets
      return kExitOk;
    }
    for (const Preset& p : builtin_presets())
      std::printf("%-14s %dD N=%-5d %s\n               %s\n               start %s, expected shape %s\n"
                  "               moduli at N=%d: %s\n%s",
                  p.name.c_str(), p.params.dim, p.params.n, p.title.c_str(), p.provenance.c_str(), p.start.label().c_str(),
                  p.expected_shape ? p.expected_shape->text().c_str() : "(none)", p.params.coefficient_n(),
                  moduli_line(p.params).c_str(),
                  p.fit ? fmt::format("               fitted by erythro at N={}: chi2/dof {:.3g}; erythro presets --show {}\n", p.fit->n,
                                      p.fit->chi2_per_dof, p.name)
                              .c_str()
                        : "");
    return kExitOk;
  };
}

}  // namespace erythro::cli
