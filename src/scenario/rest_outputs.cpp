// Files of a resting-shape run (see write_rest_outputs in scenario/rest.hpp).
#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "erythro/analysis/physical_moduli_json.hpp"
#include "erythro/analysis/shape_metrics_json.hpp"
#include "erythro/core/units.hpp"
#include "erythro/io/csv_table.hpp"
#include "erythro/io/displacement_field.hpp"
#include "erythro/io/mesh_io.hpp"
#include "erythro/io/run_json.hpp"
#include "erythro/mesh/generators.hpp"
#include "erythro/report/report_shapes.hpp"
#include "erythro/report/run_report.hpp"
#include "erythro/scenario/rest.hpp"
#include "erythro/scenario/rest_branches.hpp"
#include "erythro/scenario/run_directory.hpp"

namespace erythro {
namespace {

using nlohmann::ordered_json;

// The continuation's preset and the start shape's file of the kept start (the branch control's
// record; run_rest alone: the options').
void add_start_keys(ordered_json& j, const RestResult& r, const RestOptions& o) {
  if (r.start) {
    if (r.start->used.kind == StartSpec::Kind::Preset) j["start_preset"] = r.start->used.value;
    if (r.start->used.kind == StartSpec::Kind::File) j["start_shape"] = r.start->used.value;
    return;
  }
  if (o.start_params) j["start_preset"] = o.start_preset;
  if (o.start_shape) j["start_shape"] = o.start_shape_source;
}

}  // namespace

void add_rest_figures(RunDirectory& dir, const RestResult& r, const std::string& preset, const std::string& prefix) {
  const int dim = r.membrane.dim;
  PlotSeries ours{"erythro", {}, {}, "#1f77b4"};
  for (const auto& q : r.metrics.section) {
    ours.x.push_back(q.x());
    ours.y.push_back(q.y());
  }
  if (!ours.x.empty()) {
    ours.x.push_back(ours.x.front());
    ours.y.push_back(ours.y.front());
  }
  std::vector<PlotSeries> curves = {ours};
  const char* colors[] = {"#d62728", "#2ca02c"};
  int c = 0;
  for (const DiscocyteProfile* ref : {&evans_fung_1972(), &ponder_fit()}) {
    PlotSeries s{ref->name == "evans_fung" ? "Evans-Fung 1972" : "Ponder fit", {}, {}, colors[c++], true};
    for (const auto& q : ref->outline(400)) {
      s.x.push_back(q.x());
      s.y.push_back(q.y());
    }
    s.x.push_back(s.x.front());
    s.y.push_back(s.y.front());
    curves.push_back(std::move(s));
  }
  const std::string title = fmt::format("{} {}D N={}: cross-section (EF rms {:.3f} um)", preset, dim,
                                        r.membrane.num_particles(), r.evans_fung.rms_um);
  dir.figure({prefix + "profile", {title, "x (um)", "z (um)", false, true}, curves, {},
              "Cross-section through the axis of symmetry (x-z plane) against the Evans-Fung 1972 fit of the measured "
              "discocyte (thesis Eq. 2.1) and Ponder's fit; erythro's outline in its principal frame.", {}});
  std::vector<double> iteration;
  std::vector<std::vector<double>> energies;
  PlotSeries total{"total", {}, {}, "#000000", true};
  for (const EnergyRecord& e : r.energy_history) {
    iteration.push_back(static_cast<double>(e.iteration));
    energies.push_back(e.terms);
    total.y.push_back(units::to_joule(e.total));
  }
  total.x = iteration;
  std::vector<PlotSeries> energy = energy_term_series(r.term_symbols, iteration, energies);
  energy.push_back(std::move(total));
  dir.figure({prefix + "energy", {preset + ": energy per term", "iteration", "energy (J)", true}, energy, {},
              "Energy of each term and the total against the minimiser's iteration (cumulative over refinement stages).", {}});
}

ordered_json rest_settings_json(const RestOptions& o) {
  ordered_json j;
  j["scenario"] = "rest";
  j["preset"] = o.preset;
  j["dim"] = o.params.dim;
  j["n_initial"] = o.params.n;
  j["refine"] = o.refine;
  j["coarse_start_min_n"] = effective_coarse_start_min_n(o);
  j["multilevel_min_n"] = effective_multilevel_min_n(o);
  if (o.start_params) j["start_preset"] = o.start_preset;
  if (o.start_shape) j["start_shape"] = o.start_shape_source;
  j["minimizer"] = to_string(o.minimizer);
  j["force_tolerance_relative"] = o.minimizer_options.force_tolerance;
  j["perturbation_um"] = o.perturbation_um;
  j["seed"] = o.seed;
  j["model"] = model_parameters_json(o.params);
  return j;
}

std::string rest_summary_json(const RestResult& r, const RestOptions& o) {
  const ShapeMetrics& mt = r.metrics;
  ordered_json j;
  j["erythro_version"] = ERYTHRO_VERSION;
  j["scenario"] = "rest";
  j["dim"] = o.params.dim;
  j["n"] = r.membrane.num_particles();
  j["n_initial"] = o.params.n;
  j["refine"] = o.refine;
  j["coarse_levels"] = r.coarse_levels;
  j["multilevel_min_n"] = effective_multilevel_min_n(o);  // 0: none
  j["mesh"] = o.params.dim == 2 ? fmt::format("ring of {} particles", r.membrane.num_particles())
                                : describe_sphere_count(r.membrane.num_particles());
  j["preset"] = o.preset;
  add_start_keys(j, r, o);
  if (r.start) j["start"] = rest_start_json(*r.start);
  j["minimizer"] = to_string(o.minimizer);
  j["converged"] = r.converged;
  j["termination"] = r.termination;
  j["iterations"] = r.iterations;
  j["evaluations"] = r.evaluations;
  j["wall_s"] = r.wall_s;
  const MinimizerSummary& last = r.stages.back().summary;
  ordered_json e;
  for (std::size_t i = 0; i < r.term_names.size(); ++i) e[r.term_names[i]] = units::to_joule(last.term_energy[i]);
  e["total"] = units::to_joule(last.energy);
  j["energy_J"] = e;
  ordered_json sym;
  for (std::size_t i = 0; i < r.term_names.size(); ++i) sym[r.term_names[i]] = r.term_symbols[i];
  j["energy_terms"] = sym;
  j["max_force_pN"] = last.max_force;
  j["force_tolerance_pN"] = last.force_tolerance_abs;
  add_shape_metrics_json(j, mt, r.evans_fung, r.ponder);
  // The thickness at every radius against the reference profiles (thickness.csv), r <= R0 of each.
  j["evans_fung"]["thickness_rms_um"] = thickness_rms_um(r.thickness, evans_fung_1972(), evans_fung_1972().R0_um);
  j["ponder"]["thickness_rms_um"] = thickness_rms_um(r.thickness, ponder_fit(), ponder_fit().R0_um);
  j["saddle_escapes"] = r.saddle_escapes;
  ordered_json stages = ordered_json::array();
  for (const RestStage& s : r.stages) {
    ordered_json sj;
    sj["n"] = s.n;
    sj.update(minimizer_summary_json(s.summary));
    sj["saddle_escapes"] = s.saddle_escapes;
    stages.push_back(sj);
  }
  j["stages"] = stages;
  j["model"] = model_parameters_json(o.params);
  j["physical_moduli"] = physical_moduli_json(physical_moduli(o.params, r.membrane));
  j["perturbation_um"] = o.perturbation_um;
  j["seed"] = o.seed;
  j["force_tolerance_relative"] = o.minimizer_options.force_tolerance;
  return j.dump(2) + "\n";
}

namespace {

// profile.csv, thickness.csv, evans_fung.csv, ponder.csv, energy.csv.
void write_rest_tables(RunDirectory& dir, const RestResult& r) {
  {
    CsvTable t({"x_um", "z_um"});
    for (const auto& q : r.metrics.section) t.add_row({q.x(), q.y()});
    dir.csv("profile.csv", t);
  }
  {
    // Thickness against the distance from the axis, with the references' 2 z(r) (0 beyond R0).
    CsvTable t({"r_um", "thickness_um", "thickness_min_um", "thickness_max_um", "evans_fung_thickness_um", "ponder_thickness_um"});
    const ThicknessProfile& p = r.thickness;
    for (std::size_t i = 0; i < p.r_um.size(); ++i)
      t.add_row({p.r_um[i], p.mean_um[i], p.min_um[i], p.max_um[i], 2 * evans_fung_1972().half_thickness(p.r_um[i]),
                 2 * ponder_fit().half_thickness(p.r_um[i])});
    dir.csv("thickness.csv", t);
  }
  for (const DiscocyteProfile* ref : {&evans_fung_1972(), &ponder_fit()}) {
    CsvTable t({"x_um", "z_um"});
    for (const auto& q : ref->outline(400)) t.add_row({q.x(), q.y()});
    dir.csv(ref->name + ".csv", t);
  }
  {
    std::vector<std::string> cols = {"iteration", "stage", "max_force_pN", "energy_total_J"};
    for (const auto& s : r.term_symbols) cols.push_back(s + "_J");
    CsvTable t(cols);
    for (const EnergyRecord& e : r.energy_history) {
      std::vector<double> row = {static_cast<double>(e.iteration), static_cast<double>(e.stage), e.max_force,
                                 units::to_joule(e.total)};
      for (double v : e.terms) row.push_back(units::to_joule(v));
      t.add_row(row);
    }
    dir.csv("energy.csv", t);
  }
}

// shape.vtp (displacement from the reference, then extra_shape_fields) and the minimisation's
// snapshots (snapshots/, shapes.pvd).
void write_rest_vtk(RunDirectory& dir, const RestResult& r, int dim, const std::vector<VtkField>& extra_shape_fields) {
  std::vector<VtkField> shape_fields = {displacement_field(dim, r.membrane.positions, r.membrane.reference)};
  shape_fields.insert(shape_fields.end(), extra_shape_fields.begin(), extra_shape_fields.end());
  dir.vtp("shape.vtp", dim, r.membrane.surface.get(), r.membrane.positions, shape_fields);
  std::vector<VtkFrame> snapshots;
  for (std::size_t i = 0; i < r.snapshots.size(); ++i) {
    const Snapshot& s = r.snapshots[i];
    snapshots.push_back({fmt::format("snapshots/shape_{:04d}.vtp", i), static_cast<double>(s.iteration), 0, dim, s.surface.get(),
                         s.positions, {}});
  }
  dir.vtk_series("shapes.pvd", snapshots);
}

// report.html's title, 3D view, key results and settings.
void fill_rest_report(RunReport& report, const RestResult& r, const RestOptions& o) {
  const int dim = o.params.dim;
  report.title = fmt::format("erythro rest: {} {}D, N = {}", o.preset, dim, r.membrane.num_particles());
  report.subtitle = fmt::format("{}; {} after {} iterations, {:.1f} s", r.converged ? "converged" : "NOT CONVERGED", r.termination,
                                r.iterations, r.wall_s);
  // The 3D view: the minimisation's snapshots (each stage's mesh), then the final shape, each in
  // its principal frame (symmetry axis along z: a rigid motion, so every field is unchanged).
  std::vector<ShapeFrameInput> frames;
  for (const Snapshot& s : r.snapshots) {
    Membrane sm;
    sm.dim = dim;
    sm.surface = s.surface;
    sm.positions = s.positions;
    sm.reference = s.positions;
    frames.push_back({fmt::format("stage {}, iteration {}", s.stage, s.iteration), s.surface,
                      to_principal_frame(sm, measure_shape(sm)).positions, {}});
  }
  frames.push_back({"final shape", r.membrane.surface, to_principal_frame(r.membrane, r.metrics).positions, {}});
  report.shapes = report_shapes(dim, frames, nullptr, "Shapes during the minimisation (drag to rotate, scroll to zoom)", r.membrane,
                                o.params);
  const ShapeMetrics& m = r.metrics;
  ReportTable t{"Key results", "erythro's resting shape beside the measured discocyte (Evans & Fung 1972, thesis Eq. 2.1: its formula's own dimensions)",
                {"quantity", "erythro", "Evans-Fung 1972", "unit"}, {}, -1};
  const DiscocyteProfile& ef = evans_fung_1972();
  t.rows.push_back({"diameter", m.diameter_um, ef.diameter_um(), "um"});
  t.rows.push_back({"maximum thickness", m.thickness_max_um, ef.thickness_max_um(), "um"});
  t.rows.push_back({"thickness at the centre", m.thickness_min_um, ef.thickness_at_centre_um(), "um"});
  t.rows.push_back({"profile rms distance to Evans-Fung", r.evans_fung.rms_um, nullptr, "um"});
  t.rows.push_back({"thickness rms against Evans-Fung (every 0.25 um to R0)", thickness_rms_um(r.thickness, ef, ef.R0_um), nullptr, "um"});
  t.rows.push_back({"shape", m.branch + ", " + m.concavity, "biconcave", ""});
  t.rows.push_back({"converged", r.converged ? "yes" : "no", nullptr, ""});
  report.tables.push_back(std::move(t));
  report.settings = rest_settings_json(o);
  if (r.start) {
    report.settings.erase("start_preset");
    report.settings.erase("start_shape");
    report.settings["start"] = rest_start_json(*r.start);
  }
}

}  // namespace


void write_rest_files(RunDirectory& dir, const RestResult& r, const RestOptions& o, const std::vector<VtkField>& extra_shape_fields) {
  write_rest_tables(dir, r);
  add_rest_figures(dir, r, o.preset);
  write_rest_vtk(dir, r, o.params.dim, extra_shape_fields);
  fill_rest_report(dir.report(), r, o);
}

void write_rest_outputs(const RestResult& r, const RestOptions& o, const std::filesystem::path& path) {
  RunDirectory dir(path);
  write_rest_files(dir, r, o);
  dir.finish(rest_summary_json(r, o));
}

}  // namespace erythro
