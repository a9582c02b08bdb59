// erythro hertz-fit: Hertz-family fits of any force-depth curve (simulated or measured).
#include <cstdio>
#include <tuple>
#include <optional>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "erythro/analysis/hertz.hpp"
#include "erythro/config/quantity.hpp"
#include "erythro/core/error.hpp"
#include "erythro/core/limits.hpp"
#include "erythro/core/units.hpp"
#include "erythro/io/atomic_file.hpp"
#include "erythro/io/csv_table.hpp"
#include "erythro/io/output_path.hpp"
#include "erythro/report/hertz_fit_report.hpp"

namespace erythro::cli {
namespace {

struct HertzFitArgs {
  std::string curve, depth_column, force_column, radius, height, half_angle, depth_min, depth_max, out;
  std::vector<std::string> models;
  double nu = 0.5;
};

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string column_list(const CsvTable& t) {
  std::string have;
  for (const auto& c : t.columns()) have += (have.empty() ? "" : ", ") + c;
  return have;
}

std::size_t find_column(const CsvTable& t, const std::string& name, const std::string& file) {
  for (std::size_t i = 0; i < t.columns().size(); ++i)
    if (t.columns()[i] == name) return i;
  throw InputError(file + ": column", name, "a column of the file; it has: " + column_list(t));
}

std::string pick(const CsvTable& t, const std::string& given, std::initializer_list<const char*> defaults,
                 const std::string& file, const char* what) {
  if (!given.empty()) return given;
  for (const char* d : defaults)
    for (const auto& c : t.columns())
      if (c == d) return c;
  std::string names;
  for (const char* d : defaults) names += (names.empty() ? "" : ", ") + std::string(d);
  throw InputError(file + ": " + what + " column", "(none found)",
                   fmt::format("one of {} (or name it with --{}-column); the file has: {}", names, what, column_list(t)));
}

double unit_of(const std::string& column, bool depth) {
  if (depth) {
    if (ends_with(column, "_nm")) return units::nm;
    if (ends_with(column, "_um")) return units::um;
    if (ends_with(column, "_m")) return units::m;
    throw InputError("--depth-column", column, "a column name ending in its unit: _nm, _um or _m");
  }
  if (ends_with(column, "_nN")) return units::nN;
  if (ends_with(column, "_pN")) return units::pN;
  if (ends_with(column, "_N")) return units::N;
  throw InputError("--force-column", column, "a column name ending in its unit: _nN, _pN or _N");
}

int run_hertz_fit(const HertzFitArgs& a) {
  if (!a.out.empty()) check_output_directory(a.out, "--out");
  const CsvTable t = read_csv(a.curve);
  const std::string dcol = pick(t, a.depth_column, {"depth_nm", "depth_um", "depth_m"}, a.curve, "depth");
  const std::string fcol =
      pick(t, a.force_column, {"resultant_force_nN", "force_nN", "force_pN", "vertical_force_nN"}, a.curve, "force");
  const std::size_t di = find_column(t, dcol, a.curve), fi = find_column(t, fcol, a.curve);
  const double du = unit_of(dcol, true), fu = unit_of(fcol, false);
  std::vector<double> depths, forces;
  for (std::size_t r = 0; r < t.num_rows(); ++r) {
    depths.push_back(t.row(r)[di] * du);
    forces.push_back(t.row(r)[fi] * fu);
  }
  HertzGeometry g;
  g.nu = a.nu;
  if (!a.radius.empty()) g.radius_um = parse_quantity(a.radius, QuantityKind::Length, "--radius");
  if (!a.height.empty()) g.height_um = parse_quantity(a.height, QuantityKind::Length, "--height");
  if (!a.half_angle.empty()) g.half_angle_deg = parse_quantity(a.half_angle, QuantityKind::Angle, "--half-angle");
  // A probe (or effective) radius and a sample height of an AFM experiment: 1 nm to 1 mm.
  constexpr double kMinLengthUm = 1e-3;
  for (const auto& [flag, text, value] : {std::tuple{"--radius", a.radius, g.radius_um}, std::tuple{"--height", a.height, g.height_um}})
    if (!text.empty() && !(value >= kMinLengthUm && value <= limits::kMaxProbeLengthUm))
      throw InputError(flag, text, fmt::format("a length from 1 nm to {} um (1 mm)", limits::kMaxProbeLengthUm));
  const double dmin = a.depth_min.empty() ? 0.0 : parse_quantity(a.depth_min, QuantityKind::Length, "--depth-min");
  const double dmax = a.depth_max.empty() ? 1e300 : parse_quantity(a.depth_max, QuantityKind::Length, "--depth-max");
  // An indentation curve pushes back: the probe's force is compressive (> 0) where it is deepest.
  double deepest_force = 0, deepest = -1;
  for (std::size_t i = 0; i < depths.size(); ++i)
    if (depths[i] >= dmin && depths[i] <= dmax && depths[i] > deepest) {
      deepest = depths[i];
      deepest_force = forces[i];
    }
  if (deepest >= 0 && !(deepest_force > 0))
    throw InputError(fcol, fmt::format("{:g} at the deepest point ({:g} um)", deepest_force / fu, deepest),
                     "a compressive force, > 0 where the probe is deepest: an indentation curve (forces "
                     "measured as the push of the probe into the cell; check the sign convention)");
  std::vector<HertzModel> models;
  for (const std::string& m : a.models) models.push_back(parse_hertz_model(m, "--model"));
  if (models.empty()) {
    if (g.radius_um > 0) models.push_back(HertzModel::Hertz);
    if (g.radius_um > 0 && g.height_um > 0 && g.nu == 0.5) models.push_back(HertzModel::DimitriadisThesis);
    if (g.radius_um > 0 && g.height_um > 0) models.push_back(HertzModel::DimitriadisBonded);
    if (g.half_angle_deg > 0) models.insert(models.end(), {HertzModel::Briscoe, HertzModel::Bilodeau, HertzModel::Rico});
    if (models.empty())
      throw InputError("--radius / --half-angle", "(none)",
                       "a probe radius (sphere models, with --height for Dimitriadis) and/or a half-angle (cone, pyramid)");
  }
  nlohmann::ordered_json j;
  j["curve"] = a.curve;
  j["depth_column"] = dcol;
  j["force_column"] = fcol;
  nlohmann::ordered_json fits;
  HertzFitReport report{a.curve, dcol, fcol, depths, forces, {}, {}};
  std::fprintf(stderr, "%-22s %12s %12s %10s %7s %s\n", "model", "E (kPa)", "rms (nN)", "rms/rms(F)", "points", "depths (nm)");
  for (HertzModel m : models) {
    const HertzFit f = fit_hertz(m, g, depths, forces, dmin, dmax);
    if (!(f.youngs_modulus > 0) || !std::isfinite(f.youngs_modulus))
      throw Error(fmt::format("{}: model {} fits E = {:g} kPa, not a positive modulus: the curve in the fit's range "
                              "does not grow like an indentation; check --depth-min/--depth-max and the columns",
                              a.curve, to_string(m), units::to_kilopascal(f.youngs_modulus)));
    nlohmann::ordered_json e;
    e["E_kPa"] = units::to_kilopascal(f.youngs_modulus);
    e["rms_nN"] = units::to_nanonewton(f.rms_pN);
    e["rms_relative"] = f.rms_relative;
    e["points"] = f.points;
    e["depth_min_nm"] = f.depth_min_um * 1e3;
    e["depth_max_nm"] = f.depth_max_um * 1e3;
    if (is_spherical(m)) e["radius_um"] = g.radius_um;
    if (m == HertzModel::DimitriadisThesis || m == HertzModel::DimitriadisBonded || m == HertzModel::DimitriadisNonBonded)
      e["height_um"] = g.height_um;
    if (!is_spherical(m)) e["half_angle_deg"] = g.half_angle_deg;
    e["nu"] = g.nu;
    fits[to_string(m)] = e;
    report.fits.push_back(f);
    std::fprintf(stderr, "%-22s %12.5g %12.4g %10.3g %7d %.1f-%.1f\n", to_string(m).c_str(), units::to_kilopascal(f.youngs_modulus),
                 units::to_nanonewton(f.rms_pN), f.rms_relative, f.points, f.depth_min_um * 1e3, f.depth_max_um * 1e3);
  }
  j["hertz"] = fits;
  const std::string text = j.dump(2) + "\n";
  if (!a.out.empty()) {  // the figures and the report first, fit.json last: a directory with it is complete
    report.summary = j;
    write_hertz_fit_report(a.out, report);
    write_file_atomic(std::filesystem::path(a.out) / "fit.json", text);
    std::fprintf(stderr, "erythro hertz-fit: files in %s (report.html, fit.json, fits.svg/.png, residuals.svg/.png)\n",
                 a.out.c_str());
  }
  std::fputs(text.c_str(), stdout);
  return kExitOk;
}

}  // namespace

Runner add_hertz_fit_command(CLI::App& app) {
  auto a = std::make_shared<HertzFitArgs>();
  CLI::App* sub = app.add_subcommand("hertz-fit", "Hertz-family Young's modulus fits of a force-depth curve (CSV)");
  sub->add_option("curve", a->curve, "CSV with a depth and a force column (e.g. an indent run's curve.csv)")->required();
  sub->add_option("--model", a->models,
                  "hertz, dimitriadis (thesis Eq. 4.1), dimitriadis_bonded, dimitriadis_nonbonded, briscoe, bilodeau, rico, "
                  "rico_thesis (repeatable; default: those the geometry allows)");
  sub->add_option("--radius", a->radius, "probe (or effective) radius for sphere models, e.g. 2.5um");
  sub->add_option("--height", a->height, "sample height for Dimitriadis, e.g. 2.1um");
  sub->add_option("--half-angle", a->half_angle, "cone/pyramid half-angle, e.g. 20deg");
  sub->add_option("--nu", a->nu, "Poisson's ratio (default 0.5)");
  sub->add_option("--depth-column", a->depth_column, "depth column (default depth_nm / depth_um / depth_m)");
  sub->add_option("--force-column", a->force_column, "force column (default resultant_force_nN / force_nN / force_pN)");
  sub->add_option("--depth-min", a->depth_min, "fit only depths >= this");
  sub->add_option("--depth-max", a->depth_max, "fit only depths <= this");
  sub->add_option("--out", a->out,
                  "also write DIR: fit.json, the curve with every fitted model (fits.svg/.png), the residuals "
                  "(residuals.svg/.png) and report.html");
  return [a] { return run_hertz_fit(*a); };
}

}  // namespace erythro::cli
