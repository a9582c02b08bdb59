#include "erythro/scenario/rest.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "erythro/energy/build_energy_model.hpp"
#include <nlohmann/json.hpp>

#include "erythro/config/case_file.hpp"
#include "erythro/config/presets.hpp"
#include "erythro/core/error.hpp"
#include "erythro/io/csv_table.hpp"
#include "erythro/mesh/generators.hpp"
#include "support/input_error.hpp"

namespace erythro {
namespace {

RestOptions small_3d() {
  RestOptions o;
  o.preset = "T3.3";
  o.params = find_preset("T3.3").params;
  o.params.n = 122;
  return o;
}

// A symmetric start without perturbation stops on the uniformly shrunk sphere (a saddle). With
// the check on but no escape allowed, this is reported, not passed off as a resting shape.
TEST(Rest, UnperturbedSphereStopsOnSaddleAndIsReported) {
  RestOptions o = small_3d();
  o.perturbation_um = 0;
  o.saddle_retries = 0;
  const RestResult r = run_rest(o);
  EXPECT_FALSE(r.converged);
  EXPECT_NE(r.stages.back().summary.message.find("saddle"), std::string::npos) << r.stages.back().summary.message;
  EXPECT_EQ(r.metrics.branch, "spherical");
}

TEST(Rest, SaddleIsEscapedByReperturbing) {
  RestOptions o = small_3d();
  o.perturbation_um = 0;
  o.saddle_retries = 3;
  const RestResult r = run_rest(o);
  EXPECT_TRUE(r.converged) << r.termination;
  EXPECT_GE(r.saddle_escapes, 1);
  EXPECT_NE(r.metrics.branch, "spherical");
}

TEST(Rest, DefaultStartAvoidsSaddleAndReachesTargetVolume) {
  const RestOptions o = small_3d();
  const RestResult r = run_rest(o);
  ASSERT_TRUE(r.converged) << r.termination;
  EXPECT_EQ(r.saddle_escapes, 0);
  EXPECT_NE(r.metrics.branch, "spherical");
  // V close to R_V times the initial polyhedron's volume (the penalty is soft: within 1%).
  const double v_sphere_poly = r.metrics.volume_um3 / 0.6;
  EXPECT_NEAR(v_sphere_poly, 4.0 / 3.0 * M_PI * std::pow(3.3, 3), 0.06 * 4.0 / 3.0 * M_PI * std::pow(3.3, 3));
  EXPECT_LT(r.metrics.reduced_volume, 0.7);
}

TEST(Rest, RefinementMultipliesParticlesAndKeepsConverging) {
  RestOptions o = small_3d();
  o.refine = 1;
  const RestResult r = run_rest(o);
  ASSERT_EQ(r.stages.size(), 2u);
  EXPECT_EQ(r.stages[0].n, 122);
  EXPECT_EQ(r.stages[1].n, 482);
  EXPECT_EQ(r.membrane.num_particles(), 482);
  EXPECT_TRUE(r.converged) << r.termination;
}

// Newton from the sphere at N = 482 (T3.3): the trust-region Newton with exact Hessians reaches
// the biconcave discocyte, at the energy L-BFGS reaches from the same start. (The line-search
// truncated Newton it replaced stagnated on a convex shape at 237x that energy, measured in
// docs/performance.md.)
TEST(Rest, NewtonFromTheSphereReachesTheDiscocyteLbfgsFinds) {
  RestOptions o = small_3d();
  o.params.n = 482;
  const RestResult lbfgs = run_rest(o);
  o.minimizer = MinimizerKind::Newton;
  const RestResult newton = run_rest(o);
  ASSERT_TRUE(lbfgs.converged) << lbfgs.termination;
  ASSERT_TRUE(newton.converged) << newton.termination;
  EXPECT_EQ(newton.metrics.concavity, "biconcave");
  EXPECT_EQ(newton.metrics.branch, "oblate-axisymmetric");
  const double e_l = lbfgs.stages.back().summary.energy, e_n = newton.stages.back().summary.energy;
  EXPECT_NEAR(e_n, e_l, 1e-6 * e_l);
  // The same shape: its in-plane and axial second moments, and the dimple. (Not the diameter to
  // 0.01 um: it is the extent of the vertices, and with the disc's in-plane orientation nearly
  // free against the 482-vertex mesh (edges ~0.58 um) the two runs' rims sit on different
  // vertices: 8.3677 against 8.3346 um, measured, while the second moments agree to 1e-6.)
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(newton.metrics.gyration_eigenvalues[k], lbfgs.metrics.gyration_eigenvalues[k],
                1e-3 * lbfgs.metrics.gyration_eigenvalues[k]) << k;
  EXPECT_NEAR(newton.metrics.gyration_eigenvalues[0] + newton.metrics.gyration_eigenvalues[1],
              lbfgs.metrics.gyration_eigenvalues[0] + lbfgs.metrics.gyration_eigenvalues[1], 1e-5);
  EXPECT_NEAR(newton.metrics.thickness_min_um, lbfgs.metrics.thickness_min_um, 1e-3);
}

// The coarse-to-fine start: T3.3 at N = 482 through the 122-particle sphere ends on the 482
// sphere's own mesh (not a refinement of the coarse one) at the discocyte the direct start
// reaches, in fewer iterations on the fine mesh.
TEST(Rest, CoarseToFineStartReachesTheDirectStartsDiscocyteOnTheSameMesh) {
  RestOptions o = small_3d();
  o.params.n = 482;
  o.coarse_start_min_n = 0;
  const RestResult direct = run_rest(o);
  o.coarse_start_min_n = 100;
  const RestResult staged = run_rest(o);
  ASSERT_TRUE(direct.converged) << direct.termination;
  ASSERT_TRUE(staged.converged) << staged.termination;
  EXPECT_EQ(direct.coarse_levels, (std::vector<int>{482}));
  ASSERT_EQ(staged.coarse_levels, (std::vector<int>{122, 482}));
  ASSERT_EQ(staged.stages.size(), 2u);
  EXPECT_EQ(staged.stages[0].n, 122);
  EXPECT_EQ(staged.stages[1].n, 482);
  EXPECT_EQ(staged.membrane.surface->triangles(), direct.membrane.surface->triangles());
  EXPECT_TRUE(staged.membrane.reference == direct.membrane.reference);
  EXPECT_EQ(staged.metrics.concavity, "biconcave");
  const double e_d = direct.stages.back().summary.energy, e_s = staged.stages.back().summary.energy;
  EXPECT_NEAR(e_s, e_d, 1e-6 * e_d);
  EXPECT_NEAR(staged.metrics.diameter_um, direct.metrics.diameter_um, 0.01);
  EXPECT_NEAR(staged.metrics.thickness_min_um, direct.metrics.thickness_min_um, 0.01);
  EXPECT_LT(staged.stages[1].summary.iterations, direct.stages[0].summary.iterations / 2);
}

// Multilevel cycles on the coarse-to-fine levels from multilevel_min_n up: T3.3 at 1922 through
// 122 and 482 with cycles from 482 (the default, 7682, leaves this run plain) reaches the plain
// run's discocyte on the same mesh, in fewer iterations on the 1922 level; levels below the
// threshold are solved as without cycles, iterate for iterate.
TEST(Rest, MultilevelCyclesReachThePlainCoarseToFineDiscocyte) {
  RestOptions o = small_3d();
  o.params.n = 1922;
  EXPECT_EQ(o.multilevel_min_n, kDefaultMultilevelMinN);
  const RestResult plain = run_rest(o);
  o.multilevel_min_n = 482;
  const RestResult ml = run_rest(o);
  ASSERT_TRUE(plain.converged) << plain.termination;
  ASSERT_TRUE(ml.converged) << ml.termination;
  ASSERT_EQ(ml.coarse_levels, (std::vector<int>{122, 482, 1922}));
  ASSERT_EQ(ml.stages.size(), 3u);
  EXPECT_EQ(ml.stages[0].summary.iterations, plain.stages[0].summary.iterations);
  EXPECT_EQ(ml.stages[0].summary.energy, plain.stages[0].summary.energy);
  EXPECT_EQ(ml.stages[0].summary.message.find("multilevel"), std::string::npos);
  for (std::size_t i : {1u, 2u}) EXPECT_NE(ml.stages[i].summary.message.find("multilevel: "), std::string::npos) << i;
  for (const RestStage& st : plain.stages) EXPECT_EQ(st.summary.message.find("multilevel"), std::string::npos);
  EXPECT_EQ(ml.membrane.surface->triangles(), plain.membrane.surface->triangles());
  EXPECT_EQ(ml.metrics.concavity, "biconcave");
  const double e_p = plain.stages.back().summary.energy, e_m = ml.stages.back().summary.energy;
  EXPECT_NEAR(e_m, e_p, 1e-6 * e_p);
  EXPECT_NEAR(ml.metrics.diameter_um, plain.metrics.diameter_um, 0.01);
  EXPECT_NEAR(ml.metrics.thickness_min_um, plain.metrics.thickness_min_um, 0.01);
  EXPECT_LT(ml.stages[2].summary.iterations, plain.stages[2].summary.iterations);
  // The energy history keeps one row per record_every iterations of a stage, as a plain run.
  for (const EnergyRecord& r : ml.energy_history)
    if (r.stage == 2 && r.iteration != ml.energy_history.back().iteration) {
      EXPECT_EQ((r.iteration - ml.stages[0].summary.iterations - ml.stages[1].summary.iterations) % o.record_every, 0)
          << r.iteration;
    }
  o.multilevel_min_n = -1;
  EXPECT_EQ(test::input_error_field([&] { (void)run_rest(o); }), "multilevel");
  o.multilevel_min_n = 482;
  o.multilevel.smoothing_iterations = 0;
  EXPECT_EQ(test::input_error_field([&] { (void)run_rest(o); }), "multilevel smoothing_iterations");
}

TEST(Rest, MultilevelAppliesToLbfgsCoarseToFineSphereStartsOnly) {
  RestOptions o = small_3d();
  EXPECT_EQ(effective_multilevel_min_n(o), kDefaultMultilevelMinN);
  o.multilevel_min_n = 482;
  EXPECT_EQ(effective_multilevel_min_n(o), 482);
  RestOptions q = o;
  q.minimizer = MinimizerKind::Fire;
  EXPECT_EQ(effective_multilevel_min_n(q), 0);
  q = o;
  q.coarse_start_min_n = 0;
  EXPECT_EQ(effective_multilevel_min_n(q), 0);
  q = o;
  q.start_shape = make_sphere_with_count(122, o.params.radius_um);
  EXPECT_EQ(effective_multilevel_min_n(q), 0);
  q = o;
  MorphologySettings ms;
  ms.stage = "echinocyte-III";
  q.params = apply_morphology(find_preset("T7.1-3D").params, ms, true);  // spicules: no coarse start
  EXPECT_EQ(effective_multilevel_min_n(q), 0);
  q = o;
  q.params = find_preset("T3.2").params;  // 2D
  EXPECT_EQ(effective_multilevel_min_n(q), 0);
}

TEST(Rest, CoarseStartIsAutomaticExceptForSpiculeStagesAndAnExplicitValueWins) {
  RestOptions o = small_3d();
  EXPECT_EQ(effective_coarse_start_min_n(o), kDefaultCoarseStartMinN);
  MorphologySettings ms;
  ms.stage = "echinocyte-III";
  o.params = apply_morphology(find_preset("T7.1-3D").params, ms, true);
  EXPECT_EQ(effective_coarse_start_min_n(o), 0);
  o.coarse_start_min_n = 100;
  EXPECT_EQ(effective_coarse_start_min_n(o), 100);
}

// A coarse level the model cannot be built on is skipped: echinocyte III's spicule tips
// (r_spic = 0.16 um) need edges under 0.32 um, which the 122- and 482-particle spheres lack.
TEST(Rest, CoarseLevelsTheModelCannotBeBuiltOnAreSkipped) {
  RestOptions o;
  o.preset = "T7.1-3D";
  const Preset& preset = find_preset("T7.1-3D");
  MorphologySettings ms;
  ms.stage = "echinocyte-III";
  o.params = apply_morphology(preset.params, ms, true);
  o.params.n = 1922;
  o.coarse_start_min_n = 100;
  o.minimizer_options.max_iterations = 3;
  const RestResult r = run_rest(o);
  EXPECT_EQ(r.coarse_levels, (std::vector<int>{1922}));
  EXPECT_EQ(r.membrane.num_particles(), 1922);
}

TEST(Rest, TwoDimensionalRingReachesTargetArea) {
  RestOptions o;
  o.preset = "T3.2";
  o.params = find_preset("T3.2").params;
  const RestResult r = run_rest(o);
  ASSERT_TRUE(r.converged) << r.termination;
  // Section area within 1% of R_A times the initial 50-gon's area.
  const double poly = 0.5 * 50 * 9.0 * std::sin(2 * M_PI / 50);
  EXPECT_NEAR(r.metrics.section_area_um2, 0.48 * poly, 0.01 * 0.48 * poly);
}

TEST(Rest, OutputsAreWrittenWithUnitsInColumnNames) {
  const RestOptions o = small_3d();
  const RestResult r = run_rest(o);
  const auto dir = std::filesystem::path(::testing::TempDir()) / "erythro_rest_outputs";
  std::filesystem::remove_all(dir);
  write_rest_outputs(r, o, dir);
  for (const char* f : {"summary.json", "profile.csv", "energy.csv", "shape.vtp", "shapes.pvd", "evans_fung.csv", "ponder.csv"})
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  std::ifstream in(dir / "summary.json");
  const auto j = nlohmann::json::parse(in);
  for (const char* key : {"dim", "n", "preset", "minimizer", "converged", "termination", "iterations", "evaluations", "wall_s",
                          "energy_J", "diameter_um", "thickness_max_um", "thickness_min_um", "area_um2", "volume_um3",
                          "reduced_volume", "evans_fung", "ponder"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_TRUE(j["energy_J"].contains("total"));
  EXPECT_TRUE(j["evans_fung"].contains("rms_um"));
  EXPECT_EQ(j["n"], 122);
  const CsvTable energy = read_csv(dir / "energy.csv");
  EXPECT_EQ(energy.columns()[0], "iteration");
  for (const auto& c : energy.columns()) {
    if (c == "iteration" || c == "stage") continue;
    EXPECT_TRUE(c.ends_with("_J") || c.ends_with("_pN")) << c;
  }
  EXPECT_GT(energy.num_rows(), 2u);
}

TEST(Rest, RefusesBadOptions) {
  RestOptions o = small_3d();
  o.refine = -1;
  EXPECT_THROW(run_rest(o), InputError);
  o = small_3d();
  o.params.n = 500;
  EXPECT_THROW(run_rest(o), InputError);
  o = small_3d();
  o.params.reduction = 1.5;
  EXPECT_THROW(run_rest(o), InputError);
  o = small_3d();
  o.coarse_start_min_n = -1;
  EXPECT_THROW(run_rest(o), InputError);
}


// Continuation: the stages run with the start coefficients, then one more stage re-minimises with
// the run's; the result is a minimum of the run's energy (its forces below the tolerance).
TEST(Rest, ContinuationFromAnotherPresetEndsOnAMinimumOfTheRunsEnergy) {
  RestOptions o;
  o.params = find_preset("T6.1").params;
  o.params.n = 122;
  o.start_params = find_preset("T3.3").params;
  o.start_params->n = 122;
  o.start_preset = "T3.3";
  o.snapshot_every = 0;
  const RestResult r = run_rest(o);
  ASSERT_TRUE(r.converged) << r.termination;
  ASSERT_EQ(r.stages.size(), 2u);
  EXPECT_EQ(r.stages[1].n, 122);
  const EnergyModel t61 = build_energy_model(r.membrane, o.params);
  Eigen::VectorXd g(r.membrane.positions.size());
  t61.evaluate({r.membrane.positions.data(), static_cast<std::size_t>(g.size())}, {g.data(), static_cast<std::size_t>(g.size())});
  EXPECT_LE(t61.max_particle_force({g.data(), static_cast<std::size_t>(g.size())}), r.stages[1].summary.force_tolerance_abs);
  // ... and not of the start preset's, whose forces there are far larger.
  const EnergyModel t33 = build_energy_model(r.membrane, *o.start_params);
  t33.evaluate({r.membrane.positions.data(), static_cast<std::size_t>(g.size())}, {g.data(), static_cast<std::size_t>(g.size())});
  EXPECT_GT(t33.max_particle_force({g.data(), static_cast<std::size_t>(g.size())}), 100 * r.stages[1].summary.force_tolerance_abs);

  RestOptions bad = o;
  bad.start_params = find_preset("T3.2").params;  // 2D
  EXPECT_THROW(run_rest(bad), InputError);
  bad.start_params = find_preset("T3.3").params;
  bad.start_params->n = 122;
  bad.start_params->radius_um = 3.0;
  EXPECT_THROW(run_rest(bad), InputError);
}

}  // namespace
}  // namespace erythro
