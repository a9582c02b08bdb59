#include "erythro/scenario/indent.hpp"

#include <chrono>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "erythro/analysis/cross_section.hpp"
#include "erythro/analysis/particle_measure.hpp"
#include "erythro/contact/contact_stiffness.hpp"
#include "erythro/contact/enclosure.hpp"
#include "erythro/contact/probe_contact.hpp"
#include "erythro/contact/substrate_contact.hpp"
#include "erythro/core/error.hpp"
#include "erythro/core/units.hpp"
#include "erythro/scenario/loading_engine.hpp"

namespace erythro {
namespace {

// Slip-out: the resultant force falls by more than this fraction below its running maximum.
constexpr double kSlipForceDrop = 0.02;
// Slip-out at a central indentation: |horizontal| above this fraction of the vertical force,
// with at least kSlipMinContact particles in contact (a sharp tip touching one or two particles
// of a fine ring has a lateral force of 10-25% from where it sits between them, not a slip).
constexpr double kSlipLateralRatio = 0.1;
constexpr int kSlipMinContact = 6;

using Vec = Eigen::VectorXd;

// Local radius of the section at the point nearest (px, pz): the circle through that section
// point and its two neighbours along the loop; signed > 0 where the loop turns left (convex for
// a counter-clockwise loop).
double section_radius(const std::vector<Eigen::Vector2d>& sec, double px, double pz) {
  if (sec.size() < 3) return std::numeric_limits<double>::infinity();
  std::size_t k = 0;
  double best = 1e300;
  for (std::size_t i = 0; i < sec.size(); ++i) {
    const double dd = (sec[i] - Eigen::Vector2d(px, pz)).squaredNorm();
    if (dd < best) {
      best = dd;
      k = i;
    }
  }
  const auto& a = sec[(k + sec.size() - 1) % sec.size()];
  const auto& b = sec[k];
  const auto& c = sec[(k + 1) % sec.size()];
  const double r = circumradius(a.x(), a.y(), b.x(), b.y(), c.x(), c.y());
  const double turn = (b - a).x() * (c - b).y() - (b - a).y() * (c - b).x();
  return turn >= 0 ? r : -r;
}

std::vector<IndentFit> fit_curve(const IndentResult& r, const AdheredState& cell, const IndentOptions& o) {
  std::vector<double> depths, forces;
  for (int k = 0; k < r.fit_points_end; ++k) {
    depths.push_back(r.steps[static_cast<std::size_t>(k)].depth_um);
    forces.push_back(r.steps[static_cast<std::size_t>(k)].resultant_pN);
  }
  std::vector<IndentFit> fits;
  int positive = 0;
  for (double dd : depths) positive += dd > 0 ? 1 : 0;
  if (positive < 2) return fits;
  auto add = [&](const std::string& key, HertzModel model, HertzGeometry g, const char* rs, const char* hs) {
    try {
      fits.push_back({key, rs, hs, fit_hertz(model, g, depths, forces)});
    } catch (const InputError&) {
      // A geometry the model cannot take (e.g. no effective radius on a concave patch): no fit.
    }
  };
  HertzGeometry g;
  g.nu = 0.5;
  if (o.probe.shape != ProbeShape::Pyramid && o.probe.radius_um > 0) {
    const double rp = o.probe.radius_um;
    const double reff = r.effective_radius_um;
    for (const bool eff : {false, true}) {
      g.radius_um = eff ? reff : rp;
      if (!std::isfinite(g.radius_um)) continue;
      const std::string suffix = eff ? "_effective" : "";
      const char* rs = eff ? "effective" : "probe";
      g.height_um = cell.height_um;
      add("hertz" + suffix, HertzModel::Hertz, g, rs, "");
      add("dimitriadis" + suffix, HertzModel::DimitriadisThesis, g, rs, "cell");
      add("dimitriadis_bonded" + suffix, HertzModel::DimitriadisBonded, g, rs, "cell");
      g.height_um = r.contact_height_um;
      add("dimitriadis" + suffix + "_contact_height", HertzModel::DimitriadisThesis, g, rs, "contact");
    }
  }
  if (o.probe.shape != ProbeShape::Sphere) {
    g.half_angle_deg = o.probe.half_angle_deg;
    add("briscoe", HertzModel::Briscoe, g, "", "");
    if (o.probe.shape == ProbeShape::Pyramid) {
      add("bilodeau", HertzModel::Bilodeau, g, "", "");
      add("rico", HertzModel::Rico, g, "", "");
      add("rico_thesis", HertzModel::RicoThesis, g, "", "");
    }
  }
  return fits;
}

// Slip-out and tip-through: the first depth at which either shows; the fits use the depths before.
void detect_slip_and_tip_through(const Membrane& mem, const IndentOptions& o, IndentResult& r) {
  const double edge = mean_edge_length(mem);
  r.fit_points_end = static_cast<int>(r.steps.size());
  double fmax = 0, fmax_depth = 0;
  for (std::size_t k = 0; k < r.steps.size(); ++k) {
    const IndentStep& s = r.steps[k];
    if (s.tip_inside_um > kTipThroughFraction * edge && !r.tip_through_membrane) {
      r.tip_through_membrane = true;
      r.tip_through_depth_um = s.depth_um;
      r.fit_points_end = std::min(r.fit_points_end, static_cast<int>(k));
    }
    if (!r.slip_detected && fmax > 0 && s.resultant_pN < (1 - kSlipForceDrop) * fmax) {
      r.slip_detected = true;
      r.slip_depth_um = s.depth_um;
      r.slip_reason = fmt::format("the resultant force fell from {:.4g} nN at {:.4g} nm to {:.4g} nN at {:.4g} nm",
                                  units::to_nanonewton(fmax), fmax_depth * 1e3, units::to_nanonewton(s.resultant_pN),
                                  s.depth_um * 1e3);
    } else if (!r.slip_detected && std::abs(o.position_um) < 1e-9 && s.vertical_pN > 0 &&
               s.contact_particles >= kSlipMinContact &&
               std::hypot(s.force_x_pN, s.force_y_pN) > kSlipLateralRatio * s.vertical_pN) {
      r.slip_detected = true;
      r.slip_depth_um = s.depth_um;
      r.slip_reason = fmt::format("at a central indentation the horizontal force reached {:.0f}% of the vertical at {:.4g} nm "
                                  "(the contact became asymmetric)",
                                  100 * std::hypot(s.force_x_pN, s.force_y_pN) / s.vertical_pN, s.depth_um * 1e3);
    }
    if (r.slip_detected && r.fit_points_end > static_cast<int>(k)) r.fit_points_end = static_cast<int>(k);
    if (s.resultant_pN > fmax) {
      fmax = s.resultant_pN;
      fmax_depth = s.depth_um;
    }
  }
}

// The particle the probe's lower surface first touches as it comes down on the axis at
// o.position_um, and the tip's height then (tip0, um above the substrate).
int first_contact(const Membrane& mem, const IndentOptions& o, double& tip0) {
  const int d = mem.dim, v = d - 1;
  const Probe probe(d, o.probe);
  tip0 = -std::numeric_limits<double>::infinity();
  int first = -1;
  for (int i = 0; i < mem.num_particles(); ++i) {
    const double dx = mem.positions[d * i] - o.position_um;
    const double dy = d == 3 ? mem.positions[d * i + 1] : 0.0;
    const double h = mem.positions[d * i + v] - probe.lower_surface_height(dx, dy);
    if (h > tip0) {
      tip0 = h;
      first = i;
    }
  }
  if (first < 0) throw InputError("position", fmt::format("{} um", o.position_um), "a probe position above the cell");
  return first;
}

// The cell's surface under the probe: height and local radius in the x-z section, and the
// effective radius of the contact (Eq. 2.5).
void surface_under_probe(const AdheredState& cell, const IndentOptions& o, int first, IndentResult& r) {
  const auto& sec = cell.section;
  const auto chords = vertical_chords(sec, {o.position_um});
  const Membrane& mem = cell.membrane;
  r.contact_height_um = chords.front().hit ? chords.front().top : mem.positions[mem.dim * first + mem.dim - 1];
  r.surface_radius_um = section_radius(sec, o.position_um, r.contact_height_um);
  r.effective_radius_um = o.probe.shape == ProbeShape::Pyramid ? std::numeric_limits<double>::infinity()
                                                                : effective_radius(o.probe.radius_um, r.surface_radius_um);
}

}  // namespace

std::vector<double> default_indent_depths() {
  std::vector<double> d;
  for (int k = 0; k <= 20; ++k) d.push_back(0.01 * k);
  return d;
}

void IndentOptions::validate() const {
  probe.validate();
  if (!std::isfinite(position_um)) throw InputError("position", fmt::format("{} um", position_um), "a finite length");
  if (!(contact_factor >= 0) || !std::isfinite(contact_factor))
    throw InputError("contact factor", fmt::format("{}", contact_factor), "a factor > 0 (0 = default)");
  if (!(contact_stiffness >= 0) || !std::isfinite(contact_stiffness))
    throw InputError("contact stiffness", fmt::format("{} pN/um", contact_stiffness), "a stiffness > 0 (0 = default)");
  for (std::size_t i = 0; i < depths_um.size(); ++i) {
    if (!std::isfinite(depths_um[i]) || depths_um[i] < 0)
      throw InputError(fmt::format("depth {}", i + 1), fmt::format("{} nm", depths_um[i] * 1e3), "a finite depth >= 0");
    if (i > 0 && !(depths_um[i] > depths_um[i - 1]))
      throw InputError(fmt::format("depth {}", i + 1),
                       fmt::format("{} nm after {} nm", depths_um[i] * 1e3, depths_um[i - 1] * 1e3),
                       "strictly increasing depths");
  }
  minimizer_options.validate();
}

IndentResult run_indent(const AdheredState& cell, const ModelParameters& params, const IndentOptions& o) {
  o.validate();
  const auto t0 = std::chrono::steady_clock::now();
  const Membrane& mem = cell.membrane;
  const int d = mem.dim, v = d - 1, n = mem.num_particles();
  const std::vector<double> depths = o.depths_um.empty() ? default_indent_depths() : o.depths_um;

  // Probe footprint: where it first touches the cell.
  double tip0 = 0;
  const int first = first_contact(mem, o, tip0);
  if (tip0 - depths.back() < 0)
    throw InputError("depth", fmt::format("{} nm", depths.back() * 1e3),
                     fmt::format("a depth that keeps the probe tip above the substrate (first contact at {:.3f} um "
                                 "above it)", tip0));

  // The adhered particles stay fixed; the interactions among them are left out of the minimised
  // model and their constant energy is added back per term (LoadingEngine).
  LoadingEngine engine(mem, params, cell.adhered);
  IndentResult r;
  r.contact_stiffness = engine.contact_stiffness({o.contact_stiffness, o.contact_factor}, kDefaultContactFactor);
  engine.add(std::make_unique<SubstrateContact>(d, n, 0.0, cell.substrate_stiffness));
  ProbeContact& contact = engine.add(std::make_unique<ProbeContact>(d, n, o.probe, r.contact_stiffness));
  r.term_names = engine.term_names();
  r.term_symbols = engine.term_symbols();
  // Force test of the loading steps: relative to the bending term's characteristic force (k_b / l)
  // unless the caller set a scale. The largest characteristic force is the stiff 2D spring's
  // (k_l l ~ 5.6e6 pN for T4.1-2D); 1e-6 of it (5.6 pN) left the 2D contact force ~2% off.
  engine.set_minimizer(o.minimizer, o.minimizer_options);
  r.first_contact_tip_height_um = tip0;
  r.first_contact_particle = first;

  surface_under_probe(cell, o, first, r);

  // The load: the probe's tip at each depth below first contact. A state is admitted under it
  // with every free particle the probe overlaps moved onto its surface.
  Vec tip = Vec::Zero(d), pen(n), measure(n);
  LoadingEngine::Sweep sweep;
  sweep.values = depths;
  sweep.secant_predictor = o.secant_predictor;
  sweep.place = [&](std::size_t k) {
    tip.setZero();
    tip[0] = o.position_um;
    tip[v] = tip0 - depths[k];
    contact.probe().set_tip(tip);
  };
  sweep.admit = [&](Vec& y) {
    double gp[3];
    for (int i = 0; i < n; ++i) {
      if (cell.adhered[static_cast<std::size_t>(i)] != 0) continue;
      const double dp = contact.probe().penetration(y.data() + d * i, gp);
      if (dp > 0)
        for (int c = 0; c < d; ++c) y[d * i + c] -= dp * gp[c];
    }
  };
  sweep.measure = [&](std::size_t k, const Vec& x, const MinimizerSummary& summary) {
    IndentStep s;
    s.depth_um = depths[k];
    s.tip_height_um = tip[v];
    s.summary = summary;
    s.term_energy = engine.cell_term_energy(summary);
    const Vec f = contact.force_on_membrane({x.data(), static_cast<std::size_t>(x.size())});
    s.force_x_pN = f[0];
    s.force_y_pN = d == 3 ? f[1] : 0.0;
    s.vertical_pN = -f[v];
    s.horizontal_pN = f[0];
    s.resultant_pN = f.norm();
    contact.penetrations({x.data(), static_cast<std::size_t>(x.size())}, {pen.data(), static_cast<std::size_t>(n)});
    particle_measure(mem, x, measure);
    double sum = 0;
    for (int i = 0; i < n; ++i) {
      if (pen[i] <= 0) continue;
      ++s.contact_particles;
      sum += pen[i];
      s.max_penetration_um = std::max(s.max_penetration_um, pen[i]);
      (d == 3 ? s.contact_area_um2 : s.contact_length_um) += measure[i];
    }
    s.mean_penetration_um = s.contact_particles > 0 ? sum / s.contact_particles : 0.0;
    s.substrate_penetration_um = std::max(0.0, -x(Eigen::seqN(v, n, d)).minCoeff());
    Membrane now = mem;
    now.positions = x;
    s.tip_inside_um = depth_inside(now, tip.data());
    if (o.keep_shapes) s.positions = x;
    if (o.progress) o.progress({static_cast<int>(k) + 1, static_cast<int>(depths.size()), depths[k], s.vertical_pN, &s.summary});
    r.steps.push_back(std::move(s));
    return true;  // a slip is found over the whole curve below, not by stopping the sweep
  };
  Vec x = mem.positions;
  engine.run(sweep, x);
  r.evaluations = engine.evaluations();
  r.diverged = engine.diverged();
  // A force or tip height that is not finite is no result: the run diverged, whatever the
  // minimiser said.
  for (const IndentStep& s : r.steps)
    if (!std::isfinite(s.tip_height_um) || !std::isfinite(s.resultant_pN) || !std::isfinite(s.vertical_pN))
      r.diverged = true;
  r.converged = engine.all_converged() && !r.diverged;
  detect_slip_and_tip_through(mem, o, r);
  r.fits = fit_curve(r, cell, o);
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace erythro
