#include "erythro/scenario/shape.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "erythro/core/units.hpp"
#include "erythro/energy/area_difference_terms.hpp"
#include "erythro/energy/build_energy_model.hpp"
#include "erythro/energy/surface_terms.hpp"
#include "erythro/io/csv_table.hpp"
#include "erythro/io/shape_render.hpp"
#include "erythro/scenario/run_directory.hpp"

namespace erythro {
namespace {


// Region index per particle (-1 outside): 2D the region's particles, 3D its edges' ends.
std::vector<int> region_of_particle(const Membrane& m, const SpiculeRegions& regions) {
  std::vector<int> out(static_cast<std::size_t>(m.num_particles()), -1);
  for (std::size_t k = 0; k < regions.interactions.size(); ++k)
    for (int i : regions.interactions[k]) {
      if (m.dim == 2) out[static_cast<std::size_t>(i)] = static_cast<int>(k);
      else
        for (int v : m.surface->edges()[static_cast<std::size_t>(i)]) out[static_cast<std::size_t>(v)] = static_cast<int>(k);
    }
  return out;
}

}  // namespace

ShapeResult run_shape(const ShapeOptions& o) {
  ShapeResult r;
  const ModelParameters& p = o.rest.params;
  r.detection = o.detection;
  if (r.detection.max_tip_radius_um == 0) r.detection.max_tip_radius_um = p.dim == 2 ? 0.75 : SpiculeDetectionOptions{}.max_tip_radius_um;
  if (r.detection.separation_um == 0)
    r.detection.separation_um = std::max(SpiculeDetectionOptions{}.separation_um,
                                         p.morphology.spicules.active() ? p.morphology.spicules.perimeter_um : 0.0);
  r.detection.validate();
  r.rest = run_rest_branches(o.rest, o.branches);
  const Membrane& m = r.rest.membrane;
  r.regions = build_spicule_regions(m, p.morphology.spicules);
  r.spicules = measure_spicules(m, r.detection);
  const std::vector<int> region = region_of_particle(m, r.regions);
  for (const Spicule& s : r.spicules.spicules) r.tips_in_regions += region[static_cast<std::size_t>(s.tip)] >= 0 ? 1 : 0;
  r.curvature = vertex_mean_curvature(m);
  const std::span<const double> x{m.positions.data(), static_cast<std::size_t>(m.positions.size())};
  const EnergyModel model = build_energy_model(m, p);
  if (m.dim == 3) {
    r.reduced_area_difference = SurfaceAreaDifference::reduced_area_difference(x, *m.surface, SurfaceLocalArea::surface_area({m.reference.data(), static_cast<std::size_t>(m.reference.size())}, *m.surface));
  } else {
    for (std::size_t t = 0; t < model.num_terms(); ++t)
      if (const auto* lf = dynamic_cast<const RingLeafletDifference*>(&model.term(t)))
        for (const auto& s : lf->sections())
          r.leaflet_difference_um.push_back(RingLeafletDifference::section_difference(x, m.num_particles(), s, p.morphology.leaflet.offset_um));
  }
  // Mean time of one evaluation of the final model over 200, for the cost comparison of the
  // morphology methods in a run's summary (erythro_bench times the terms properly).
  {
    Eigen::VectorXd g(m.positions.size());
    const int reps = 200;
    const auto t0 = std::chrono::steady_clock::now();
    double sink = 0;
    for (int k = 0; k < reps; ++k) sink += model.evaluate(x, {g.data(), static_cast<std::size_t>(g.size())});
    r.evaluation_us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() / reps;
    if (!std::isfinite(sink)) r.evaluation_us = std::nan("");
  }
  return r;
}

std::string shape_summary_json(const ShapeResult& r, const ShapeOptions& o) {
  nlohmann::ordered_json j = nlohmann::ordered_json::parse(rest_summary_json(r.rest, o.rest));
  j["scenario"] = "shape";
  const ModelParameters& p = o.rest.params;
  const Morphology& mo = p.morphology;
  nlohmann::ordered_json mj;
  mj["stage"] = mo.stage;
  if (!mo.stage.empty() && mo.stage.find(' ') == std::string::npos) {
    const MorphologyStage st = find_stage(mo.stage, p.dim);
    mj["definition"] = st.description;
    mj["provenance"] = st.provenance;
  }
  mj["alpha0_deg_elsewhere"] = p.alpha0_deg;
  if (mo.spicules.active()) {
    mj["N_spic"] = mo.spicules.count;
    mj["r_spic_um"] = mo.spicules.tip_radius_um;
    mj["L_spic_um"] = mo.spicules.perimeter_um;
    mj[p.dim == 2 ? "particles_per_region" : "N_web"] = r.regions.web_rings;
    mj["l0_avg_um"] = r.regions.l0_mean_um;
    mj["alpha0_deg_in_regions"] = r.regions.alpha0_rad * 180 / M_PI;
    std::size_t interactions = 0;
    for (const auto& reg : r.regions.interactions) interactions += reg.size();
    mj["interactions_in_regions"] = interactions;
  }
  mj["spicules_detected"] = r.spicules.count();
  if (mo.spicules.active()) mj["tips_in_regions"] = r.tips_in_regions;
  nlohmann::ordered_json tip;
  tip["mean"] = r.spicules.tip_radius_mean_um;
  tip["sd"] = r.spicules.tip_radius_sd_um;
  if (mo.spicules.active()) tip["r_spic"] = mo.spicules.tip_radius_um;
  mj["spicule_tip_radius_um"] = tip;
  mj["spicule_height_um"] = {{"mean", r.spicules.height_mean_um}, {"sd", r.spicules.height_sd_um}};
  mj["sphericity"] = r.spicules.sphericity;
  // sqrt(l3 / l1) of the shell's gyration tensor: 1 for a sphere-like body, ~0.4 for a discocyte
  // (sphericity itself is fixed by the reduced volume when area and volume are held).
  const auto& ev = r.rest.metrics.gyration_eigenvalues;
  mj["gyration_isotropy"] = p.dim == 3 && ev[0] > 0 ? std::sqrt(ev[2] / ev[0]) : (ev[0] > 0 ? std::sqrt(ev[1] / ev[0]) : 0.0);
  mj["detection"] = {{"max_tip_radius_um", r.detection.max_tip_radius_um},
                     {"separation_um", r.detection.separation_um},
                     {"neck_search_um", r.detection.neck_search_um}};
  if (p.dim == 3) {
    mj["reduced_area_difference"] = r.reduced_area_difference;
    if (mo.area_difference.active()) mj["da0"] = mo.area_difference.reduced_target;
  }
  if (!r.leaflet_difference_um.empty()) {
    mj["leaflet_difference_um"] = r.leaflet_difference_um;
    mj["dP_ref_um"] = mo.leaflet.target_um;
  }
  mj["cost"] = {{"iterations", r.rest.iterations},
                {"evaluations", r.rest.evaluations},
                {"wall_s", r.rest.wall_s},
                {"evaluation_us", r.evaluation_us}};
  j["morphology"] = mj;
  return j.dump(2) + "\n";
}

void write_shape_outputs(const ShapeResult& r, const ShapeOptions& o, const std::filesystem::path& path) {
  RunDirectory dir(path);
  const Membrane& m = r.rest.membrane;
  const int n = m.num_particles();
  {
    CsvTable t({"tip", "x_um", "y_um", "z_um", "tip_radius_um", "height_um"});
    for (const Spicule& s : r.spicules.spicules)
      t.add_row({static_cast<double>(s.tip), s.tip_position_um.x(), s.tip_position_um.y(), s.tip_position_um.z(),
                 s.tip_radius_um, s.height_um});
    dir.csv("spicules.csv", t);
  }
  VtkField region{"spicule_region", 1, {}};
  for (int k : region_of_particle(m, r.regions)) region.values.push_back(k);
  VtkField curvature{"mean_curvature_per_um", 1, r.curvature};
  VtkField tips{"spicule_tip", 1, std::vector<double>(static_cast<std::size_t>(n), 0.0)};
  for (const Spicule& s : r.spicules.spicules) tips.values[static_cast<std::size_t>(s.tip)] = 1.0;
  ShapeRenderOptions ro;
  ro.title = fmt::format("{} {} {}D N={}: {} spicules, sphericity {:.3f}", o.rest.preset,
                         o.rest.params.morphology.stage.empty() ? std::string("(explicit morphology)") : o.rest.params.morphology.stage,
                         m.dim, n, r.spicules.count(), r.spicules.sphericity);
  ro.colour_field = r.curvature;
  ro.top_and_side = m.dim == 3;
  ro.elevation_deg = 0;
  write_shape_svg(dir.file("shape.svg"), to_principal_frame(m, r.rest.metrics), ro);
  write_rest_files(dir, r.rest, o.rest, {curvature, region, tips});
  // The report of a rest with a morphology: its stage and spicules beside Table 7.2's inputs.
  const std::string summary = shape_summary_json(r, o);
  const nlohmann::ordered_json mj = nlohmann::ordered_json::parse(summary).value("morphology", nlohmann::ordered_json::object());
  RunReport& report = dir.report();
  report.title = fmt::format("erythro shape: {} {}, {}D, N = {}", o.rest.preset, mj.value("stage", std::string("(explicit morphology)")), m.dim, n);
  std::vector<std::vector<nlohmann::ordered_json>>& rows = report.tables.front().rows;  // the rest's key results
  rows.push_back({"spicules detected", mj.value("spicules_detected", nlohmann::ordered_json(nullptr)),
                  mj.value("N_spic", nlohmann::ordered_json(nullptr)), "1 (Table 7.2: N_spic)"});
  const nlohmann::ordered_json tip = mj.value("spicule_tip_radius_um", nlohmann::ordered_json::object());
  rows.push_back({"spicule tip radius (mean)", tip.value("mean", nlohmann::ordered_json(nullptr)),
                  tip.value("r_spic", nlohmann::ordered_json(nullptr)), "um (Table 7.2: r_spic)"});
  report.settings["scenario"] = "shape";
  dir.finish(summary);
}

}  // namespace erythro
