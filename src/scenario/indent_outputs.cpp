// Files of an indentation run (see write_indent_outputs in scenario/indent_outputs.hpp).
#include "erythro/scenario/indent_outputs.hpp"

#include <cmath>
#include <limits>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "erythro/contact/contact_stiffness.hpp"
#include "erythro/core/units.hpp"
#include "erythro/io/csv_table.hpp"
#include "erythro/io/displacement_field.hpp"
#include "erythro/io/mesh_io.hpp"
#include "erythro/io/run_json.hpp"
#include "erythro/io/svg_plot.hpp"
#include "erythro/report/report_shapes.hpp"
#include "erythro/report/run_report.hpp"
#include "erythro/scenario/loading_records.hpp"
#include "erythro/scenario/rest_branches.hpp"
#include "erythro/scenario/run_directory.hpp"

namespace erythro {
namespace {

using nlohmann::ordered_json;

// Experiment of thesis Sec. 4.2.1 / 4.2.4 (Barns et al. 2017): mean E of n = 26 cells from the
// Dimitriadis fit, 5 um spherical bead, mean adhered height.
constexpr double kReferenceE_kPa = 7.57;
constexpr double kReferenceRadius_um = 2.5;
constexpr double kReferenceHeight_um = 2.1;

// Resultant force at a depth, if the curve has it (before any slip) - else NaN.
double force_at(const IndentResult& r, double depth_um) {
  for (std::size_t k = 0; k < r.steps.size(); ++k)
    if (std::abs(r.steps[k].depth_um - depth_um) < 1e-9) return r.steps[k].resultant_pN;
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

ordered_json indent_settings_json(const IndentRecord& rec) {
  ordered_json j;
  j["scenario"] = "indent";
  j["preset"] = rec.preset;
  if (rec.rest.start) j["start"] = rest_start_json(*rec.rest.start);
  j["dim"] = rec.params.dim;
  j["n"] = rec.cell.membrane.num_particles();
  ordered_json probe;
  probe["shape"] = to_string(rec.options.probe.shape);
  probe["radius_um"] = rec.options.probe.radius_um;
  if (rec.options.probe.shape != ProbeShape::Sphere) probe["half_angle_deg"] = rec.options.probe.half_angle_deg;
  probe["position_um"] = rec.options.position_um;
  j["probe"] = probe;
  ordered_json depths = ordered_json::array();
  for (double d : rec.options.depths_um) depths.push_back(d * 1e3);
  j["depths_nm"] = depths;
  j["contact_stiffness_pN_per_um"] = rec.options.contact_stiffness;
  j["contact_factor"] = rec.options.contact_factor;
  j["adhesion"] = {{"mode", to_string(rec.adhesion.mode)}, {"value", rec.adhesion.value}};
  j["minimizer"] = to_string(rec.options.minimizer);
  j["force_tolerance_relative"] = rec.options.minimizer_options.force_tolerance;
  j["model"] = model_parameters_json(rec.params);
  return j;
}

double reference_indentation_force(double depth_um) {
  HertzGeometry g;
  g.radius_um = kReferenceRadius_um;
  g.height_um = kReferenceHeight_um;
  return hertz_force(HertzModel::DimitriadisThesis, g, kReferenceE_kPa * units::kPa, depth_um);
}

std::string indent_summary_json(const IndentRecord& rec) {
  const IndentResult& r = rec.result;
  const AdheredState& c = rec.cell;
  const int dim = rec.params.dim;
  ordered_json j;
  j["erythro_version"] = ERYTHRO_VERSION;
  j["scenario"] = "indent";
  j["dim"] = dim;
  j["n"] = c.membrane.num_particles();
  j["preset"] = rec.preset;
  j["converged"] = r.converged && c.summary.converged() && rec.rest.converged;
  // The adhered state (the keys the issue names, then the details).
  j["height_um"] = c.height_um;
  j["contact_diameter_um"] = c.contact_diameter_um;
  if (dim == 3) j["contact_area_um2"] = c.contact_area_um2;
  else j["contact_length_um"] = c.contact_length_um;
  j["upper_surface"] = c.upper_surface;
  j["force_100nm_nN"] = number_or_null(units::to_nanonewton(force_at(r, 0.1)));
  j["force_200nm_nN"] = number_or_null(units::to_nanonewton(force_at(r, 0.2)));
  ordered_json hz = ordered_json::object();
  for (const IndentFit& f : r.fits) {
    ordered_json e;
    e["model"] = to_string(f.fit.model);
    e["E_kPa"] = units::to_kilopascal(f.fit.youngs_modulus);
    e["rms_nN"] = units::to_nanonewton(f.fit.rms_pN);
    e["rms_relative"] = f.fit.rms_relative;
    e["points"] = f.fit.points;
    e["depth_min_nm"] = f.fit.depth_min_um * 1e3;
    e["depth_max_nm"] = f.fit.depth_max_um * 1e3;
    if (!f.radius_source.empty()) {
      e["radius_um"] = f.fit.geometry.radius_um;
      e["radius_source"] = f.radius_source;
    }
    if (!f.height_source.empty()) {
      e["height_um"] = f.fit.geometry.height_um;
      e["height_source"] = f.height_source;
    }
    if (!is_spherical(f.fit.model)) e["half_angle_deg"] = f.fit.geometry.half_angle_deg;
    e["nu"] = f.fit.geometry.nu;
    hz[f.key] = e;
  }
  j["hertz"] = hz;
  ordered_json ref;
  ref["equation"] = "thesis Eq. 4.1 (Dimitriadis bonded, printed +0.0975 chi^4)";
  ref["E_kPa"] = kReferenceE_kPa;
  ref["R_um"] = kReferenceRadius_um;
  ref["h_um"] = kReferenceHeight_um;
  ref["force_100nm_nN"] = units::to_nanonewton(reference_indentation_force(0.1));
  ref["force_200nm_nN"] = units::to_nanonewton(reference_indentation_force(0.2));
  j["reference"] = ref;
  ordered_json slip;
  slip["detected"] = r.slip_detected;
  slip["depth_nm"] = r.slip_detected ? ordered_json(r.slip_depth_um * 1e3) : ordered_json(nullptr);
  slip["reason"] = r.slip_reason;
  j["slip"] = slip;
  ordered_json through;
  through["detected"] = r.tip_through_membrane;
  through["depth_nm"] = r.tip_through_membrane ? ordered_json(r.tip_through_depth_um * 1e3) : ordered_json(nullptr);
  through["test"] = fmt::format(
      "the probe tip lies inside the membrane surface (winding number > 0.5) by more than {} x the mean edge length",
      kTipThroughFraction);
  j["tip_through_membrane"] = through;
  j["fit_depth_points"] = r.fit_points_end;

  ordered_json probe;
  probe["shape"] = to_string(rec.options.probe.shape);
  if (rec.options.probe.shape == ProbeShape::Sphere) {
    probe["diameter_um"] = 2 * rec.options.probe.radius_um;
  } else {
    if (rec.options.probe.shape == ProbeShape::Cone) probe["tip_radius_um"] = rec.options.probe.radius_um;
    probe["half_angle_deg"] = rec.options.probe.half_angle_deg;
  }
  probe["position_um"] = rec.options.position_um;
  j["probe"] = probe;
  j["contact_stiffness_N_per_m"] = r.contact_stiffness / (units::N / units::m);
  j["contact_factor"] = rec.options.contact_stiffness > 0
                            ? ordered_json(nullptr)
                            : ordered_json(rec.options.contact_factor > 0 ? rec.options.contact_factor : kDefaultContactFactor);
  j["contact_rule"] = "k_con = contact_factor x k_b / (mean edge x reference radius) unless given";
  j["first_contact_tip_height_um"] = r.first_contact_tip_height_um;
  j["contact_height_um"] = r.contact_height_um;
  j["surface_radius_um"] = number_or_null(r.surface_radius_um);
  j["effective_radius_um"] = number_or_null(r.effective_radius_um);
  double max_pen = 0, mean_pen = 0;
  int with_contact = 0;
  for (const IndentStep& s : r.steps) {
    max_pen = std::max(max_pen, s.max_penetration_um);
    if (s.contact_particles > 0) {
      mean_pen += s.mean_penetration_um;
      ++with_contact;
    }
  }
  j["max_penetration_nm"] = max_pen * 1e3;
  j["mean_penetration_nm"] = with_contact > 0 ? mean_pen / with_contact * 1e3 : 0.0;

  ordered_json adh;
  adh["mode"] = to_string(rec.adhesion.mode);
  adh["value"] = rec.adhesion.value;
  adh["value_unit"] = rec.adhesion.mode == AdhesionMode::Fraction ? "fraction of particles" : "um";
  adh["adhered_particles"] = c.num_adhered;
  adh["centre_height_um"] = c.centre_height_um;
  adh["top_max_height_um"] = c.top_max_height_um;
  adh["dimple_depth_um"] = c.dimple_depth_um;
  adh["upper_surface_measure"] =
      "dimple depth = highest point of the top surface in the x-z section minus its height on the axis; "
      "dome when <= 1% of the height, else biconcave";
  adh["substrate_stiffness_N_per_m"] = c.substrate_stiffness / (units::N / units::m);
  adh["max_substrate_penetration_nm"] = c.max_substrate_penetration_um * 1e3;
  adh["minimizer"] = minimizer_summary_json(c.summary);
  j["adhesion"] = adh;
  j["rest"] = rest_record_json(rec.rest);
  if (rec.rest.start) j["start"] = rest_start_json(*rec.rest.start);
  add_loading_model_json(j, rec.params, rec.rest.membrane, rec.options.minimizer, rec.options.minimizer_options);
  j["steps"] = loading_steps_json(r.steps, [](const IndentStep& s, ordered_json& sj) { sj["depth_nm"] = s.depth_um * 1e3; });
  j["evaluations"] = r.evaluations;
  j["indent_wall_s"] = r.wall_s;
  return j.dump(2) + "\n";
}

namespace {

// curve.csv: one row per depth step.
CsvTable indent_curve_table(const IndentRecord& rec) {
  const IndentResult& r = rec.result;
  const int dim = rec.params.dim;
  std::vector<std::string> cols = {"depth_nm", "tip_height_um", "vertical_force_nN", "horizontal_force_nN"};
  if (dim == 3) cols.push_back("force_y_nN");
  cols.insert(cols.end(), {"resultant_force_nN", "reference_eq4_1_nN"});
  for (const auto& name : r.term_names) cols.push_back("energy_" + name + "_J");
  cols.insert(cols.end(), {"energy_total_J", "contact_particles", dim == 3 ? "contact_area_um2" : "contact_length_um",
                           "max_penetration_nm", "mean_penetration_nm", "substrate_penetration_nm",
                           "tip_inside_nm", "converged", "iterations", "max_force_pN"});
  CsvTable t(cols);
  for (const IndentStep& s : r.steps) {
    std::vector<double> row = {s.depth_um * 1e3, s.tip_height_um, units::to_nanonewton(s.vertical_pN),
                               units::to_nanonewton(s.horizontal_pN)};
    if (dim == 3) row.push_back(units::to_nanonewton(s.force_y_pN));
    row.push_back(units::to_nanonewton(s.resultant_pN));
    row.push_back(units::to_nanonewton(reference_indentation_force(s.depth_um)));
    double total = 0;
    for (double e : s.term_energy) {
      row.push_back(units::to_joule(e));
      total += e;
    }
    row.push_back(units::to_joule(total));
    row.push_back(s.contact_particles);
    row.push_back(dim == 3 ? s.contact_area_um2 : s.contact_length_um);
    row.push_back(s.max_penetration_um * 1e3);
    row.push_back(s.mean_penetration_um * 1e3);
    row.push_back(s.substrate_penetration_um * 1e3);
    row.push_back(s.tip_inside_um * 1e3);
    row.push_back(s.summary.converged() ? 1 : 0);
    row.push_back(static_cast<double>(s.summary.iterations));
    row.push_back(s.summary.max_force);
    t.add_row(row);
  }
  return t;
}

// adhered_section.csv and its figure.
void add_adhered_section(RunDirectory& dir, const IndentRecord& rec) {
  const AdheredState& c = rec.cell;
  CsvTable t({"x_um", "z_um"});
  for (const auto& q : c.section) t.add_row({q.x(), q.y()});
  dir.csv("adhered_section.csv", t);
  PlotSeries s{"adhered", {}, {}, "#1f77b4"};
  for (const auto& q : c.section) {
    s.x.push_back(q.x());
    s.y.push_back(q.y());
  }
  if (!s.x.empty()) {
    s.x.push_back(s.x.front());
    s.y.push_back(s.y.front());
  }
  PlotSeries sub{"substrate", {s.x.empty() ? -5.0 : -6.0, 6.0}, {0.0, 0.0}, "#7f7f7f", true};
  const std::string title = fmt::format("{} adhered: height {:.2f} um, contact {:.2f} um, {}", rec.preset, c.height_um,
                                        c.contact_diameter_um, c.upper_surface);
  dir.figure({"adhered_section", {title, "x (um)", "z (um)", false, true}, {s, sub}, {},
              "Cross-section (x-z plane) of the adhered cell before indentation.", {}});
}

// The force-depth and energy figures, then the rest's.
void add_indent_figures(RunDirectory& dir, const IndentRecord& rec) {
  const IndentResult& r = rec.result;
  const AdheredState& c = rec.cell;
  PlotSeries res{"resultant", {}, {}, "#1f77b4"}, ver{"vertical", {}, {}, "#ff7f0e", true};
  PlotSeries ref{"Eq. 4.1, 7.57 kPa", {}, {}, "#d62728", true};
  for (const IndentStep& s : r.steps) {
    res.x.push_back(s.depth_um * 1e3);
    res.y.push_back(units::to_nanonewton(s.resultant_pN));
    ver.x.push_back(s.depth_um * 1e3);
    ver.y.push_back(units::to_nanonewton(s.vertical_pN));
    ref.x.push_back(s.depth_um * 1e3);
    ref.y.push_back(units::to_nanonewton(reference_indentation_force(s.depth_um)));
  }
  std::vector<PlotSeries> series = {res, ver, ref};
  for (const IndentFit& f : r.fits) {
    if (f.key != "dimitriadis" && f.key != "hertz" && f.key != "briscoe" && f.key != "rico") continue;
    PlotSeries fs{fmt::format("{} {:.3g} kPa", f.key, units::to_kilopascal(f.fit.youngs_modulus)), {}, {},
                  f.key == "hertz" ? "#2ca02c" : f.key == "dimitriadis" ? "#9467bd" : "#8c564b", true};
    for (const IndentStep& s : r.steps) {
      fs.x.push_back(s.depth_um * 1e3);
      fs.y.push_back(units::to_nanonewton(hertz_force(f.fit.model, f.fit.geometry, f.fit.youngs_modulus, s.depth_um)));
    }
    series.push_back(std::move(fs));
  }
  const std::string title = fmt::format("{} (N={}): {} probe at x = {:.2f} um", rec.preset, c.membrane.num_particles(),
                                        to_string(rec.options.probe.shape), rec.options.position_um);
  dir.figure({"force_depth", {title, "depth (nm)", "force (nN)"}, series, {},
              "Resultant and vertical force on the probe against depth, the experiment's reference curve (thesis "
              "Eq. 4.1: Dimitriadis bonded, E = 7.57 kPa, R = 2.5 um, h = 2.1 um; Barns et al. 2017, n = 26 cells) and "
              "the Hertz-family fits of erythro's curve (moduli in the legend).",
              {}});
  std::vector<double> depth_nm;
  std::vector<std::vector<double>> energies;
  for (const IndentStep& st : r.steps) {
    depth_nm.push_back(st.depth_um * 1e3);
    energies.push_back(st.term_energy);
  }
  dir.figure({"energy_depth", {rec.preset + ": energy per term at each depth", "depth (nm)", "energy (J)", true},
              energy_term_series(r.term_symbols, depth_nm, energies), {},
              "Stored energy of each term at the end of each depth step.", {}});
  add_rest_figures(dir, rec.rest, rec.preset, "rest_");
}

// adhered.vtp and the series of the cell at each depth (shapes/, shapes.pvd).
void write_indent_vtk(RunDirectory& dir, const IndentRecord& rec) {
  const IndentResult& r = rec.result;
  const AdheredState& c = rec.cell;
  const int dim = rec.params.dim;
  VtkField adhered{"adhered", 1, {}};
  for (unsigned char a : c.adhered) adhered.values.push_back(a);
  dir.vtp("adhered.vtp", dim, c.membrane.surface.get(), c.membrane.positions, {adhered});
  std::vector<VtkFrame> depths;
  for (const IndentStep& s : r.steps) {
    if (s.positions.size() == 0) continue;
    depths.push_back({fmt::format("shapes/depth_{:06.1f}nm.vtp", s.depth_um * 1e3), s.depth_um * 1e3, 0, dim, c.membrane.surface.get(),
                      s.positions, {displacement_field(dim, s.positions, c.membrane.positions), adhered}});
  }
  dir.vtk_series("shapes.pvd", depths);
}

// report.html's 3D view, key results, title and settings.
void fill_indent_report(RunReport& report, const IndentRecord& rec) {
  const IndentResult& r = rec.result;
  const AdheredState& c = rec.cell;
  const int dim = rec.params.dim;
  std::vector<ShapeFrameInput> frames = {{"adhered (depth 0)", c.membrane.surface, c.membrane.positions, {}}};
  for (const IndentStep& s : r.steps) {
    if (s.positions.size() == 0) continue;
    ReportSphere probe;
    const bool sphere = rec.options.probe.shape == ProbeShape::Sphere;
    probe.radius = sphere ? rec.options.probe.radius_um : 0.08;
    const double up = s.tip_height_um + (sphere ? probe.radius : 0.0);
    probe.center[0] = rec.options.position_um;
    probe.center[dim == 3 ? 2 : 1] = up;
    probe.label = sphere ? "probe" : "probe tip";
    frames.push_back({fmt::format("depth {:.0f} nm, force {:.3f} nN", s.depth_um * 1e3, units::to_nanonewton(s.resultant_pN)),
                      c.membrane.surface, s.positions, {probe}});
  }
  report.shapes = report_shapes(dim, frames, &c.membrane.positions,
                                "The cell at each depth with the probe (drag to rotate, scroll to zoom); fields relative to the adhered cell",
                                c.membrane, rec.params);
  ReportTable t{"Key results", "erythro's values beside the experiment's (thesis Sec. 4.2)", {"quantity", "erythro", "experiment", "unit"}, {}, -1};
  t.rows.push_back({"adhered height", c.height_um, kReferenceHeight_um, "um"});
  if (dim == 3) t.rows.push_back({"contact area", c.contact_area_um2, 54.7, "um^2"});
  t.rows.push_back({"force at 100 nm", number_or_null(units::to_nanonewton(force_at(r, 0.1))),
                    units::to_nanonewton(reference_indentation_force(0.1)), "nN"});
  t.rows.push_back({"force at 200 nm", number_or_null(units::to_nanonewton(force_at(r, 0.2))),
                    units::to_nanonewton(reference_indentation_force(0.2)), "nN"});
  for (const IndentFit& f : r.fits)
    if (f.key == "dimitriadis" || f.key == "hertz")
      t.rows.push_back({"E from the " + f.key + " fit", units::to_kilopascal(f.fit.youngs_modulus),
                        f.key == "dimitriadis" ? ordered_json(kReferenceE_kPa) : ordered_json(nullptr), "kPa"});
  t.rows.push_back({"converged", r.converged && c.summary.converged() && rec.rest.converged ? "yes" : "no", nullptr, ""});
  report.tables.push_back(std::move(t));
  report.title = fmt::format("erythro indent: {} {}D, N = {}, {} probe at x = {:.2f} um", rec.preset, dim, c.membrane.num_particles(),
                             to_string(rec.options.probe.shape), rec.options.position_um);
  report.subtitle = r.converged ? "every depth step converged" : "NOT every depth step converged: see the summary";
  report.settings = indent_settings_json(rec);
}

}  // namespace

void write_indent_outputs(const IndentRecord& rec, const std::filesystem::path& path) {
  RunDirectory dir(path, {"shapes"});
  dir.csv("curve.csv", indent_curve_table(rec));
  add_adhered_section(dir, rec);
  add_indent_figures(dir, rec);
  write_indent_vtk(dir, rec);
  fill_indent_report(dir.report(), rec);
  dir.finish(indent_summary_json(rec));
}

}  // namespace erythro
