#include "erythro/config/presets.hpp"

#include <algorithm>
#include <iterator>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "erythro/config/case_file.hpp"
#include "erythro/config/coefficient_table.hpp"
#include "erythro/config/model_family.hpp"
#include "erythro/config/moduli_table.hpp"
#include "erythro/core/error.hpp"
#include "model_keys.hpp"
#include "toml_document.hpp"

namespace erythro {
namespace {

using config_detail::ModelKeyStatus;
using config_detail::TomlNode;

constexpr std::string_view kTextKeys[] = {"title", "provenance", "notes"};

std::string allowed_keys(int dim) {
  return fmt::format("title, provenance, notes, start, expected_shape, branch, fit, dim, {}",
                     config_detail::join(config_detail::model_keys(dim)));
}

// The `fit` table of a fitted set. Every key is required except checked_at and held_back.
PresetFit read_fit(const TomlNode& t, const std::string& field) {
  if (t.type != TomlNode::Type::Table) throw InputError(field, t.text, "a table [\"NAME\".fit] with the calibration's provenance");
  constexpr std::string_view kKeys[] = {"calibration", "erythro_version", "n", "checked_at", "chi2_per_dof", "residuals",
                                        "held_back", "uncertainties", "correlation", "wall_s", "machine"};
  for (const TomlNode& m : t.members)
    if (std::find(std::begin(kKeys), std::end(kKeys), m.key) == std::end(kKeys))
      throw InputError(field + "." + m.key, m.text,
                       "unknown key; allowed: calibration, erythro_version, n, checked_at, chi2_per_dof, residuals, held_back, "
                       "uncertainties, correlation, wall_s, machine");
  auto need = [&](const char* key) -> const TomlNode& {
    const TomlNode* v = t.find(key);
    if (v == nullptr) throw InputError(field + "." + key, "(missing)", "a required key of a fitted set's provenance");
    return *v;
  };
  auto text = [&](const char* key, bool required) {
    if (const TomlNode* v = t.find(key)) return config_detail::read_string(*v, field + "." + key);
    if (required) need(key);
    return std::string();
  };
  PresetFit f;
  f.calibration = text("calibration", true);
  f.erythro_version = text("erythro_version", true);
  f.n = static_cast<int>(config_detail::read_integer(need("n"), field + ".n"));
  if (f.n < 4) throw InputError(field + ".n", need("n").text, "the particle count the set was fitted at (>= 4)");
  f.checked_at = text("checked_at", false);
  f.chi2_per_dof = config_detail::read_number(need("chi2_per_dof"), field + ".chi2_per_dof");
  f.residuals = text("residuals", true);
  f.held_back = text("held_back", false);
  f.uncertainties = text("uncertainties", true);
  f.correlation = text("correlation", true);
  f.wall_s = config_detail::read_number(need("wall_s"), field + ".wall_s");
  f.machine = text("machine", true);
  if (!(f.chi2_per_dof >= 0)) throw InputError(field + ".chi2_per_dof", need("chi2_per_dof").text, "a number >= 0");
  if (!(f.wall_s >= 0)) throw InputError(field + ".wall_s", need("wall_s").text, "seconds >= 0");
  return f;
}

Preset read_preset(const TomlNode& table, const std::string& source) {
  const std::string prefix = fmt::format("{}: preset {}: ", source, table.key);
  Preset preset;
  preset.name = table.key;

  const TomlNode* dim_node = table.find("dim");
  if (dim_node == nullptr) throw InputError(prefix + "dim", "(missing)", "a required key: 2 (ring) or 3 (surface)");
  const std::int64_t dim64 = config_detail::read_integer(*dim_node, prefix + "dim");
  if (dim64 != 2 && dim64 != 3) throw InputError(prefix + "dim", dim_node->text, "2 (ring) or 3 (surface)");
  const int dim = static_cast<int>(dim64);
  const int other_dim = dim == 2 ? 3 : 2;

  ModelOverrides model;
  for (const TomlNode& member : table.members) {
    const std::string field = prefix + member.key;
    if (member.key == "dim") continue;
    if (member.key == "title") {
      preset.title = config_detail::read_string(member, field);
    } else if (member.key == "provenance") {
      preset.provenance = config_detail::read_string(member, field);
    } else if (member.key == "notes") {
      preset.notes = config_detail::read_string(member, field);
    } else if (member.key == "start") {
      preset.start = parse_start(config_detail::read_string(member, field), field);
      if (preset.start.kind == StartSpec::Kind::File)
        throw InputError(field, member.text, "sphere or preset:NAME (a preset's start cannot be a file)");
    } else if (member.key == "expected_shape") {
      preset.expected_shape = parse_shape_class(config_detail::read_string(member, field), dim, field);
    } else if (member.key == "branch") {
      const std::string rule = config_detail::read_string(member, field);
      if (rule != "lowest" && rule != "first-expected") throw InputError(field, member.text, "first-expected (the default) or lowest");
      preset.branch_lowest = rule == "lowest";
    } else if (member.key == "fit") {
      preset.fit = read_fit(member, field);
    } else {
      switch (config_detail::read_model_key(member, dim, field, model)) {
        case ModelKeyStatus::Stored: break;
        case ModelKeyStatus::OtherDimension:
          throw InputError(field, member.text,
                           fmt::format("a key of {}D presets, but this preset has dim = {}; its keys: {}", other_dim,
                                       dim, allowed_keys(dim)));
        case ModelKeyStatus::Unknown:
          throw InputError(field, member.text, fmt::format("unknown key; allowed: {}", allowed_keys(dim)));
      }
    }
  }

  std::vector<std::string_view> required(std::begin(kTextKeys), std::end(kTextKeys));
  // A field family's preset (model = "fedosov2010", ...) needs no CGPM coefficients nor alpha0:
  // its family's defaults stand where it gives no value.
  const bool field_family = model.family && *model.family != ModelFamily::Cgpm;
  const std::vector<std::string_view> family_keys = field_model_keys();
  for (std::string_view k : config_detail::model_keys(dim)) {
    if (k == "scaling" || k == "coefficients" || find_modulus(k) != nullptr) continue;
    if (std::find(family_keys.begin(), family_keys.end(), k) != family_keys.end()) continue;
    if (field_family && (find_coefficient(k) != nullptr || k == "alpha0")) continue;
    // A coefficient whose term is given by a modulus (mu for k_L, ...) is not needed, and may not be
    // given beside it (apply_overrides refuses both).
    const bool by_modulus = std::any_of(model.moduli.begin(), model.moduli.end(), [&](const auto& m) {
      const ModulusRow* row = find_modulus(m.first);
      return row != nullptr && row->coefficient == k;
    });
    if (by_modulus) continue;
    required.push_back(k);
  }
  for (std::string_view k : required) {
    if (table.find(k) == nullptr)
      throw InputError(prefix + std::string(k), "(missing)",
                       fmt::format("a required key of a {}D preset (required: dim, {}, each coefficient or a modulus of "
                                   "its term; optional: scaling, coefficients, start, expected_shape, branch, fit)",
                                   dim,
                                   config_detail::join(required)));
  }

  ModelParameters base;
  base.dim = dim;
  // A preset's coefficients are its table's: read as moduli (the same physics at any N) unless it
  // says `coefficients = "literal"`; table_n is its N.
  base.mode = CoefficientMode::Moduli;
  try {
    preset.params = apply_overrides(base, model);
    preset.params.table_n = preset.params.n;
    preset.params.table_radius_um = preset.params.radius_um;
  } catch (const InputError& e) {
    throw InputError(prefix + e.field(), e.value(), e.allowed());
  }
  return preset;
}

// A preset's start preset must be another preset of the document with its dimension, radius and
// reduction (the same reference shape).
void check_start_presets(const std::vector<Preset>& presets, const std::string& source) {
  std::string names;
  for (const Preset& p : presets) names += (names.empty() ? "" : ", ") + p.name;
  for (const Preset& p : presets) {
    if (p.start.kind != StartSpec::Kind::Preset) continue;
    const std::string field = fmt::format("{}: preset {}: start", source, p.name);
    const auto it = std::find_if(presets.begin(), presets.end(), [&](const Preset& q) { return q.name == p.start.value; });
    if (it == presets.end())
      throw InputError(field, p.start.label(), "sphere or preset:NAME with NAME one of: " + names);
    if (it->name == p.name) throw InputError(field, p.start.label(), "another preset (a preset cannot start from itself)");
    const ModelParameters &a = p.params, &b = it->params;
    if (a.dim != b.dim || a.radius_um != b.radius_um || a.reduction != b.reduction)
      throw InputError(field, p.start.label(),
                       fmt::format("a preset of the same dimension, radius and reduction ({}D, {} um, {}); {} is {}D, {} um, {}",
                                   a.dim, a.radius_um, a.reduction, it->name, b.dim, b.radius_um, b.reduction));
  }
}

}  // namespace

std::vector<Preset> parse_presets(std::string_view toml_text, std::string_view source_name) {
  const std::string source(source_name);
  const TomlNode document = config_detail::parse_toml_document(toml_text, source_name);
  std::vector<Preset> presets;
  for (const TomlNode& entry : document.members) {
    if (entry.type != TomlNode::Type::Table)
      throw InputError(fmt::format("{}: {}", source, entry.key), entry.text,
                       "a preset table such as [\"T3.3\"]; top-level keys are not allowed");
    presets.push_back(read_preset(entry, source));
  }
  check_start_presets(presets, source);
  return presets;
}

const std::vector<Preset>& builtin_presets() {
  static const std::vector<Preset> presets = parse_presets(embedded_presets_toml(), "built-in data/presets.toml");
  return presets;
}

const Preset& find_preset(std::string_view name) {
  const std::vector<Preset>& presets = builtin_presets();
  std::string names;
  for (const Preset& p : presets) {
    if (p.name == name) return p;
    if (!names.empty()) names += ", ";
    names += p.name;
  }
  throw InputError("preset", std::string(name), "one of: " + names);
}

}  // namespace erythro
