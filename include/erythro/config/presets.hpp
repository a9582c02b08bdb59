#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "erythro/config/model_parameters.hpp"
#include "erythro/config/rest_start.hpp"

namespace erythro {

// Where a fitted set comes from (a preset's optional `fit` table): the calibration that produced
// it and how well it fits. Only erythro's own sets have one (issue 18).
struct PresetFit {
  std::string calibration;      // the calibration file, relative to the repository, e.g. "calibrations/erythro/rest-3d.toml"
  std::string erythro_version;  // the erythro that ran it
  int n = 0;                    // the particle count it was fitted at
  std::string checked_at;       // the next N up and what changed there, e.g. "N 7682: D +0.1%, ..."
  double chi2_per_dof = 0;      // of the fitted targets
  std::string residuals;        // per target: RMS residual in sigma (fitted targets)
  std::string held_back;        // per held-back target: RMS residual in sigma (data it was not fitted to)
  std::string uncertainties;    // per fitted modulus: its uncertainty factor (Gauss-Newton, exp(sd of ln))
  std::string correlation;      // the correlation of the fitted moduli' logarithms
  double wall_s = 0;            // calibration wall time on the machine named in `machine`
  std::string machine;          // e.g. "2 cores (Debian 12 VM)"
};

// A named parameter set (data/presets.toml), with where it comes from: the thesis's tables, the
// field's models and erythro's own fitted sets.
struct Preset {
  std::string name;        // e.g. "T3.3"
  std::string title;       // e.g. "Discocyte resting shape, 3D (thesis Table 3.3)"
  std::string provenance;  // table, page, and any reading of scrambled text
  std::string notes;       // ambiguities and how erythro reads them
  ModelParameters params;  // validated
  // The start that gives the thesis's shape (key `start`, default "sphere"): the sphere or
  // "preset:NAME", another preset of the same dimension, radius and reduction (checked at load).
  StartSpec start;
  // The class the thesis's case rests as (key `expected_shape`, e.g. "biconcave
  // oblate-axisymmetric"); none where the shape is not a discocyte or spicules make it meaningless.
  std::optional<ShapeClass> expected_shape;
  // The rule that picks the resting state (key `branch`): "first-expected" (the default: the first
  // start that rests as expected_shape) or "lowest" (the lowest-energy state of every start and the
  // sphere's other paths, scenario/rest_branches.hpp): a fitted set carries the rule it was fitted
  // with, so that a run of the preset rests as the fit did.
  bool branch_lowest = false;
  // A fitted set's provenance (key `fit`, a table); none for the thesis's tables.
  std::optional<PresetFit> fit;
};

// Parses a presets TOML document (format: data/presets.toml). Every value with a dimension is a
// string with its unit. Unknown keys, missing keys, wrong units or invalid values throw
// InputError naming "<source>: preset <name>: <key>".
std::vector<Preset> parse_presets(std::string_view toml_text, std::string_view source_name);

// The presets compiled into the binary from data/presets.toml.
std::string_view embedded_presets_toml();
const std::vector<Preset>& builtin_presets();
// Throws InputError("preset", name, "one of: T3.2, T3.3, ...") when unknown.
const Preset& find_preset(std::string_view name);

}  // namespace erythro
