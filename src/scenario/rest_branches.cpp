// Branch control of the resting shape (see scenario/rest_branches.hpp).
#include "erythro/scenario/rest_branches.hpp"

#include <algorithm>
#include <utility>
#include <cmath>

#include <fmt/format.h>

#include "erythro/core/error.hpp"
#include "erythro/core/units.hpp"
#include "erythro/energy/build_energy_model.hpp"

namespace erythro {
namespace {

// The record of one start's run: its energy with the run's own coefficients on its final mesh.
RestBranch describe_branch(const StartSpec& s, const RestResult& r, const ModelParameters& params,
                           const std::optional<ShapeClass>& expected) {
  RestBranch b;
  b.start = s.label();
  ModelParameters p = params;
  p.n = r.membrane.num_particles();  // the k/N switch follows the final count, as run_rest's stages
  const EnergyModel model = build_energy_model(r.membrane, p);
  b.energy_J = units::to_joule(
      model.evaluate({r.membrane.positions.data(), static_cast<std::size_t>(r.membrane.positions.size())}, {}));
  b.converged = r.converged;
  b.termination = r.termination;
  b.branch = r.metrics.branch;
  b.concavity = r.metrics.concavity;
  b.diameter_um = r.metrics.diameter_um;
  b.thickness_min_um = r.metrics.thickness_min_um;
  b.wall_s = r.wall_s;
  b.matches_expected = r.converged && (!expected || (ShapeClass{b.concavity, b.branch} == *expected));
  return b;
}

std::string shape_text(const RestBranch& b) { return b.concavity + " " + b.branch; }

// The start to suggest when the kept shape is off-class: a candidate that matched, else the
// preset's default, else the sphere (whichever is not the one kept).
std::string suggestion(const std::vector<RestBranch>& tried, const RestBranchOptions& o, const std::string& kept) {
  for (const RestBranch& b : tried)
    if (b.matches_expected && b.start != kept) return b.start;
  if (o.preset_start.label() != kept) return o.preset_start.label();
  if (kept != "sphere") return "sphere";
  return "";
}


// Which of the starts tried to keep, and why (the rule of run_rest_branches).
std::pair<std::size_t, std::string> choose_kept(const std::vector<RestBranch>& tried, const RestBranchOptions& o) {
  if (o.keep_lowest) {
    std::optional<std::size_t> best;
    for (std::size_t k = 0; k < tried.size(); ++k) {
      if (!tried[k].converged || !std::isfinite(tried[k].energy_J)) continue;
      if (!best || tried[k].energy_J < tried[*best].energy_J) best = k;
    }
    if (best)
      return {*best, fmt::format("--branch lowest: the lowest-energy converged state of the {} paths tried, whatever its class", tried.size())};
    return {0, "--branch lowest: no path converged: the first is kept"};
  }
  if (o.explicit_start) return {0, fmt::format("the start given ({}) is kept as asked", o.origin)};
  if (!o.expected) return {0, "no expected class: the first start is kept"};
  const std::string expected = o.expected->text();
  std::optional<std::size_t> lowest;
  for (std::size_t k = 0; k < tried.size(); ++k) {
    if (tried[k].matches_expected) return {k, fmt::format("the first start that rested as the expected {}", expected)};
    if (tried[k].converged && std::isfinite(tried[k].energy_J) && (!lowest || tried[k].energy_J < tried[*lowest].energy_J)) lowest = k;
  }
  if (lowest) return {*lowest, fmt::format("no start rested as the expected {}: the lowest-energy converged one", expected)};
  return {0, "no start converged: the first is kept"};
}

// The record of the branch control: the starts tried, the one kept, why, and the warning.
// specs[k]: the start of tried[k].
RestStartRecord start_record(const std::vector<StartSpec>& candidates, const std::vector<StartSpec>& specs, std::vector<RestBranch> tried,
                             std::size_t keep, const std::string& reason, const RestBranchOptions& o) {
  tried[keep].kept = true;
  RestStartRecord rec;
  rec.used = specs[keep];
  rec.path = tried[keep].start;
  rec.requested = candidates.front().label();
  rec.requested_origin = o.origin;
  rec.origin = rec.path == rec.requested ? o.origin : "branch control";
  rec.expected_shape = o.expected ? o.expected->text() : "";
  rec.kept_reason = reason;
  if (o.expected && !tried[keep].matches_expected) {
    const std::string try_start = suggestion(tried, o, rec.path);
    const std::string what =
        tried[keep].converged ? "rested as " + shape_text(tried[keep]) : "did not converge (" + tried[keep].termination + ")";
    // With --branch lowest the kept state is the lowest by choice; the first-expected rule is the way
    // back to the thesis's class (a path label such as "sphere (seed 2)" is no --start value).
    const std::string hint = o.keep_lowest ? std::string("; --branch first-expected keeps the first start of the expected class")
                             : try_start.empty() ? std::string()
                                                 : "; try --start " + try_start;
    rec.warning = fmt::format("{} {}, not the {} of the thesis's case{}", rec.path, what, rec.expected_shape, hint);
  }
  rec.branches = std::move(tried);
  return rec;
}

}  // namespace

RestResult run_rest_branches(const RestOptions& base, const RestBranchOptions& o) {
  const std::vector<StartSpec> candidates = rest_start_candidates(base, o);
  // What runs: each candidate start on its default path; with keep_lowest also the sphere's other
  // paths (a direct start, other seeds), labelled "sphere (direct)", "sphere (seed S)".
  struct Path {
    StartSpec start;
    std::size_t candidate = 0;       // index into candidates
    std::optional<int> coarse_min_n;  // set: the path's coarse-to-fine choice
    std::optional<std::uint64_t> seed;
    std::string label;
  };
  std::vector<Path> paths;
  for (std::size_t i = 0; i < candidates.size(); ++i) paths.push_back({candidates[i], i, std::nullopt, std::nullopt, candidates[i].label()});
  if (o.keep_lowest) {
    const auto sphere = std::find_if(candidates.begin(), candidates.end(), [](const StartSpec& c) { return c.kind == StartSpec::Kind::Sphere; });
    if (sphere != candidates.end()) {
      const auto i = static_cast<std::size_t>(sphere - candidates.begin());
      if (base.params.dim == 3) paths.push_back({*sphere, i, 0, std::nullopt, "sphere (direct)"});
      for (std::uint64_t d : {1u, 2u})
        paths.push_back({*sphere, i, std::nullopt, base.seed + d, fmt::format("sphere (seed {})", base.seed + d)});
    }
  }
  std::vector<RestResult> results;
  std::vector<RestBranch> tried;
  std::vector<StartSpec> specs;
  std::string skipped;
  for (const Path& path : paths) {
    const std::size_t i = path.candidate;
    const bool decided = !tried.empty() && (o.explicit_start || !o.expected ||
                                            std::any_of(tried.begin(), tried.end(), [](const RestBranch& b) { return b.matches_expected; }));
    if (decided && !o.compare_starts && !o.keep_lowest) break;
    RestOptions ro = base;
    try {
      if (i > 0 && o.sphere_n > 0) ro.params.n = o.sphere_n;
      if (i > 0 || o.start) set_rest_start(ro, candidates[i], i == 0 ? o.origin : "start");
      if (path.coarse_min_n) ro.coarse_start_min_n = *path.coarse_min_n;
      if (path.seed) ro.seed = *path.seed;
      results.push_back(run_rest(ro));
    } catch (const InputError& e) {
      // The user's start, or the only one, is refused as it is; another is skipped and named.
      if (&path == &paths.front() && (o.explicit_start || candidates.size() == 1)) throw;
      skipped += fmt::format("{}{} not tried ({})", skipped.empty() ? "" : "; ", path.label, e.what());
      continue;
    }
    tried.push_back(describe_branch(candidates[i], results.back(), base.params, o.expected));
    tried.back().start = path.label;
    specs.push_back(candidates[i]);
  }
  if (results.empty()) throw Error("rest: no start could be run: " + skipped);
  auto [keep, reason] = choose_kept(tried, o);
  if (!skipped.empty()) reason += "; " + skipped;
  RestResult r = std::move(results[keep]);
  r.start = start_record(candidates, specs, std::move(tried), keep, reason, o);
  return r;
}

}  // namespace erythro
