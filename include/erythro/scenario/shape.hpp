#pragma once
// Resting shapes of the stomatocyte-discocyte-echinocyte sequence (thesis Ch. 7, App. C):
// the resting-shape minimisation with the model's morphology (spicule regions, leaflet or
// area-difference term), then the shape measured: spicules detected, tip radii, heights,
// sphericity.
#include <filesystem>
#include <string>
#include <vector>

#include "erythro/analysis/spicule_metrics.hpp"
#include "erythro/morphology/spicule_regions.hpp"
#include "erythro/scenario/rest.hpp"
#include "erythro/scenario/rest_branches.hpp"

namespace erythro {

struct ShapeOptions {
  RestOptions rest;                    // rest.params.morphology: the stage (or explicit regions/terms)
  RestBranchOptions branches;          // the branch control of the rest (default: rest's own start, kept)
  // Spicule detection; 0 = automatic. separation_um: the spicule size L_spic of the morphology
  // (two curvature maxima closer than one spicule's base are one spicule), at least the
  // detector's default 0.5 um. max_tip_radius_um: 3D 1.0 um (the detector's default, between a
  // discocyte rim's mean-curvature radius ~1.8 um and tips <= 0.55 um); 2D 0.75 um, since a
  // ring has one curvature and its rim's radius is ~1-1.2 um (half the rim thickness).
  SpiculeDetectionOptions detection{0.0, 0.0, 1.0};
};

struct ShapeResult {
  RestResult rest;
  SpiculeRegions regions;              // on the final mesh (empty without spicule regions)
  SpiculeDetectionOptions detection;   // as used (separation resolved)
  SpiculeMetrics spicules;
  int tips_in_regions = 0;             // detected tips that lie in a spicule region (a region's particle / edge end)
  std::vector<double> curvature;       // per particle, 1/um (vertex_mean_curvature)
  double reduced_area_difference = 0;  // 3D: da = M / (4 pi R_A) of the final shape (A0 reference)
  std::vector<double> leaflet_difference_um;  // 2D with the leaflet term: dP per section
  double evaluation_us = 0;            // one energy + gradient evaluation of the final model, microseconds
};

ShapeResult run_shape(const ShapeOptions& options);

// The rest's summary plus "morphology": stage, its definition, the regions (N_spic, N_web,
// alpha0 in them), what was found (spicules_detected, spicule_tip_radius_um {mean, sd, r_spic},
// spicule_height_um {mean, sd}, sphericity, reduced area difference or leaflet differences) and
// the cost (iterations, evaluations, wall_s, evaluation_us).
std::string shape_summary_json(const ShapeResult& result, const ShapeOptions& options);

// The rest's files (summary.json, profile.csv/.svg, energy.csv/.svg, shape.vtp with the
// per-particle mean curvature and region index, shapes.pvd) plus spicules.csv and shape.svg (a
// picture: top and side views, coloured by mean curvature). summary.json is written last.
void write_shape_outputs(const ShapeResult& result, const ShapeOptions& options, const std::filesystem::path& dir);

}  // namespace erythro
