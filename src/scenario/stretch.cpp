#include "erythro/scenario/stretch.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>
#include <fmt/format.h>

#include "erythro/analysis/axis_extents.hpp"
#include "erythro/analysis/shape_metrics.hpp"
#include "erythro/contact/bead_attachment.hpp"
#include "erythro/contact/contact_stiffness.hpp"
#include "erythro/core/error.hpp"
#include "erythro/core/limits.hpp"
#include "erythro/mesh/hop_distance.hpp"
#include "erythro/scenario/loading_engine.hpp"

namespace erythro {
namespace {

using Vec = Eigen::VectorXd;
using Clock = std::chrono::steady_clock;

constexpr int kBeadPlus = 0, kBeadMinus = 1;

std::span<const double> view(const Vec& x) { return {x.data(), static_cast<std::size_t>(x.size())}; }

// Rings around one contact centre, as far as they stay in the cell's near half (sign * x > 0).
struct RingSet {
  std::vector<int> dist;            // ring distance per particle (-1 beyond the last ring)
  std::vector<double> mean_d, min_d, max_d;  // per ring k >= 1 (index k - 1): contact diameters
  int near_rings = 0;               // rings 1..near_rings lie wholly in the near half
};

RingSet grow_rings(const Membrane& m, int centre, double sign) {
  const SurfaceTopology& s = *m.surface;
  RingSet rs;
  const int max_ring = s.num_vertices();
  rs.dist = hop_distances(s, centre, max_ring);
  const Eigen::Vector3d c = m.positions.segment<3>(3 * centre);
  for (int r = 1;; ++r) {
    double sum = 0, lo = std::numeric_limits<double>::infinity(), hi = 0;
    int count = 0;
    bool near = true;
    for (int i = 0; i < m.num_particles(); ++i) {
      if (rs.dist[static_cast<std::size_t>(i)] != r) continue;
      const Eigen::Vector3d p = m.positions.segment<3>(3 * i);
      if (!(sign * p.x() > 0)) near = false;
      const double dd = 2 * std::hypot(p.y() - c.y(), p.z() - c.z());
      sum += dd;
      lo = std::min(lo, dd);
      hi = std::max(hi, dd);
      ++count;
    }
    if (count == 0 || !near) break;
    rs.mean_d.push_back(sum / count);
    rs.min_d.push_back(lo);
    rs.max_d.push_back(hi);
    rs.near_rings = r;
  }
  return rs;
}

BeadPatch make_patch(const RingSet& rs, int centre, int rings) {
  BeadPatch p;
  p.centre = centre;
  p.rings = rings;
  p.particles.push_back(centre);
  for (std::size_t i = 0; i < rs.dist.size(); ++i)
    if (rs.dist[i] >= 1 && rs.dist[i] <= rings) p.particles.push_back(static_cast<int>(i));
  p.contact_diameter_um = rs.mean_d[static_cast<std::size_t>(rings - 1)];
  p.contact_diameter_min_um = rs.min_d[static_cast<std::size_t>(rings - 1)];
  p.contact_diameter_max_um = rs.max_d[static_cast<std::size_t>(rings - 1)];
  p.ring_diameters_um = rs.mean_d;
  return p;
}

std::string ring_list(const RingSet& rs) {
  std::string out;
  for (std::size_t k = 0; k < rs.mean_d.size() && k < 8; ++k)
    out += fmt::format("{}{} ring{}: {:.3f} um", k ? ", " : "", k + 1, k ? "s" : "", rs.mean_d[k]);
  return out;
}

// Number of rings for the requested contact diameter (see StretchOptions).
int choose_rings(const RingSet& rs, const StretchOptions& o, double edge) {
  const double lo = o.contact_diameter_min_um, hi = o.contact_diameter_max_um;
  const std::string value = lo == hi ? fmt::format("{} um", lo) : fmt::format("{}-{} um", lo, hi);
  if (lo < edge)
    throw InputError("contact diameter", value,
                     fmt::format("at least one edge of the mesh ({:.3f} um): a patch is a centre particle and at least "
                                 "its first ring of neighbours",
                                 edge));
  if (rs.near_rings == 0 || lo > rs.mean_d.back())
    throw InputError("contact diameter", value,
                     fmt::format("at most {:.3f} um on this cell: a larger patch reaches the cell's far half (rings: {})",
                                 rs.near_rings ? rs.mean_d.back() : 0.0, ring_list(rs)));
  int k = 1;
  while (rs.mean_d[static_cast<std::size_t>(k - 1)] < lo) ++k;
  if (lo == hi) {
    if (k > 1 && std::abs(rs.mean_d[static_cast<std::size_t>(k - 2)] - lo) <= std::abs(rs.mean_d[static_cast<std::size_t>(k - 1)] - lo))
      --k;
    return k;
  }
  if (rs.mean_d[static_cast<std::size_t>(k - 1)] > hi)
    throw InputError("contact diameter", value,
                     fmt::format("a range that a whole number of rings of neighbours can meet on this mesh ({})", ring_list(rs)));
  return k;
}

// The stretch frame: the cell flat (principal frame), then turned about the small angle that
// puts both contact centres (the particles furthest along +-x, returned) on the x axis, origin
// midway between them.
Membrane to_stretch_frame(const Membrane& rest, int& plus_centre, int& minus_centre) {
  Membrane cell = to_principal_frame(rest, measure_shape(rest));
  const int n = cell.num_particles();
  int ip = 0, im = 0;
  for (int i = 0; i < n; ++i) {
    if (cell.positions[3 * i] > cell.positions[3 * ip]) ip = i;
    if (cell.positions[3 * i] < cell.positions[3 * im]) im = i;
  }
  const Eigen::Vector3d pp = cell.positions.segment<3>(3 * ip), pm = cell.positions.segment<3>(3 * im);
  const Eigen::Matrix3d rot = Eigen::Quaterniond::FromTwoVectors(pp - pm, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Eigen::Vector3d mid = 0.5 * (pp + pm);
  for (int i = 0; i < n; ++i) {
    cell.positions.segment<3>(3 * i) = rot * (cell.positions.segment<3>(3 * i) - mid);
    cell.reference.segment<3>(3 * i) = rot * cell.reference.segment<3>(3 * i);
  }
  plus_centre = ip;
  minus_centre = im;
  return cell;
}

// Contact patches around r.plus.centre and r.minus.centre: the same number of rings at both ends;
// fills r.plus, r.minus and r.bead_of.
void make_patches(const Membrane& m, const StretchOptions& o, StretchResult& r) {
  const int n = m.num_particles();
  const double edge = mean_edge_length(m);
  const RingSet rings_p = grow_rings(m, r.plus.centre, +1), rings_m = grow_rings(m, r.minus.centre, -1);
  const int rings = choose_rings(rings_p, o, edge);
  if (rings > rings_m.near_rings)
    throw InputError("contact diameter", fmt::format("{} um", o.contact_diameter_min_um),
                     fmt::format("a patch the -x end can take too (at most {} rings there: {})", rings_m.near_rings, ring_list(rings_m)));
  r.plus = make_patch(rings_p, r.plus.centre, rings);
  r.minus = make_patch(rings_m, r.minus.centre, rings);
  r.bead_of.assign(static_cast<std::size_t>(n), -1);
  for (int i : r.plus.particles) r.bead_of[static_cast<std::size_t>(i)] = kBeadPlus;
  for (int i : r.minus.particles) r.bead_of[static_cast<std::size_t>(i)] = kBeadMinus;
}

// The two beads of a stretch on the cell (the stretch frame, beads centred on the x axis).
struct Beads {
  LoadingEngine& engine;
  BeadAttachment& term;
  const std::vector<int>& bead_of;  // per particle: kBeadPlus, kBeadMinus or -1
  double radius_um, diameter_um;
  double x_inner;                   // half the distance between the contact centres, um
  Vec trial;                        // size 3N, scratch

  void place(double separation) {
    term.set_centre(kBeadPlus, Eigen::Vector3d(0.5 * separation, 0, 0));
    term.set_centre(kBeadMinus, Eigen::Vector3d(-0.5 * separation, 0, 0));
  }
  // A bead must not reach a particle of the cell's far half (beyond the mid-plane x = 0).
  void check_far_side(double separation, const Vec& x, const std::string& field, const std::string& value) const {
    if (separation <= 2 * radius_um)
      throw InputError(field, value,
                       fmt::format("a bead separation above the bead diameter ({} um): at {:.4f} um the beads would "
                                   "overlap each other, through the cell's far side",
                                   diameter_um, separation));
    for (Eigen::Index i = 0; i < x.size() / 3; ++i) {
      const Eigen::Vector3d p = x.segment<3>(3 * i);
      for (const double sign : {+1.0, -1.0})
        if (sign * p.x() < 0 && (p - Eigen::Vector3d(sign * 0.5 * separation, 0, 0)).norm() < radius_um)
          throw InputError(field, value,
                           fmt::format("a bead separation that keeps each {} um bead out of the cell's far side: at "
                                       "{:.4f} um the {} bead reaches past the cell's mid-plane",
                                       diameter_um, separation, sign > 0 ? "+x" : "-x"));
    }
  }
  // Axial load per bead (> 0: the beads pull outwards), from the forces the membrane exerts.
  double loads(const Vec& x, double& plus, double& minus, double& net) const {
    const Eigen::Vector3d fp = term.force_on_bead(view(x), kBeadPlus), fm = term.force_on_bead(view(x), kBeadMinus);
    plus = -fp.x();
    minus = fm.x();
    net = (fp + fm).norm();
    return 0.5 * (plus + minus);
  }
  // Warm start for a new separation (the beads placed there): the patches move with their
  // beads, the rest of the cell by a linear ramp in x between them; kept only when lower in
  // energy than the unmoved state.
  void ramp(double from, double to, Vec& x) {
    const double half = 0.5 * (to - from);
    trial = x;
    for (Eigen::Index i = 0; i < x.size() / 3; ++i) {
      const int b = bead_of[static_cast<std::size_t>(i)];
      trial[3 * i] += b == kBeadPlus ? half : b == kBeadMinus ? -half : half * std::clamp(x[3 * i] / x_inner, -1.0, 1.0);
    }
    const double e_plain = engine.energy(x), e_trial = engine.energy(trial);
    if (std::isfinite(e_trial) && e_trial < e_plain) x = trial;
  }
};

// The rest with beads: the separation where the axial load vanishes (dE/dS = load); fills r's
// rest fields.
void find_rest(Beads& bd, const Membrane& cell, const StretchOptions& o, StretchResult& r) {
  const int n = cell.num_particles();
  const double rb = bd.radius_um;
  int rest_evals = 0;
  const BeadRestSolver solve_at = [&](double separation, const BeadRestState& from) {
    bd.check_far_side(separation, from.x, "rest with beads",
                   fmt::format("bead separation {:.4f} um (the search for the unloaded state)", separation));
    BeadRestState st;
    st.x = from.x;
    bd.place(separation);
    bd.ramp(from.point.separation_um, separation, st.x);
    st.summary = bd.engine.minimize(st.x);
    align_major_axis_with_y(st.x);  // the cell's plane x-y again (an exact symmetry here)
    double p, m, net;
    st.point.separation_um = separation;
    st.point.load_pN = bd.loads(st.x, p, m, net);
    st.point.energy = st.summary.energy;
    const AxisExtents e = axis_extents(st.x);
    st.point.axial_um = e.x;
    st.point.transverse_um = e.y;
    st.point.converged = st.summary.converged();
    ++rest_evals;
    if (o.progress) o.progress({"rest with beads", rest_evals, 0, separation, st.point.load_pN, &st.summary});
    return st;
  };
  // Start with the beads touching the contact centres and the patches on the bead surfaces
  // (each patch particle moved radially onto its bead).
  BeadRestState start;
  start.point.separation_um = 2 * bd.x_inner + 2 * rb;
  start.x = cell.positions;
  bd.place(start.point.separation_um);
  for (int i = 0; i < n; ++i) {
    const int bi = r.bead_of[static_cast<std::size_t>(i)];
    if (bi < 0) continue;
    const Eigen::Vector3d c = bd.term.centre(bi), p = start.x.segment<3>(3 * i);
    start.x.segment<3>(3 * i) = c + rb * (p - c).normalized();
  }
  const RestSearchResult rest = find_rest_with_beads(start, solve_at, o.rest);
  // Without an unloaded state (the cell pulls the beads in at every separation tried, seen for
  // T6.1 with k_B x 3 or k_L x 0.1-0.3: the load falls to a positive minimum of ~1-3 pN), the
  // stretch starts where the beads touch the free cell, or at the separation of least load once
  // the load has changed sign; reported, and the run counts as not converged.
  r.rest_found = rest.found;
  r.rest = rest.best.point;
  r.rest_separation_um = rest.best.point.separation_um;
  r.rest_summary = rest.best.summary;
  r.rest_positions = rest.best.x;
  r.rest_curve = rest.curve;
  r.rest_method = fmt::format(
      "root of the axial load per bead L(S) = dE/dS, i.e. the minimum of the stored energy against bead separation S "
      "(thesis Fig. 6.3); patches held on the bead surfaces (distance to the surface, Eq. 4.2); from the beads "
      "touching the free cell (S = {:.4f} um) and one step of {} um, secant steps on L (bracketed: Illinois) to "
      "|L| <= {} pN; {} minimisations ({} of them for the curve either side of the minimum)",
      start.point.separation_um, o.rest.scan_step_um, o.rest.load_tolerance_pN, rest.minimisations,
      rest.curve_minimisations);
  if (!r.rest_found)
    r.rest_method += fmt::format("; {}: the stretch starts from {} (load {:.4g} pN)", rest.failure,
                                 rest.bracketed ? "the separation of least load" : "the beads touching the free cell",
                                 rest.best.point.load_pN);
}

// The stretch: the beads moved apart through the stretches from the rest with beads, the
// patches keeping their shape relative to the beads (offsets); fills r.steps.
void stretch_steps(Beads& bd, const StretchOptions& o, const std::vector<double>& stretches, StretchResult& r) {
  const int n = static_cast<int>(r.bead_of.size());
  bd.place(r.rest_separation_um);
  bd.term.attach_at_offsets(view(r.rest_positions));
  bd.engine.model().clear_projected_rotation();
  bd.check_far_side(r.rest_separation_um + stretches.front(), r.rest_positions, "stretch 1",
                 fmt::format("{} um", stretches.front()));
  Vec pen(n);
  LoadingEngine::Sweep sweep;
  sweep.start_value = r.rest_separation_um;
  for (const double s : stretches) sweep.values.push_back(r.rest_separation_um + s);
  sweep.place = [&](std::size_t k) { bd.place(sweep.values[k]); };
  sweep.predict = [&](double from, double to, Vec& x) { bd.ramp(from, to, x); };
  sweep.measure = [&](std::size_t k, const Vec& x, const MinimizerSummary& summary) {
    StretchStep s;
    s.stretch_um = stretches[k];
    s.separation_um = sweep.values[k];
    s.summary = summary;
    s.force_pN = bd.loads(x, s.force_plus_pN, s.force_minus_pN, s.net_force_pN);
    const AxisExtents e = axis_extents(x);
    s.axial_um = e.x;
    s.transverse_um = e.y;
    s.thickness_um = e.z;
    s.width_max_um = e.width_max;
    s.width_min_um = e.width_min;
    s.term_energy = bd.engine.cell_term_energy(summary);
    bd.term.attachment_offsets(view(x), {pen.data(), static_cast<std::size_t>(n)});
    double sum = 0;
    int count = 0;
    for (int i = 0; i < n; ++i) {
      if (r.bead_of[static_cast<std::size_t>(i)] < 0) continue;
      s.max_offset_um = std::max(s.max_offset_um, pen[i]);
      sum += pen[i];
      ++count;
    }
    s.mean_offset_um = count ? sum / count : 0.0;
    s.max_bead_penetration_um = bd.term.max_penetration(view(x));
    if (o.keep_shapes) s.positions = x;
    if (o.progress) o.progress({"stretch", static_cast<int>(k) + 1, static_cast<int>(stretches.size()), s.separation_um, s.force_pN, &s.summary});
    r.steps.push_back(std::move(s));
    return true;
  };
  Vec x = r.rest_positions;
  bd.engine.run(sweep, x);
}

}  // namespace

double dao_axial_diameter(double f) { return 0.016 * f + 7.6165; }
double dao_transverse_diameter(double f) { return -0.0059 * f + 6.7801; }
double dao_force_at_axial(double axial_um) { return (axial_um - 7.6165) / 0.016; }

void require_stretch_dimension(int dim) {
  if (dim != 3)
    throw InputError("dimension", std::to_string(dim),
                     "3 (stretching is 3D only: a 2D ring cannot contract across the pull, thesis Sec. 6.2.2)");
}

MinimizerOptions stretch_minimizer_defaults() {
  MinimizerOptions o = loading_minimizer_defaults(3);
  o.max_displacement_um = 0.5;
  return o;
}

std::vector<double> default_stretches(double max_um, double step_um) {
  return evenly_spaced_steps(max_um, step_um, "stretch max", "stretch step");
}

void StretchOptions::validate() const {
  if (!(bead_diameter_um > 0) || !std::isfinite(bead_diameter_um) || bead_diameter_um > limits::kMaxProbeLengthUm)
    throw InputError("bead diameter", fmt::format("{} um", bead_diameter_um),
                     fmt::format("a diameter in (0, {}] um", limits::kMaxProbeLengthUm));
  if (!(contact_diameter_min_um > 0) || !std::isfinite(contact_diameter_min_um))
    throw InputError("contact diameter", fmt::format("{} um", contact_diameter_min_um), "a diameter > 0");
  if (!(contact_diameter_max_um >= contact_diameter_min_um) || !std::isfinite(contact_diameter_max_um))
    throw InputError("contact diameter", fmt::format("{}-{} um", contact_diameter_min_um, contact_diameter_max_um),
                     "a range min <= max (or one diameter)");
  for (std::size_t i = 0; i < stretches_um.size(); ++i) {
    if (!std::isfinite(stretches_um[i]))
      throw InputError(fmt::format("stretch {}", i + 1), fmt::format("{} um", stretches_um[i]), "a finite length");
    if (i > 0 && !(stretches_um[i] > stretches_um[i - 1]))
      throw InputError(fmt::format("stretch {}", i + 1),
                       fmt::format("{} um after {} um", stretches_um[i], stretches_um[i - 1]),
                       "strictly increasing stretches (bead separations)");
  }
  if (!(contact_stiffness >= 0) || !std::isfinite(contact_stiffness))
    throw InputError("contact stiffness", fmt::format("{} pN/um", contact_stiffness), "a stiffness > 0 (0 = default)");
  if (!(contact_factor >= 0) || !std::isfinite(contact_factor))
    throw InputError("contact factor", fmt::format("{}", contact_factor), "a factor > 0 (0 = default)");
  rest.validate();
  minimizer_options.validate();
}

StretchResult run_stretch(const Membrane& rest, const ModelParameters& params, const StretchOptions& o) {
  o.validate();
  require_stretch_dimension(rest.surface ? rest.dim : 2);
  const auto t0 = Clock::now();
  StretchResult r;
  const std::vector<double> stretches = o.stretches_um.empty() ? default_stretches() : o.stretches_um;

  Membrane cell = to_stretch_frame(rest, r.plus.centre, r.minus.centre);
  const int n = cell.num_particles();
  r.cell = cell;
  const AxisExtents free = axis_extents(cell.positions);
  r.free_axial_um = free.x;
  r.free_transverse_um = free.y;
  r.free_thickness_um = free.z;

  make_patches(cell, o, r);

  // The model: membrane terms + beads.
  const double rb = 0.5 * o.bead_diameter_um;
  r.bead_radius_um = rb;
  LoadingEngine engine(cell, params);
  r.contact_stiffness = engine.contact_stiffness({o.contact_stiffness, o.contact_factor}, kDefaultStretchContactFactor);
  BeadAttachment& beads =
      engine.add(std::make_unique<BeadAttachment>(n, std::vector<double>{rb, rb}, r.bead_of, r.contact_stiffness));
  r.term_names = engine.term_names();
  r.term_symbols = engine.term_symbols();
  // While the patches may slide over the beads, the cell can turn freely about the beads' axis:
  // that rotation is projected out of the gradient (it changes no energy, and nothing would stop
  // the minimisers wandering along it). Offset-mode attachment pins it, so it is dropped there.
  engine.model().set_projected_rotation({0, 0, 0}, {1, 0, 0});
  engine.set_minimizer(o.minimizer, o.minimizer_options);

  Beads bd{engine, beads, r.bead_of, rb, o.bead_diameter_um,
           0.5 * (cell.positions[3 * r.plus.centre] - cell.positions[3 * r.minus.centre]), Vec(3 * n)};

  find_rest(bd, cell, o, r);
  r.rest_wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  const auto t1 = Clock::now();
  stretch_steps(bd, o, stretches, r);
  r.evaluations = engine.evaluations();
  r.diverged = engine.diverged();
  r.converged = engine.all_converged() && r.rest_found && !r.diverged;
  r.stretch_wall_s = std::chrono::duration<double>(Clock::now() - t1).count();
  return r;
}


}  // namespace erythro
