// Files of a resting-shape run (see write_rest_outputs in scenario/rest.hpp).
#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "erythro/analysis/physical_moduli_json.hpp"
#include "erythro/analysis/shape_metrics_json.hpp"
#include "erythro/core/units.hpp"
#include "erythro/io/atomic_file.hpp"
#include "erythro/io/csv_table.hpp"
#include "erythro/io/mesh_io.hpp"
#include "erythro/io/run_json.hpp"
#include "erythro/io/svg_plot.hpp"
#include "erythro/mesh/generators.hpp"
#include "erythro/report/report_shapes.hpp"
#include "erythro/report/run_report.hpp"
#include "erythro/scenario/rest.hpp"

namespace erythro {
namespace {

using nlohmann::ordered_json;

}  // namespace

std::vector<ReportFigure> write_rest_figures(const RestResult& r, const std::string& preset, const std::filesystem::path& dir,
                                             const std::string& prefix) {
  const int dim = r.membrane.dim;
  std::vector<ReportFigure> figures;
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
  figures.push_back(write_figure(
      dir, {prefix + "profile", {title, "x (um)", "z (um)", false, true}, curves, {},
            "Cross-section through the axis of symmetry (x-z plane) against the Evans-Fung 1972 fit of the measured "
            "discocyte (thesis Eq. 2.1) and Ponder's fit; erythro's outline in its principal frame.", {}}));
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
  figures.push_back(write_figure(
      dir, {prefix + "energy", {preset + ": energy per term", "iteration", "energy (J)", true}, energy, {},
            "Energy of each term and the total against the minimiser's iteration (cumulative over refinement stages).",
            {}}));
  return figures;
}

ordered_json rest_settings_json(const RestOptions& o) {
  ordered_json j;
  j["scenario"] = "rest";
  j["preset"] = o.preset;
  j["dim"] = o.params.dim;
  j["n_initial"] = o.params.n;
  j["refine"] = o.refine;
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
  j["mesh"] = o.params.dim == 2 ? fmt::format("ring of {} particles", r.membrane.num_particles())
                                : describe_sphere_count(r.membrane.num_particles());
  j["preset"] = o.preset;
  if (o.start_params) j["start_preset"] = o.start_preset;
  if (o.start_shape) j["start_shape"] = o.start_shape_source;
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

void write_rest_outputs(const RestResult& r, const RestOptions& o, const std::filesystem::path& dir,
                        const std::vector<VtkField>& extra_shape_fields, const std::string& summary_json) {
  std::filesystem::create_directories(dir);
  std::filesystem::remove(dir / "summary.json");  // a stale summary must not vouch for new files
  const int dim = o.params.dim;
  RunReport report;
  report.title = fmt::format("erythro rest: {} {}D, N = {}", o.preset, dim, r.membrane.num_particles());
  report.subtitle = fmt::format("{}; {} after {} iterations, {:.1f} s", r.converged ? "converged" : "NOT CONVERGED", r.termination,
                                r.iterations, r.wall_s);
  {
    CsvTable t({"x_um", "z_um"});
    for (const auto& q : r.metrics.section) t.add_row({q.x(), q.y()});
    t.write(dir / "profile.csv");
  }
  for (const DiscocyteProfile* ref : {&evans_fung_1972(), &ponder_fit()}) {
    CsvTable t({"x_um", "z_um"});
    for (const auto& q : ref->outline(400)) t.add_row({q.x(), q.y()});
    t.write(dir / (ref->name + ".csv"));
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
    t.write(dir / "energy.csv");
  }
  for (ReportFigure& f : write_rest_figures(r, o.preset, dir)) report.figures.push_back(std::move(f));
  auto displacement_field = [&](const Eigen::VectorXd& x, const Eigen::VectorXd& ref) {
    VtkField f{"displacement_um", 3, {}};
    const int n = static_cast<int>(x.size()) / dim;
    f.values.reserve(3 * static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i)
      for (int d = 0; d < 3; ++d) f.values.push_back(d < dim ? x[dim * i + d] - ref[dim * i + d] : 0.0);
    return f;
  };
  std::vector<VtkField> shape_fields = {displacement_field(r.membrane.positions, r.membrane.reference)};
  shape_fields.insert(shape_fields.end(), extra_shape_fields.begin(), extra_shape_fields.end());
  write_vtp(dir / "shape.vtp", dim, r.membrane.surface.get(), r.membrane.positions, shape_fields);
  std::vector<PvdEntry> entries;
  for (std::size_t i = 0; i < r.snapshots.size(); ++i) {
    const Snapshot& s = r.snapshots[i];
    const std::string name = fmt::format("snapshots/shape_{:04d}.vtp", i);
    write_vtp(dir / name, dim, s.surface.get(), s.positions);
    entries.push_back({static_cast<double>(s.iteration), name});
  }
  write_pvd(dir / "shapes.pvd", entries);
  const std::string summary = summary_json.empty() ? rest_summary_json(r, o) : summary_json;
  {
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
    t.rows.push_back({"shape", m.branch + ", " + m.concavity, "biconcave", ""});
    t.rows.push_back({"converged", r.converged ? "yes" : "no", nullptr, ""});
    report.summary = ordered_json::parse(summary);
    if (const auto& mj = report.summary.value("morphology", ordered_json::object()); report.summary.value("scenario", "") == "shape") {
      // erythro shape (a rest with a morphology): its stage and spicules beside Table 7.2's inputs.
      report.title = fmt::format("erythro shape: {} {}, {}D, N = {}", o.preset, mj.value("stage", std::string("(explicit morphology)")), dim,
                                 r.membrane.num_particles());
      t.rows.push_back({"spicules detected", mj.value("spicules_detected", ordered_json(nullptr)), mj.value("N_spic", ordered_json(nullptr)),
                        "1 (Table 7.2: N_spic)"});
      const ordered_json tip = mj.value("spicule_tip_radius_um", ordered_json::object());
      t.rows.push_back({"spicule tip radius (mean)", tip.value("mean", ordered_json(nullptr)), tip.value("r_spic", ordered_json(nullptr)),
                        "um (Table 7.2: r_spic)"});
    }
    report.tables.push_back(std::move(t));
    report.settings = rest_settings_json(o);
    report.settings["scenario"] = report.summary.value("scenario", "rest");
    write_report_html(dir / "report.html", report);
  }
  write_file_atomic(dir / "summary.json", summary);
}

}  // namespace erythro
