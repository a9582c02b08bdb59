#include "erythro/scenario/shape.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "erythro/config/case_file.hpp"
#include "erythro/config/presets.hpp"
#include "erythro/core/error.hpp"
#include "erythro/io/mesh_io.hpp"
#include "erythro/scenario/rest.hpp"

namespace erythro {
namespace {

ShapeOptions stage_2d(const std::string& stage) {
  ShapeOptions o;
  o.rest.preset = "T7.1-2D";
  MorphologySettings s;
  s.stage = stage;
  o.rest.params = apply_morphology(find_preset("T7.1-2D").params, s);
  return o;
}

ModelParameters stage_params(const std::string& preset, const std::string& stage, int n = 0) {
  MorphologySettings s;
  s.stage = stage;
  ModelParameters p = apply_morphology(find_preset(preset).params, s);
  if (n > 0) p.n = n;
  return p;
}

// The minimiser a rest or shape run gets when none is asked for (default_rest_minimizer): 2D
// Newton; 3D L-BFGS, but lbfgs-newton for spicule regions (measured, docs/performance.md, issue
// 17's eighth part).
TEST(Shape, DefaultMinimiserIsLbfgsNewtonForSpiculeRegionsIn3D) {
  EXPECT_EQ(default_rest_minimizer(find_preset("T3.3").params), MinimizerKind::Lbfgs);
  EXPECT_EQ(default_rest_minimizer(find_preset("T3.2").params), MinimizerKind::Newton);
  EXPECT_EQ(default_rest_minimizer(stage_params("T7.1-3D", "discocyte")), MinimizerKind::Lbfgs);
  for (const char* stage : {"echinocyte-I", "echinocyte-II", "echinocyte-III", "stomatocyte-I"}) {
    EXPECT_EQ(default_rest_minimizer(stage_params("T7.1-3D", stage)), MinimizerKind::LbfgsNewton) << stage;
    EXPECT_EQ(default_rest_minimizer(stage_params("T7.1-3D", stage, 7682)), MinimizerKind::LbfgsNewton) << stage;
    EXPECT_EQ(default_rest_minimizer(stage_params("T7.1-2D", stage)), MinimizerKind::Newton) << stage;
  }
}

// The discocyte's rim is not a spicule; Echinocyte III's regions each carry one (thesis Fig. 7.4,
// 2D row: 8 spicules).
TEST(Shape, SpiculesAreFoundWhereTheRegionsAreAndNotOnADiscocyte) {
  const ShapeResult disc = run_shape(stage_2d("discocyte"));
  ASSERT_TRUE(disc.rest.converged) << disc.rest.termination;
  EXPECT_EQ(disc.spicules.count(), 0);
  const ShapeResult e3 = run_shape(stage_2d("echinocyte-III"));
  EXPECT_EQ(e3.regions.centres.size(), 8u);
  EXPECT_EQ(e3.spicules.count(), 8);
  EXPECT_EQ(e3.tips_in_regions, e3.spicules.count());
  // Tips are sharper than the rim, and rounder than r_spic in 2D (no shear; thesis Sec. 7.3.1).
  EXPECT_GT(e3.spicules.tip_radius_mean_um, 0.16);
  EXPECT_LT(e3.spicules.tip_radius_mean_um, 0.8);
  EXPECT_GT(e3.spicules.height_mean_um, 0.1);
}

// Thesis App. C: with the leaflet-perimeter term each section ends at its reference perimeter
// difference; the shape has one bump per section. (k_d = 1e-9 J converges; App. C's 100 J is
// beyond double precision, docs/studies/morphology.md.)
TEST(Shape, LeafletTermReachesItsReferenceDifference) {
  ShapeOptions o;
  o.rest.preset = "T4.1-2D";
  o.rest.params = find_preset("T4.1-2D").params;
  o.rest.params.n = 80;
  o.rest.params.reduction = 0.6;
  o.rest.params.morphology.leaflet = {8, 0.05, 1e-9 * 1e18, 0.43, 1.2};
  o.rest.minimizer_options.max_iterations = 100000;
  const ShapeResult r = run_shape(o);
  ASSERT_TRUE(r.rest.converged) << r.rest.termination;
  ASSERT_EQ(r.leaflet_difference_um.size(), 8u);
  // On the circle a 5-link section has dP = 4 * 5 * d0 tan(pi/80) = 0.039 um: 11x short of 0.43.
  for (double dp : r.leaflet_difference_um) EXPECT_NEAR(dp, 0.43, 0.43 * 0.01);
  EXPECT_GE(r.spicules.count(), 8);
}

TEST(Shape, WrittenShapeRestartsWhereItEnded) {
  ShapeOptions o = stage_2d("echinocyte-I");
  const ShapeResult r = run_shape(o);
  ASSERT_TRUE(r.rest.converged);
  const auto dir = std::filesystem::path(::testing::TempDir()) / "shape_roundtrip";
  std::filesystem::remove_all(dir);
  write_shape_outputs(r, o, dir);
  for (const char* f : {"summary.json", "shape.vtp", "shape.svg", "spicules.csv", "profile.csv"}) EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  std::ifstream in(dir / "summary.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["scenario"], "shape");
  EXPECT_EQ(j["morphology"]["spicules_detected"], r.spicules.count());
  EXPECT_EQ(j["morphology"]["N_spic"], 8);
  EXPECT_TRUE(j["morphology"]["spicule_tip_radius_um"].contains("mean"));
  EXPECT_TRUE(j["morphology"].contains("sphericity"));
  // The shape.vtp carries the reference (displacement_um): reloaded, the same model, at rest.
  const Membrane back = load_membrane(dir / "shape.vtp", 2, o.rest.params.radius_um);
  ASSERT_EQ(back.num_particles(), r.rest.membrane.num_particles());
  EXPECT_LT((back.reference - r.rest.membrane.reference).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_LT((back.positions - r.rest.membrane.positions).cwiseAbs().maxCoeff(), 1e-6);
  ShapeOptions again = o;
  again.rest.start_shape = back;
  const ShapeResult r2 = run_shape(again);
  EXPECT_TRUE(r2.rest.converged);
  EXPECT_LT(r2.rest.iterations, r.rest.iterations / 10);
  EXPECT_NEAR(r2.rest.stages.back().summary.energy, r.rest.stages.back().summary.energy,
              1e-4 * r.rest.stages.back().summary.energy);
}

TEST(Shape, MeshFromFileMustBeClosedAndManifold) {
  const auto dir = std::filesystem::path(::testing::TempDir());
  const auto open = dir / "open_tetra.off";
  std::ofstream(open) << "OFF\n4 3 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n";
  EXPECT_THROW(load_membrane(open, 3, 3.3), MeshError);
  // Two tetrahedra sharing one vertex: closed, but not manifold at that vertex.
  const auto bowtie = dir / "bowtie.off";
  std::ofstream(bowtie) << "OFF\n7 8 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n-1 0 0\n0 -1 0\n0 0 -1\n"
                           "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n3 0 4 5\n3 0 6 4\n3 0 5 6\n3 4 6 5\n";
  EXPECT_THROW(load_membrane(bowtie, 3, 3.3), MeshError);
  // A mesh without a reference array is projected onto the sphere; a 2D file for a 3D model is refused.
  const auto ring = dir / "ring.vtp";
  {
    std::ofstream f(ring);
    f << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\"><PolyData><Piece NumberOfPoints=\"4\" "
         "NumberOfLines=\"1\"><Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">1 0 0 0 1 0 -1 0 0 0 -1 0"
         "</DataArray></Points><Lines><DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">0 1 2 3 0</DataArray>"
         "<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">5</DataArray></Lines></Piece></PolyData></VTKFile>\n";
  }
  EXPECT_THROW(load_membrane(ring, 3, 3.3), InputError);
  const Membrane m = load_membrane(ring, 2, 3.0);
  EXPECT_NEAR(m.reference.segment<2>(0).norm(), 3.0, 1e-12);
}

}  // namespace
}  // namespace erythro
