// erythro indent: rest -> adhere -> AFM indentation (thesis Ch. 4, 5).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <unistd.h>

#include <fmt/format.h>

#include "commands.hpp"
#include "console.hpp"
#include "loading_flags.hpp"
#include "rest_flags.hpp"
#include "erythro/config/quantity.hpp"
#include "erythro/config/scenario_registry.hpp"
#include "erythro/core/error.hpp"
#include "erythro/core/limits.hpp"
#include "erythro/core/units.hpp"
#include "erythro/contact/contact_stiffness.hpp"
#include "erythro/scenario/indent_outputs.hpp"
#include "erythro/scenario/loading.hpp"
#include "erythro/io/output_path.hpp"

namespace erythro::cli {
namespace {

struct IndentArgs {
  RestFlags rest;
  LoadingFlags loading;
  std::string out = "out/indent", probe = "sphere";
  std::string probe_diameter, tip_radius, half_angle, position = "0um", depth_max, depth_step;  // empty: 200nm, 10nm
  std::vector<std::string> depths;
  std::string contact_diameter, contact_length;
  std::optional<double> adhered_fraction;
  bool quiet = false, no_shapes = false;
};

std::vector<double> depth_list(const IndentArgs& a) {
  std::vector<double> d;
  if (!a.depths.empty()) {
    if (!a.depth_max.empty() || !a.depth_step.empty())
      throw InputError("--depths", "given with --depth-max/--depth-step", "either a list or a maximum and step");
    if (a.depths.size() > static_cast<std::size_t>(limits::kMaxLoadSteps))
      throw InputError("--depths", fmt::format("{} depths", a.depths.size()),
                       fmt::format("at most {} depths", limits::kMaxLoadSteps));
    for (const std::string& s : a.depths) d.push_back(parse_quantity(s, QuantityKind::Length, "--depths"));
    return d;  // checked (increasing, >= 0) by IndentOptions::validate
  }
  const std::string max_text = a.depth_max.empty() ? "200nm" : a.depth_max;
  const double max = parse_quantity(max_text, QuantityKind::Length, "--depth-max");
  const double step = parse_quantity(a.depth_step.empty() ? "10nm" : a.depth_step, QuantityKind::Length, "--depth-step");
  return evenly_spaced_steps(max, step, "--depth-max", "--depth-step");
}

int run_indent_command(const IndentArgs& a) {
  check_output_directory(a.out, "--out");
  RestSetup setup = rest_setup_from(a.rest);
  RestOptions& rest = setup.rest;
  rest.snapshot_every = 0;
  const int dim = rest.params.dim;

  AdhesionOptions adhesion;
  const int modes = !a.contact_diameter.empty() + !a.contact_length.empty() + a.adhered_fraction.has_value();
  if (modes > 1)
    throw InputError("--contact-diameter / --contact-length / --adhered-fraction", "more than one",
                     "at most one way of choosing the adhered particles");
  if (!a.contact_diameter.empty()) {
    adhesion.mode = AdhesionMode::ContactDiameter;
    adhesion.value = parse_quantity(a.contact_diameter, QuantityKind::Length, "--contact-diameter");
  } else if (!a.contact_length.empty()) {
    adhesion.mode = AdhesionMode::ContactLength;
    adhesion.value = parse_quantity(a.contact_length, QuantityKind::Length, "--contact-length");
  } else if (a.adhered_fraction) {
    adhesion.mode = AdhesionMode::Fraction;
    adhesion.value = *a.adhered_fraction;
  } else if (dim == 2) {
    adhesion.mode = AdhesionMode::ContactLength;  // thesis Sec. 4.2.2: 8.5 um of membrane
    adhesion.value = 8.5;
  } else {
    adhesion.mode = AdhesionMode::Fraction;       // thesis Sec. 4.2.2: 50% of the particles
    adhesion.value = 0.5;
  }

  IndentOptions io;
  io.probe.shape = parse_probe_shape(a.probe, "--probe");
  if (io.probe.shape == ProbeShape::Sphere) {
    if (!a.tip_radius.empty()) throw InputError("--tip-radius", a.tip_radius, "a cone setting; a sphere takes --probe-diameter");
    io.probe.radius_um = 0.5 * parse_quantity(a.probe_diameter.empty() ? "5um" : a.probe_diameter, QuantityKind::Length, "--probe-diameter");
  } else {
    if (!a.probe_diameter.empty()) throw InputError("--probe-diameter", a.probe_diameter, "a sphere setting; a cone takes --tip-radius, cone and pyramid --half-angle");
    if (io.probe.shape == ProbeShape::Cone)
      io.probe.radius_um = parse_quantity(a.tip_radius.empty() ? "10nm" : a.tip_radius, QuantityKind::Length, "--tip-radius");
    else if (!a.tip_radius.empty())
      throw InputError("--tip-radius", a.tip_radius, "a cone setting; the pyramid is sharp");
    io.probe.half_angle_deg = parse_quantity(a.half_angle.empty() ? "20deg" : a.half_angle, QuantityKind::Angle, "--half-angle");
  }
  io.position_um = parse_quantity(a.position, QuantityKind::Length, "--position");
  io.depths_um = depth_list(a);
  const LoadingSettings ls = loading_settings_from(a.loading, loading_minimizer_default(dim), loading_minimizer_defaults(dim));
  io.minimizer = adhesion.minimizer = ls.minimizer;
  io.minimizer_options = adhesion.minimizer_options = ls.options;
  io.keep_shapes = !a.no_shapes;
  io.contact_stiffness = ls.contact_stiffness;
  io.contact_factor = adhesion.contact_factor = ls.contact_factor;
  if (io.contact_stiffness > 0) adhesion.substrate_stiffness = io.contact_stiffness;
  io.validate();  // refuse bad settings before the (longer) rest and adhesion runs
  adhesion.validate(dim);

  const bool tty = progress_lines(a.quiet);
  say("erythro indent: preset %s, %dD, N=%d, %d refinement(s), %s, start %s; %s probe at %.3f um, %zu depths to %.0f nm\n",
               rest.preset.c_str(), dim, rest.params.n, rest.refine, coefficients_text(rest.params).c_str(), start_text(setup).c_str(), a.probe.c_str(), io.position_um,
               io.depths_um.size(), io.depths_um.back() * 1e3);
  const RestResult r = run_rest_branches(rest, setup.branches);
  print_rest_start("erythro indent", r);
  say("  rest: %s in %.2f s, N=%d, D %.3f um, %s %s\n", r.termination.c_str(), r.wall_s,
               r.membrane.num_particles(), r.metrics.diameter_um, r.metrics.branch.c_str(), r.metrics.concavity.c_str());
  const AdheredState cell = adhere(r.membrane, rest.params, adhesion);
  say("  adhered: %s in %.2f s, %d particles held; height %.3f um, contact diameter %.3f um, %s\n",
               to_string(cell.summary.termination).c_str(), cell.summary.wall_s, cell.num_adhered, cell.height_um,
               cell.contact_diameter_um, cell.upper_surface.c_str());
  if (tty) {
    io.progress = [](const IndentProgress& p) {
      say("\r  depth %6.1f nm (%d/%d): vertical force %8.4f nN, %s      ", p.depth_um * 1e3, p.step, p.steps,
                   units::to_nanonewton(p.vertical_force_pN), to_string(p.summary->termination).c_str());
      say_flush();
    };
  }
  const IndentResult res = run_indent(cell, rest.params, io);
  if (tty) say("\r%100s\r", "");
  const IndentRecord rec{rest.preset, rest.params, r, adhesion, cell, io, res};
  write_indent_outputs(rec, a.out);
  print_out(indent_summary_json(rec).c_str());
  const double f200 = res.steps.empty() ? 0 : res.steps.back().resultant_pN;
  say("erythro indent: %zu depths in %.2f s (%ld evaluations); force at %.0f nm %.4f nN (reference Eq. 4.1: %.4f nN)%s%s\n",
               res.steps.size(), res.wall_s, res.evaluations, io.depths_um.back() * 1e3, units::to_nanonewton(f200),
               units::to_nanonewton(reference_indentation_force(io.depths_um.back())),
               res.slip_detected ? "; SLIP detected" : "", res.tip_through_membrane ? "; TIP THROUGH MEMBRANE" : "");
  say("erythro indent: files in %s (report.html, summary.json, curve.csv, force_depth.svg/.png, adhered.vtp, shapes.pvd)\n", a.out.c_str());
  if (res.diverged || cell.summary.termination == Termination::Diverged) return kExitDiverged;
  if (!res.converged || !cell.summary.converged() || !r.converged) return kExitNotConverged;
  return kExitOk;
}

}  // namespace

Runner add_indent_command(CLI::App& app) {
  auto a = std::make_shared<IndentArgs>();
  CLI::App* sub = app.add_subcommand("indent", std::string(find_scenario("indent")->description));
  add_rest_flags(sub, a->rest, "rest shape: ");
  sub->add_option("--probe", a->probe, "sphere (default), cone (spherical tip) or pyramid (four-sided)");
  sub->add_option("--probe-diameter", a->probe_diameter, "sphere diameter (default 5um)");
  sub->add_option("--tip-radius", a->tip_radius, "cone tip radius (default 10nm)");
  sub->add_option("--half-angle", a->half_angle, "cone side / pyramid face angle from the axis (default 20deg)");
  sub->add_option("--position", a->position, "probe offset from the adhered cell's centre along x (default 0um)");
  sub->add_option("--depth-max", a->depth_max, "deepest indentation (default 200nm)");
  sub->add_option("--depth-step", a->depth_step, "depth step (default 10nm)");
  sub->add_option("--depths", a->depths, "explicit depth list instead, e.g. --depths 0nm 50nm 100nm")->expected(1, -1);
  sub->add_option("--contact-diameter", a->contact_diameter, "adhesion: lower-sheet particles within this diameter");
  sub->add_option("--adhered-fraction", a->adhered_fraction, "adhesion: this fraction of particles, lowest first (3D default 0.5)");
  sub->add_option("--contact-length", a->contact_length, "adhesion, 2D: this arc of the ring (2D default 8.5um)");
  add_loading_flags(sub, a->loading, "adhesion and loading steps", kDefaultContactFactor);
  sub->add_option("--out", a->out, "output directory")->capture_default_str();
  sub->add_flag("--no-shapes", a->no_shapes, "do not write a VTK shape per depth");
  sub->add_flag("--quiet", a->quiet, "no progress line");
  return [a] { return run_indent_command(*a); };
}

}  // namespace erythro::cli
