#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "erythro/config/model_parameters.hpp"
#include "erythro/config/rest_start.hpp"

namespace erythro {

// A named parameter set from the thesis (data/presets.toml), with where it comes from.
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
