#pragma once
// Branch control of the resting shape: a preset's case rests on one of several branches
// (e.g. T4.1-3D from the sphere: a triaxial flat disc; continued from T3.3's discocyte: the
// axisymmetric biconcave discocyte 0.05% above it). run_rest_branches runs the start asked for,
// compares the shape with the class the thesis's case rests as, and, when the start was not the
// user's own, tries the other candidates.
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "erythro/config/rest_start.hpp"
#include "erythro/scenario/rest.hpp"

namespace erythro {

struct RestBranchOptions {
  // Run first; none: base's own start as set (set_rest_start, or start_params / start_shape
  // set directly; neither: the sphere).
  std::optional<StartSpec> start = std::nullopt;
  std::string origin = "preset default"; // where it came from: "preset default", "--start", "case file", ...
  bool explicit_start = false;           // the user's own: honoured, never replaced (a warning when off-class)
  StartSpec preset_start = {};           // the preset's default start (a candidate besides the sphere)
  std::optional<ShapeClass> expected = std::nullopt;  // the class of the thesis's case; none: the first start is kept
  bool compare_starts = false;           // run every candidate anyway and list them (kept by the same rule)
  // Keep the lowest-energy state instead (--branch lowest): every candidate runs, and so do three
  // more paths from the sphere (3D: the sphere of N directly, without the coarse-to-fine start;
  // and the coarse-to-fine start with the perturbation's seed + 1 and + 2; 2D: the seeds only),
  // and the converged run with the lowest energy is kept, whatever its class (a warning says when
  // it is not the expected one). For fits and studies whose answer must not depend on the path:
  // a model with several minima otherwise rests on whichever the default path reaches, which may
  // be a state far above the lowest one found (docs/studies/fitted-sets.md).
  bool keep_lowest = false;
  int sphere_n = 0;                      // particles of the other candidates' first stage (0: base.params.n;
                                         // give it when base starts from a file, whose count n follows)
};

// The start a RestOptions is set to: File(start_shape_source) when it has a start shape,
// Preset(start_preset) when it has start coefficients, else the sphere.
StartSpec start_of(const RestOptions& o);

// The candidates in the order they are tried: the start, then the preset's default start, then
// the sphere (each once).
std::vector<StartSpec> rest_start_candidates(const RestOptions& base, const RestBranchOptions& branches);

// Sets o's start (start_params, start_preset, start_shape, start_shape_source) to s, replacing
// any: the sphere clears it; "preset:NAME" takes NAME's coefficients with o's n, scaling and
// morphology (the same cell, other coefficients; an unknown name throws InputError(field, ...)
// listing the presets); a file is loaded with o's dimension and radius (load_membrane) and
// o.params.n becomes its particle count.
void set_rest_start(RestOptions& o, const StartSpec& s, std::string_view field = "--start");

// Runs base (its params, refinement, minimiser) from each candidate start as the rule says (the
// first from base's own start unless branches.start is given), and returns the kept run with its `start` record:
// - an explicit start is kept whatever it gives; if it is not of the expected class the record's
//   warning says so and names a start to try;
// - otherwise the first candidate that converges to the expected class is kept (no expectation:
//   the first); if none does, the lowest-energy converged one (or the first if none converged),
//   with a warning;
// - compare_starts: every candidate runs and is listed, kept by the same rule;
// - keep_lowest: every candidate and the sphere's other paths run; the lowest-energy converged one
//   is kept, whatever its class (warned when off-class); an explicit start is one of the
//   candidates, not kept as such.
// Candidates other than the first whose start is refused for this model (another dimension,
// radius or reduction) are skipped and named in kept_reason. InputErrors of the first start
// (refused before computing) propagate.
RestResult run_rest_branches(const RestOptions& base, const RestBranchOptions& branches);

// The "start" block of summary.json: path, origin, requested {path, origin}, expected_shape,
// branches [{start, energy_J, converged, termination, branch, concavity, diameter_um,
// thickness_min_um, wall_s, matches_expected, kept}], kept_reason, warning (null when none).
nlohmann::ordered_json rest_start_json(const RestStartRecord& record);

// One line for a terminal: "start: preset:T3.3 (preset default); rested as biconcave
// oblate-axisymmetric, the expected class".
std::string rest_start_account(const RestStartRecord& record);

}  // namespace erythro
