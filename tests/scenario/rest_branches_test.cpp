#include "erythro/scenario/rest_branches.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "erythro/config/presets.hpp"
#include "erythro/core/error.hpp"
#include "erythro/core/units.hpp"
#include "erythro/energy/build_energy_model.hpp"

namespace erythro {
namespace {

using ::testing::HasSubstr;

RestOptions ring(const char* preset) {
  RestOptions o;
  o.preset = preset;
  o.params = find_preset(preset).params;  // 2D, N = 50 (T3.2): a tenth of a second per rest
  o.snapshot_every = 0;
  return o;
}

// The energy of a shape with the run's own coefficients, computed here from a run of its own.
double energy_J(const RestResult& r, ModelParameters p) {
  p.n = r.membrane.num_particles();
  const EnergyModel m = build_energy_model(r.membrane, p);
  return units::to_joule(m.evaluate({r.membrane.positions.data(), static_cast<std::size_t>(r.membrane.positions.size())}, {}));
}

RestResult direct(RestOptions o, const StartSpec& s) {
  set_rest_start(o, s);
  return run_rest(o);
}

// A class no converged 2D discocyte of R_A = 0.48 has: a circular cup.
const ShapeClass kNever{"cup", "circular"};

TEST(RestBranches, CandidatesAreTheStartThenThePresetsThenTheSphereEachOnce) {
  RestBranchOptions b;
  b.start = StartSpec{StartSpec::Kind::File, "a.vtp"};
  b.preset_start = StartSpec{StartSpec::Kind::Preset, "T3.3"};
  const std::vector<StartSpec> c = rest_start_candidates(RestOptions{}, b);
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c[0].label(), "a.vtp");
  EXPECT_EQ(c[1].label(), "preset:T3.3");
  EXPECT_EQ(c[2].label(), "sphere");
  b.start = StartSpec{};
  b.preset_start = StartSpec{};
  EXPECT_EQ(rest_start_candidates(RestOptions{}, b).size(), 1u);
}

// The default start rests off the expected class: the next candidate runs, both are listed with
// their energies (the same as separate runs from each start give), and with no candidate of the
// class the lowest-energy converged one is kept, with a warning.
TEST(RestBranches, MismatchedExpectedClassTriesTheOtherStartAndListsBoth) {
  const RestOptions base = ring("T3.2");
  RestBranchOptions b;
  b.start = StartSpec{StartSpec::Kind::Preset, "T4.1-2D"};     // a default continuation, not the user's
  b.preset_start = *b.start;
  b.expected = kNever;
  const RestResult r = run_rest_branches(base, b);
  ASSERT_TRUE(r.start);
  const RestStartRecord& rec = *r.start;
  ASSERT_EQ(rec.branches.size(), 2u);
  EXPECT_EQ(rec.branches[0].start, "preset:T4.1-2D");
  EXPECT_EQ(rec.branches[1].start, "sphere");

  const RestResult from_t41 = direct(base, *b.start), from_sphere = direct(base, StartSpec{});
  ASSERT_TRUE(from_t41.converged && from_sphere.converged);
  EXPECT_NEAR(rec.branches[0].energy_J, energy_J(from_t41, base.params), 1e-9 * std::abs(energy_J(from_t41, base.params)));
  EXPECT_NEAR(rec.branches[1].energy_J, energy_J(from_sphere, base.params), 1e-9 * std::abs(energy_J(from_sphere, base.params)));
  EXPECT_EQ(rec.branches[0].concavity, from_t41.metrics.concavity);
  EXPECT_DOUBLE_EQ(rec.branches[1].diameter_um, from_sphere.metrics.diameter_um);
  const std::size_t lower = rec.branches[0].energy_J <= rec.branches[1].energy_J ? 0 : 1;
  EXPECT_TRUE(rec.branches[lower].kept);
  EXPECT_FALSE(rec.branches[1 - lower].kept);
  EXPECT_EQ(rec.path, rec.branches[lower].start);
  EXPECT_DOUBLE_EQ(r.metrics.diameter_um, rec.branches[lower].diameter_um);  // the result is the kept run's
  EXPECT_FALSE(rec.branches[0].matches_expected);
  EXPECT_THAT(rec.kept_reason, HasSubstr("lowest-energy"));
  EXPECT_THAT(rec.warning, HasSubstr("not the cup circular"));
  EXPECT_EQ(rec.expected_shape, "cup circular");
  EXPECT_EQ(rec.requested, "preset:T4.1-2D");
}

// The expected class is met by the first start: nothing else runs (the thesis's 2D discocyte,
// Fig. 3.7c, is biconcave and oblate).
TEST(RestBranches, MatchingFirstStartIsKeptAlone) {
  RestBranchOptions b;
  b.preset_start = StartSpec{StartSpec::Kind::Preset, "T4.1-2D"};
  b.expected = ShapeClass{"biconcave", "oblate"};
  const RestResult r = run_rest_branches(ring("T3.2"), b);
  ASSERT_TRUE(r.start);
  ASSERT_EQ(r.start->branches.size(), 1u);
  EXPECT_TRUE(r.start->branches[0].kept);
  EXPECT_TRUE(r.start->branches[0].matches_expected);
  EXPECT_TRUE(r.start->warning.empty()) << r.start->warning;
  EXPECT_EQ(r.start->origin, "preset default");
}

// T6.1 at N = 122: from the sphere it does not rest as the axisymmetric biconcave discocyte of the
// thesis's case (Fig. 6.6a); from T3.3's discocyte it does. With the sphere as the default, the
// branch control finds the continuation and keeps it although the sphere's shape is lower.
TEST(RestBranches, SecondStartOfTheExpectedClassIsKept3D) {
  RestOptions base;
  base.preset = "T6.1";
  base.params = find_preset("T6.1").params;
  base.params.n = 122;
  base.snapshot_every = 0;
  RestBranchOptions b;
  b.start = StartSpec{};
  b.preset_start = StartSpec{StartSpec::Kind::Preset, "T3.3"};
  b.expected = ShapeClass{"biconcave", "oblate-axisymmetric"};
  const RestResult r = run_rest_branches(base, b);
  ASSERT_TRUE(r.start);
  const RestStartRecord& rec = *r.start;
  ASSERT_EQ(rec.branches.size(), 2u) << rec.branches[0].concavity << " " << rec.branches[0].branch;
  EXPECT_FALSE(rec.branches[0].kept);
  EXPECT_TRUE(rec.branches[1].kept);
  EXPECT_EQ(rec.path, "preset:T3.3");
  EXPECT_EQ(rec.origin, "branch control");
  EXPECT_EQ(r.metrics.branch, "oblate-axisymmetric");
  EXPECT_EQ(r.metrics.concavity, "biconcave");
  EXPECT_TRUE(rec.warning.empty());
  ASSERT_EQ(r.stages.size(), 2u);  // the continuation's extra stage with T6.1's coefficients
}

// An explicit start is honoured, never replaced, with a warning naming a start to try; with
// --compare-starts the others are run and listed but the explicit one is still kept.
TEST(RestBranches, ExplicitStartIsHonouredWithAWarning) {
  RestBranchOptions b{.start = StartSpec{}};  // the sphere (initialised here: GCC 12 warns, wrongly, on assigning it)
  b.origin = "--start";
  b.explicit_start = true;
  b.preset_start = StartSpec{StartSpec::Kind::Preset, "T4.1-2D"};
  b.expected = kNever;
  const RestResult r = run_rest_branches(ring("T3.2"), b);
  ASSERT_TRUE(r.start);
  ASSERT_EQ(r.start->branches.size(), 1u);
  EXPECT_TRUE(r.start->branches[0].kept);
  EXPECT_EQ(r.start->path, "sphere");
  EXPECT_EQ(r.start->origin, "--start");
  EXPECT_THAT(r.start->warning, HasSubstr("sphere rested as biconcave oblate, not the cup circular of the thesis's case"));
  EXPECT_THAT(r.start->warning, HasSubstr("try --start preset:T4.1-2D"));
  EXPECT_THAT(rest_start_account(*r.start), HasSubstr("start: sphere (--start)"));

  b.compare_starts = true;
  const RestResult all = run_rest_branches(ring("T3.2"), b);
  ASSERT_EQ(all.start->branches.size(), 2u);
  EXPECT_TRUE(all.start->branches[0].kept);
  EXPECT_FALSE(all.start->branches[1].kept);
  EXPECT_EQ(all.start->branches[1].start, "preset:T4.1-2D");
  EXPECT_THAT(all.start->kept_reason, HasSubstr("kept as asked"));
  const nlohmann::ordered_json j = rest_start_json(*all.start);
  EXPECT_EQ(j["path"], "sphere");
  EXPECT_EQ(j["branches"].size(), 2u);
  for (const char* k : {"start", "energy_J", "converged", "branch", "concavity", "diameter_um", "thickness_min_um", "kept"})
    EXPECT_TRUE(j["branches"][0].contains(k)) << k;
}

// A default start this model refuses (T3.3 is 3D, the run 2D) is skipped and named; given
// explicitly it is refused before anything is computed.
TEST(RestBranches, RefusedDefaultStartIsSkippedAndExplicitOneThrows) {
  RestBranchOptions b;
  b.start = StartSpec{StartSpec::Kind::Preset, "T3.3"};
  b.preset_start = *b.start;
  b.expected = ShapeClass{"biconcave", "oblate"};
  const RestResult r = run_rest_branches(ring("T3.2"), b);
  ASSERT_EQ(r.start->branches.size(), 1u);
  EXPECT_EQ(r.start->path, "sphere");
  EXPECT_THAT(r.start->kept_reason, HasSubstr("preset:T3.3 not tried"));
  b.explicit_start = true;
  b.origin = "--start";
  EXPECT_THROW(run_rest_branches(ring("T3.2"), b), InputError);
  b.start = StartSpec{StartSpec::Kind::Preset, "T9.9"};
  try {
    run_rest_branches(ring("T3.2"), b);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "--start");
    EXPECT_THAT(e.allowed(), HasSubstr("T3.3"));  // the names listed
  }
}

}  // namespace
}  // namespace erythro

namespace erythro {
namespace {

// --branch lowest: every candidate and the sphere's other paths run (3D: the direct start without
// the coarse-to-fine levels, and two other seeds), each listed with the energy a separate run of
// that path gives, and the lowest-energy converged one is kept.
TEST(RestBranches, LowestRuleRunsTheOtherPathsAndKeepsTheLowest) {
  RestOptions base;
  base.preset = "T3.3";
  base.params = find_preset("T3.3").params;
  base.params.n = 482;  // coarse-to-fine 122 -> 482 by default, so the direct path differs
  base.snapshot_every = 0;
  RestBranchOptions b;
  b.start = StartSpec{};
  b.preset_start = StartSpec{};
  b.expected = ShapeClass{"biconcave", "oblate-axisymmetric"};
  b.keep_lowest = true;
  const RestResult r = run_rest_branches(base, b);
  ASSERT_TRUE(r.start);
  const RestStartRecord& rec = *r.start;
  ASSERT_EQ(rec.branches.size(), 4u);
  EXPECT_EQ(rec.branches[0].start, "sphere");
  EXPECT_EQ(rec.branches[1].start, "sphere (direct)");
  EXPECT_EQ(rec.branches[2].start, "sphere (seed 2)");
  EXPECT_EQ(rec.branches[3].start, "sphere (seed 3)");
  // The direct path is the run without coarse levels; seed 2 the run with that seed.
  RestOptions d = base;
  d.coarse_start_min_n = 0;
  EXPECT_DOUBLE_EQ(rec.branches[1].energy_J, energy_J(run_rest(d), base.params));
  RestOptions s2 = base;
  s2.seed = 2;
  EXPECT_DOUBLE_EQ(rec.branches[2].energy_J, energy_J(run_rest(s2), base.params));
  // The kept one is the run returned, and no converged path is lower.
  int kept = 0;
  for (const RestBranch& x : rec.branches) {
    kept += x.kept;
    if (x.kept) {
      EXPECT_DOUBLE_EQ(x.energy_J, energy_J(r, base.params));
    }
  }
  ASSERT_EQ(kept, 1);
  for (const RestBranch& x : rec.branches)
    for (const RestBranch& y : rec.branches) {
      if (y.kept && x.converged) {
        EXPECT_LE(y.energy_J, x.energy_J) << x.start;
      }
    }
  EXPECT_THAT(rec.kept_reason, HasSubstr("--branch lowest"));
}

// 2D has no coarse-to-fine start: the other paths are the two seeds.
TEST(RestBranches, LowestRuleIn2DTriesTheOtherSeeds) {
  RestBranchOptions b;
  b.start = StartSpec{};
  b.preset_start = StartSpec{};
  b.keep_lowest = true;
  const RestResult r = run_rest_branches(ring("T3.2"), b);
  ASSERT_TRUE(r.start);
  ASSERT_EQ(r.start->branches.size(), 3u);
  EXPECT_EQ(r.start->branches[1].start, "sphere (seed 2)");
  double lowest = 1e300;
  for (const RestBranch& x : r.start->branches)
    if (x.converged) lowest = std::min(lowest, x.energy_J);
  EXPECT_DOUBLE_EQ(energy_J(r, ring("T3.2").params), lowest);
}

}  // namespace
}  // namespace erythro
