#pragma once
#include <string>
#include <string_view>
#include <vector>

#include "erythro/config/model_parameters.hpp"

namespace erythro {

// A named parameter set from the thesis (data/presets.toml), with where it comes from.
struct Preset {
  std::string name;        // e.g. "T3.3"
  std::string title;       // e.g. "Discocyte resting shape, 3D (thesis Table 3.3)"
  std::string provenance;  // table, page, and any reading of scrambled text
  std::string notes;       // ambiguities and how erythro reads them
  ModelParameters params;  // validated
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
