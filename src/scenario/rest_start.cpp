// A resting shape's start: resolving a StartSpec into RestOptions and its record.
#include <algorithm>

#include <fmt/format.h>

#include "erythro/config/presets.hpp"
#include "erythro/core/error.hpp"
#include "erythro/io/mesh_io.hpp"
#include "erythro/scenario/rest_branches.hpp"

namespace erythro {

StartSpec start_of(const RestOptions& o) {
  if (o.start_shape) return {StartSpec::Kind::File, o.start_shape_source.empty() ? "(start shape)" : o.start_shape_source};
  if (o.start_params) return {StartSpec::Kind::Preset, o.start_preset};
  return {};
}

std::vector<StartSpec> rest_start_candidates(const RestOptions& base, const RestBranchOptions& b) {
  std::vector<StartSpec> c = {b.start ? *b.start : start_of(base)};
  for (const StartSpec& s : {b.preset_start, StartSpec{}})
    if (std::find(c.begin(), c.end(), s) == c.end()) c.push_back(s);
  return c;
}

void set_rest_start(RestOptions& o, const StartSpec& s, std::string_view field) {
  o.start_params.reset();
  o.start_preset.clear();
  o.start_shape.reset();
  o.start_shape_source.clear();
  if (s.kind == StartSpec::Kind::Preset) {
    const Preset* start = nullptr;
    std::string names;
    for (const Preset& p : builtin_presets()) {
      if (p.name == s.value) start = &p;
      names += (names.empty() ? "" : ", ") + p.name;
    }
    if (start == nullptr) throw InputError(std::string(field), s.label(), "sphere, a mesh file or preset:NAME with NAME one of: " + names);
    o.start_preset = start->name;
    o.start_params = start->params;
    o.start_params->n = o.params.n;  // the same mesh
    o.start_params->scaling = o.params.scaling;
    o.start_params->mode = o.params.mode;  // read the same way (at its own table N)
    o.start_params->morphology = o.params.morphology;  // the same cell, other coefficients
  } else if (s.kind == StartSpec::Kind::File) {
    o.start_shape = load_membrane(s.value, o.params.dim, o.params.radius_um);
    o.start_shape_source = s.value;
    o.params.n = o.start_shape->num_particles();
  }
}

nlohmann::ordered_json rest_start_json(const RestStartRecord& r) {
  using nlohmann::ordered_json;
  ordered_json j;
  j["path"] = r.path;
  j["origin"] = r.origin;
  j["requested"] = {{"path", r.requested}, {"origin", r.requested_origin}};
  j["expected_shape"] = r.expected_shape.empty() ? ordered_json(nullptr) : ordered_json(r.expected_shape);
  ordered_json bs = ordered_json::array();
  for (const RestBranch& b : r.branches) {
    ordered_json bj;
    bj["start"] = b.start;
    bj["energy_J"] = b.energy_J;
    bj["converged"] = b.converged;
    bj["termination"] = b.termination;
    bj["branch"] = b.branch;
    bj["concavity"] = b.concavity;
    bj["diameter_um"] = b.diameter_um;
    bj["thickness_min_um"] = b.thickness_min_um;
    bj["wall_s"] = b.wall_s;
    bj["matches_expected"] = b.matches_expected;
    bj["kept"] = b.kept;
    bs.push_back(bj);
  }
  j["branches"] = bs;
  j["kept_reason"] = r.kept_reason;
  j["warning"] = r.warning.empty() ? ordered_json(nullptr) : ordered_json(r.warning);
  return j;
}

std::string rest_start_account(const RestStartRecord& r) {
  const RestBranch* kept = nullptr;
  for (const RestBranch& b : r.branches)
    if (b.kept) kept = &b;
  std::string line = fmt::format("start: {} ({})", r.path, r.origin);
  if (r.path != r.requested) line += fmt::format(" after {} ({})", r.requested, r.requested_origin);
  if (kept != nullptr) {
    line += fmt::format("; rested as {} {}", kept->concavity, kept->branch);
    if (!r.expected_shape.empty()) line += kept->matches_expected ? ", the expected class" : ", expected " + r.expected_shape;
  }
  if (r.branches.size() > 1) line += fmt::format("; {} starts tried", r.branches.size());
  if (r.kept_reason.find("not tried") != std::string::npos) line += "; " + r.kept_reason.substr(r.kept_reason.find("; ") + 2);
  return line;
}

}  // namespace erythro
