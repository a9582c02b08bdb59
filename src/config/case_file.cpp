#include "erythro/config/case_file.hpp"

#include <algorithm>
#include <cstdlib>
#include <utility>
#include <cerrno>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include <fmt/format.h>

#include "erythro/config/coefficient_table.hpp"
#include "erythro/config/moduli_table.hpp"
#include "erythro/config/presets.hpp"
#include "erythro/config/scenario_registry.hpp"
#include "erythro/core/error.hpp"
#include "model_keys.hpp"
#include "toml_document.hpp"

namespace erythro {
namespace {

using config_detail::ModelKeyStatus;
using config_detail::TomlNode;

constexpr std::string_view kMinimizers[] = {"fire", "lbfgs", "damped", "newton", "lbfgs-newton"};
constexpr std::string_view kRunKeys[] = {"refine", "minimizer",      "force_tolerance", "max_iterations", "seed",
                                         "perturbation", "snapshot_every", "start",           "coarse_start",
                                         "multilevel"};

// A level setting's text: "auto", "off" or a particle count, given as a string or an integer
// (checked against the run's N where the rest is set up).
std::string read_level_setting(const TomlNode& member, const std::string& field) {
  return member.type == TomlNode::Type::Integer ? std::to_string(config_detail::read_integer(member, field))
                                                : config_detail::read_string(member, field);
}

template <std::size_t N>
bool contains(const std::string_view (&list)[N], std::string_view name) {
  for (std::string_view s : list)
    if (s == name) return true;
  return false;
}

template <std::size_t N>
std::string join(const std::string_view (&list)[N]) {
  return config_detail::join(std::vector<std::string_view>(std::begin(list), std::end(list)));
}

int read_int_in(const TomlNode& node, const std::string& field, std::int64_t min, const char* allowed) {
  const std::int64_t v = config_detail::read_integer(node, field);
  if (v < min || v > std::numeric_limits<int>::max()) throw InputError(field, node.text, allowed);
  return static_cast<int>(v);
}

void read_case_table(const TomlNode& table, const std::string& source, CaseFile& out) {
  for (const TomlNode& member : table.members) {
    const std::string field = fmt::format("{}: case.{}", source, member.key);
    if (member.key == "scenario") {
      out.scenario = config_detail::read_string(member, field);
      const ScenarioInfo* s = find_scenario(out.scenario);
      if (s == nullptr || !s->case_file) throw InputError(field, out.scenario, "one of: " + join_names(case_file_scenario_names()));
    } else if (member.key == "preset") {
      out.preset = config_detail::read_string(member, field);
    } else {
      throw InputError(field, member.text, "unknown key in [case]; allowed: scenario, preset");
    }
  }
  if (table.find("scenario") == nullptr)
    throw InputError(source + ": case.scenario", "(missing)", "a required key; one of: " + join_names(case_file_scenario_names()));
  if (table.find("preset") == nullptr) {
    std::string names;
    for (const Preset& p : builtin_presets()) names += (names.empty() ? "" : ", ") + p.name;
    throw InputError(source + ": case.preset", "(missing)", "a required key; one of: " + names);
  }
}

void read_model_table(const TomlNode& table, const std::string& source, const Preset& preset, CaseFile& out) {
  const int dim = preset.params.dim;
  const std::string keys = config_detail::join(config_detail::model_keys(dim));
  for (const TomlNode& member : table.members) {
    const std::string field = fmt::format("{}: model.{}", source, member.key);
    if (member.key == "dim")
      throw InputError(field, member.text,
                       fmt::format("not settable: the dimension comes from the preset ({} is {}D); choose a preset "
                                   "of the other dimension instead; [model] keys: {}",
                                   preset.name, dim, keys));
    switch (config_detail::read_model_key(member, dim, field, out.model)) {
      case ModelKeyStatus::Stored: break;
      case ModelKeyStatus::OtherDimension:
        throw InputError(field, member.text,
                         fmt::format("a key of {}D models, but preset {} is {}D; its [model] keys: {}",
                                     dim == 2 ? 3 : 2, preset.name, dim, keys));
      case ModelKeyStatus::Unknown:
        throw InputError(field, member.text,
                         fmt::format("unknown key in [model] for {}D preset {}; allowed: {}", dim, preset.name, keys));
    }
  }
  try {
    (void)apply_overrides(preset.params, out.model);
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: model.{}", source, e.field()), e.value(), e.allowed());
  }
}

constexpr std::string_view kMorphologyKeys[] = {"stage", "N_spic", "r_spic", "L_spic", "N_web", "N_sec",
                                                "d0", "k_d", "dP_ref", "L_i", "k_r", "da0"};

// One [morphology] key into out; false for an unknown key.
bool read_morphology_key(const TomlNode& node, const std::string& field, MorphologySettings& out) {
  const std::string& k = node.key;
  auto count = [&](const char* allowed) { return read_int_in(node, field, 0, allowed); };
  if (k == "stage") out.stage = config_detail::read_string(node, field);
  else if (k == "N_spic") out.n_spic = count("an integer >= 0 (number of spicule regions)");
  else if (k == "N_web") out.n_web = count("an integer >= 0 (rings of edges per region; 0 = from L_spic, Eq. 7.6)");
  else if (k == "N_sec") out.n_sec = count("an integer >= 0 (leaflet sections; 0 = term off)");
  else if (k == "r_spic") out.r_spic_um = config_detail::read_quantity(node, QuantityKind::Length, field);
  else if (k == "L_spic") out.l_spic_um = config_detail::read_quantity(node, QuantityKind::Length, field);
  else if (k == "d0") out.d0_um = config_detail::read_quantity(node, QuantityKind::Length, field);
  else if (k == "dP_ref") out.dp_ref_um = config_detail::read_quantity(node, QuantityKind::Length, field);
  else if (k == "L_i") out.l_i_um = config_detail::read_quantity(node, QuantityKind::Length, field);
  else if (k == "k_d") out.k_d = config_detail::read_quantity(node, QuantityKind::Energy, field);
  else if (k == "k_r") out.k_r = config_detail::read_quantity(node, QuantityKind::Energy, field);
  else if (k == "da0") out.da0 = config_detail::read_number(node, field);
  else return false;
  return true;
}

void read_morphology_table(const TomlNode& table, const std::string& source, const Preset& preset, CaseFile& out) {
  for (const TomlNode& member : table.members) {
    const std::string field = fmt::format("{}: morphology.{}", source, member.key);
    if (!read_morphology_key(member, field, out.morphology))
      throw InputError(field, member.text, "unknown key in [morphology]; allowed: " + join(kMorphologyKeys));
  }
  try {
    (void)apply_morphology(apply_overrides(preset.params, out.model), out.morphology);
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: morphology.{}", source, e.field()), e.value(), e.allowed());
  }
}

void read_run_table(const TomlNode& table, const std::string& source, RunSettings& out) {
  for (const TomlNode& member : table.members) {
    const std::string field = fmt::format("{}: run.{}", source, member.key);
    if (member.key == "refine") {
      out.refine = read_int_in(member, field, 0, "an integer >= 0 (number of adaptive refinements)");
    } else if (member.key == "minimizer") {
      const std::string& name = config_detail::read_string(member, field);
      if (!contains(kMinimizers, name)) throw InputError(field, name, "one of: " + join(kMinimizers));
      out.minimizer = name;
    } else if (member.key == "force_tolerance") {
      const double tol = config_detail::read_number(member, field);
      if (!std::isfinite(tol) || !(tol > 0.0))
        throw InputError(field, member.text, "a finite number > 0 (relative to the force scale)");
      out.force_tolerance = tol;
    } else if (member.key == "max_iterations") {
      const std::int64_t iterations = config_detail::read_integer(member, field);
      if (iterations <= 0 || iterations > std::numeric_limits<long>::max())
        throw InputError(field, member.text, "an integer > 0");
      out.max_iterations = static_cast<long>(iterations);
    } else if (member.key == "seed") {
      const std::int64_t seed = config_detail::read_integer(member, field);
      if (seed < 0) throw InputError(field, member.text, "an integer >= 0");
      out.seed = static_cast<std::uint64_t>(seed);
    } else if (member.key == "perturbation") {
      const double amplitude = config_detail::read_quantity(member, QuantityKind::Length, field);
      if (!(amplitude >= 0.0)) throw InputError(field, member.text, "a length >= 0, e.g. \"1 nm\"");
      out.perturbation_um = amplitude;
    } else if (member.key == "snapshot_every") {
      out.snapshot_every =
          read_int_in(member, field, 0, "an integer >= 0 (iterations between VTK snapshots; 0 = none)");
    } else if (member.key == "start") {
      out.start = parse_start(config_detail::read_string(member, field), field);
    } else if (member.key == "coarse_start") {
      out.coarse_start = read_level_setting(member, field);
    } else if (member.key == "multilevel") {
      out.multilevel = read_level_setting(member, field);
    } else {
      throw InputError(field, member.text, "unknown key in [run]; allowed: " + join(kRunKeys));
    }
  }
}

}  // namespace

CaseFile parse_case_toml(std::string_view text, std::string_view source_name) {
  const std::string source(source_name);
  const TomlNode document = config_detail::parse_toml_document(text, source_name);
  const TomlNode* case_table = nullptr;
  const TomlNode* model_table = nullptr;
  const TomlNode* run_table = nullptr;
  const TomlNode* morphology_table = nullptr;
  for (const TomlNode& entry : document.members) {
    const std::string field = fmt::format("{}: {}", source, entry.key);
    if (entry.type != TomlNode::Type::Table)
      throw InputError(field, entry.text, "keys belong in a table: [case], [model], [morphology] or [run]");
    if (entry.key == "case") {
      case_table = &entry;
    } else if (entry.key == "model") {
      model_table = &entry;
    } else if (entry.key == "run") {
      run_table = &entry;
    } else if (entry.key == "morphology") {
      morphology_table = &entry;
    } else {
      throw InputError(field, entry.text, "unknown table; allowed: [case], [model], [morphology], [run]");
    }
  }
  if (case_table == nullptr)
    throw InputError(source + ": case", "(missing)", "a required table: [case] with scenario and preset");

  CaseFile out;
  read_case_table(*case_table, source, out);
  const Preset* preset = nullptr;
  try {
    preset = &find_preset(out.preset);
  } catch (const InputError& e) {
    throw InputError(source + ": case.preset", e.value(), e.allowed());
  }
  if (model_table != nullptr) read_model_table(*model_table, source, *preset, out);
  if (morphology_table != nullptr) read_morphology_table(*morphology_table, source, *preset, out);
  if (run_table != nullptr) read_run_table(*run_table, source, out.run);
  return out;
}

CaseFile load_case_file(const std::filesystem::path& path) {
  std::error_code ec;
  // A case file that cannot be read is an input refused before computing (exit 2), as a
  // missing mesh or study file is.
  if (std::filesystem::is_directory(path, ec)) throw InputError("case file", path.string(), "a file, not a directory");
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int err = errno;
    throw InputError("case file", path.string(),
                     fmt::format("an existing, readable file ({})",
                                 err != 0 ? std::generic_category().message(err) : std::string("cannot open")));
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError("case file", path.string(), "a readable file (read error)");
  return parse_case_toml(text.str(), path.string());
}

namespace {

std::string trimmed(std::string_view s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t");
  return std::string(s.substr(b, e - b + 1));
}

// Splits "KEY=VALUE"; throws InputError(field, text, allowed) without '='.
std::pair<std::string, std::string> split_assignment(std::string_view text, const std::string& field,
                                                     const std::string& allowed) {
  const auto eq = text.find('=');
  if (eq == std::string_view::npos) throw InputError(field, std::string(text), allowed);
  return {trimmed(text.substr(0, eq)), trimmed(text.substr(eq + 1))};
}

// A command-line VALUE as the TOML node it would be in a file: a number when it parses as one
// (integer without '.', 'e', 'E'), else a string (a quantity with its unit, a name).
TomlNode command_line_node(const std::string& key, const std::string& value) {
  TomlNode node;
  node.key = key;
  node.text = value;
  char* end = nullptr;
  const double number = std::strtod(value.c_str(), &end);
  if (!value.empty() && end == value.c_str() + value.size()) {
    node.number = number;
    const bool integral = value.find_first_of(".eE") == std::string::npos;
    node.type = integral ? TomlNode::Type::Integer : TomlNode::Type::Float;
    if (integral) node.integer = std::strtoll(value.c_str(), nullptr, 10);
  } else {
    node.type = TomlNode::Type::String;
  }
  return node;
}

}  // namespace

void parse_model_setting(std::string_view assignment, int dim, ModelOverrides& out) {
  const std::string keys = config_detail::join(config_detail::model_keys(dim));
  const auto [key, value] =
      split_assignment(assignment, "--set", "KEY=VALUE with a [model] key and its unit, e.g. k_B=5.3e-15J/rad; keys: " + keys);
  const TomlNode node = command_line_node(key, value);
  const std::string field = "--set " + key;
  switch (config_detail::read_model_key(node, dim, field, out)) {
    case ModelKeyStatus::Stored: return;
    case ModelKeyStatus::OtherDimension:
      throw InputError(field, value, fmt::format("a key of {}D models; this model is {}D, its keys: {}", dim == 2 ? 3 : 2, dim, keys));
    case ModelKeyStatus::Unknown: throw InputError(field, value, "a [model] key; allowed: " + keys);
  }
}

bool MorphologySettings::empty() const {
  return !stage && !n_spic && !n_web && !n_sec && !r_spic_um && !l_spic_um && !d0_um && !k_d && !dp_ref_um && !l_i_um &&
         !k_r && !da0;
}

std::vector<std::string_view> morphology_key_names() { return {std::begin(kMorphologyKeys), std::end(kMorphologyKeys)}; }
std::string morphology_keys() { return join(kMorphologyKeys); }

std::vector<std::string_view> stiffness_keys(int dim) {
  std::vector<std::string_view> out = coefficient_keys(dim);
  for (const ModulusRow* row : modulus_rows(dim))
    if (row->member != &MembraneModuli::K && row->member != &MembraneModuli::nu) out.push_back(row->key);
  return out;
}

void parse_morphology_setting(std::string_view assignment, MorphologySettings& out) {
  const auto [key, value] = split_assignment(assignment, "--morphology",
                                             "KEY=VALUE with a [morphology] key and its unit, e.g. r_spic=0.25um; keys: " + morphology_keys());
  const TomlNode node = command_line_node(key, value);
  if (!read_morphology_key(node, "--morphology " + key, out))
    throw InputError("--morphology " + key, value, "a [morphology] key; allowed: " + morphology_keys());
}

ModelParameters apply_morphology(ModelParameters p, const MorphologySettings& s, bool check_count) {
  if (s.stage) {
    p.morphology = find_stage(*s.stage, p.dim).morphology;
  }
  Morphology& m = p.morphology;
  if (!s.empty() && !s.stage) m.stage.clear();
  if (s.n_spic) m.spicules.count = *s.n_spic;
  if (s.r_spic_um) m.spicules.tip_radius_um = *s.r_spic_um;
  if (s.l_spic_um) m.spicules.perimeter_um = *s.l_spic_um;
  if (s.n_web) m.spicules.web_rings = *s.n_web;
  if (s.n_sec) m.leaflet.sections = *s.n_sec;
  if (s.d0_um) m.leaflet.offset_um = *s.d0_um;
  if (s.k_d) m.leaflet.stiffness = *s.k_d;
  if (s.dp_ref_um) m.leaflet.target_um = *s.dp_ref_um;
  if (s.l_i_um) m.leaflet.section_length_um = *s.l_i_um;
  if (s.k_r) m.area_difference.stiffness = *s.k_r;
  if (s.da0) m.area_difference.reduced_target = *s.da0;
  if (s.stage && (s.n_spic || s.r_spic_um || s.l_spic_um || s.n_web || s.n_sec || s.k_r || s.da0))
    m.stage = *s.stage + " (modified)";
  p.validate(check_count);
  return p;
}

void scale_coefficient(ModelParameters& params, std::string_view assignment) {
  const std::string keys = params.family != ModelFamily::Cgpm ? std::string("mu, kappa") : config_detail::join(stiffness_keys(params.dim));
  const auto [key, value] = split_assignment(assignment, "--scale", "KEY=FACTOR, e.g. k_B=0.1; keys: " + keys);
  char* end = nullptr;
  const double factor = std::strtod(value.c_str(), &end);
  if (value.empty() || end != value.c_str() + value.size() || !std::isfinite(factor) || !(factor > 0))
    throw InputError("--scale " + key, value, "a finite factor > 0");
  if (params.family != ModelFamily::Cgpm) {  // a field family scales its own moduli
    if (key == "mu") params.field.mu *= factor;
    else if (key == "kappa") params.field.kappa *= factor;
    else throw InputError("--scale " + key, value, fmt::format("a stiffness key of model {}: {}", to_string(params.family), keys));
    params.validate();
    return;
  }
  const std::vector<std::string_view> allowed = stiffness_keys(params.dim);
  if (std::find(allowed.begin(), allowed.end(), key) == allowed.end())
    throw InputError("--scale " + key, value, fmt::format("a {}D stiffness key: {}", params.dim, keys));
  const ModulusRow* modulus = find_modulus(key);
  const CoefficientRow* row = find_coefficient(modulus != nullptr ? modulus->coefficient : std::string_view(key), params.dim);
  const std::vector<const ModulusRow*> given = given_moduli_of(params, row->key);
  if (given.empty()) {
    params.*row->member *= factor;
  } else {
    const ModulusRow* g = given.front();
    if (g->member == &MembraneModuli::K || g->member == &MembraneModuli::nu)
      throw InputError("--scale " + key, value,
                       fmt::format("a term given by {} cannot be scaled (the local-area share is not given); give K_A "
                                   "instead of {}, or set the value itself",
                                   g->key, g->key));
    *(params.moduli.*g->member) *= factor;
  }
  params.validate();
}

namespace {

// The family part of apply_overrides: the family named (its published defaults where it changes),
// then its keys. mu and kappa are the family's moduli; the CGPM's coefficients and other moduli
// are refused.
void apply_field_overrides(ModelParameters& base, const ModelOverrides& o) {
  if (o.family && *o.family != base.family) {
    base.family = *o.family;
    if (base.family != ModelFamily::Cgpm) base.field = default_field_model(base.family);
  }
  const std::string family = to_string(base.family);
  auto family_keys = [&] {
    std::vector<std::string_view> keys;
    for (std::string_view k : field_model_keys())
      if (k != "model" && family_uses(base.family, k)) keys.push_back(k);
    return config_detail::join(keys);
  };
  auto check_key = [&](std::string_view key, const std::string& value) {
    if (base.family == ModelFamily::Cgpm)
      throw InputError(std::string(key), value, "a key of the field model families: set model = fedosov2010 or lim2002 first");
    if (!family_uses(base.family, key))
      throw InputError(std::string(key), value, fmt::format("a key of model {}: {}", family, family_keys()));
  };
  if (base.family != ModelFamily::Cgpm) {
    for (const auto& [key, value] : o.coefficients)
      throw InputError(key, fmt::format("{:g}", value),
                       fmt::format("not a key of model {} (a CGPM coefficient); its keys: {}", family, family_keys()));
    for (const auto& [key, value] : o.moduli) {
      if (key == "mu") base.field.mu = value;
      else if (key == "kappa") base.field.kappa = value;
      else
        throw InputError(key, fmt::format("{:g}", value), fmt::format("not a key of model {} (a CGPM modulus); its keys: {}", family, family_keys()));
    }
    if (o.alpha0_deg)
      throw InputError("alpha0", fmt::format("{:g} deg", *o.alpha0_deg), fmt::format("not a key of model {}; its keys: {}", family, family_keys()));
  }
  if (o.spring) {
    check_key("spring", to_string(*o.spring));
    base.field.spring = *o.spring;
  }
  if (o.reference_shape) {
    check_key("reference_shape", to_string(*o.reference_shape));
    base.field.reference = *o.reference_shape;
  }
  FieldModel& f = base.field;
  for (const auto& [key, value] : o.field) {
    check_key(key, fmt::format("{:g}", value));
    if (key == "area_global") f.area_global = value;
    else if (key == "area_local") f.area_local = value;
    else if (key == "volume") f.volume = value;
    else if (key == "reference_v") f.reference_v = value;
    else if (key == "x0") f.x0 = value;
    else if (key == "m_pow") f.m = value;
    else if (key == "theta0") f.theta0_rad = value * M_PI / 180.0;
    else if (key == "temperature") f.temperature_K = value;
    else if (key == "K_alpha") f.k_alpha = value;
    else if (key == "a3") f.a3 = value;
    else if (key == "a4") f.a4 = value;
    else if (key == "b1") f.b1 = value;
    else if (key == "b2") f.b2 = value;
    else if (key == "kappa_ratio") f.kappa_ratio = value;
    else if (key == "delta_a0") f.delta_a0 = value;
  }
}

}  // namespace

ModelParameters apply_overrides(ModelParameters base, const ModelOverrides& overrides) {
  if (overrides.n) base.n = *overrides.n;
  if (overrides.radius_um) base.radius_um = *overrides.radius_um;
  if (overrides.reduction) base.reduction = *overrides.reduction;
  apply_field_overrides(base, overrides);
  if (base.family != ModelFamily::Cgpm) {
    if (overrides.scaling) base.scaling = *overrides.scaling;
    if (overrides.mode) base.mode = *overrides.mode;
    base.validate();
    return base;
  }
  for (const auto& [key, value] : overrides.coefficients) {
    const CoefficientRow* row = find_coefficient(key, base.dim);
    if (row == nullptr)
      throw InputError(key, fmt::format("{:g}", value),
                       fmt::format("a {}D coefficient key: {}", base.dim, config_detail::join(coefficient_keys(base.dim))));
    base.*row->member = value;
    for (const ModulusRow* m : given_moduli_of(base, row->key)) base.moduli.*m->member = std::nullopt;  // the coefficient replaces it
  }
  int area_moduli = 0;
  for (const char* k : {"K", "K_A", "nu"}) area_moduli += static_cast<int>(overrides.moduli.count(k));
  if (area_moduli > 1)
    throw InputError("K", "more than one of K, K_A, nu",
                     "one of K (total area modulus), K_A (the local-area term's share) or nu (Poisson ratio): each sets the local-area term");
  for (const auto& [key, value] : overrides.moduli) {
    const ModulusRow* row = find_modulus(key);
    if (row == nullptr || row->dim != base.dim)
      throw InputError(key, fmt::format("{:g}", value),
                       fmt::format("a {}D modulus key: {}", base.dim, config_detail::join(modulus_keys(base.dim))));
    if (overrides.coefficients.count(row->coefficient) != 0)
      throw InputError(key, fmt::format("{:g} {}", value / row->internal_per_si, row->si_unit),
                       fmt::format("not together with {} (both set the {} term): give the modulus or the coefficient",
                                   row->coefficient, row->coefficient));
    for (const ModulusRow* m : given_moduli_of(base, row->coefficient)) base.moduli.*m->member = std::nullopt;
    base.moduli.*row->member = value;
  }
  if (overrides.alpha0_deg) base.alpha0_deg = *overrides.alpha0_deg;
  if (overrides.scaling) base.scaling = *overrides.scaling;
  if (overrides.mode) base.mode = *overrides.mode;
  base.validate();
  return base;
}

}  // namespace erythro
