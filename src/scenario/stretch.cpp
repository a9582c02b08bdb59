#include "erythro/scenario/stretch.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>
#include <fmt/format.h>

#include "erythro/analysis/shape_metrics.hpp"
#include "erythro/contact/bead_attachment.hpp"
#include "erythro/contact/contact_stiffness.hpp"
#include "erythro/core/error.hpp"
#include "erythro/energy/build_energy_model.hpp"

namespace erythro {
namespace {

using Vec = Eigen::VectorXd;
using Clock = std::chrono::steady_clock;

constexpr int kBeadPlus = 0, kBeadMinus = 1;
// Minimisations of the rest-with-beads search before it gives up (in all, and before the load has
// changed sign), and the longest secant step (um).
constexpr int kMaxRefinements = 40;
constexpr int kMaxUnbracketed = 8;
constexpr double kMaxSecantJump_um = 1.0;

std::span<const double> view(const Vec& x) { return {x.data(), static_cast<std::size_t>(x.size())}; }

// Ring distance (along mesh edges) of every particle from `centre`, up to max_ring (-1 beyond).
std::vector<int> ring_distance(const SurfaceTopology& s, int centre, int max_ring) {
  std::vector<int> dist(static_cast<std::size_t>(s.num_vertices()), -1);
  std::vector<int> frontier{centre}, next;
  dist[static_cast<std::size_t>(centre)] = 0;
  for (int r = 1; r <= max_ring && !frontier.empty(); ++r) {
    next.clear();
    for (int v : frontier)
      for (int k = s.neighbor_offset()[static_cast<std::size_t>(v)]; k < s.neighbor_offset()[static_cast<std::size_t>(v) + 1]; ++k) {
        const int w = s.neighbor_index()[static_cast<std::size_t>(k)];
        if (dist[static_cast<std::size_t>(w)] >= 0) continue;
        dist[static_cast<std::size_t>(w)] = r;
        next.push_back(w);
      }
    std::swap(frontier, next);
  }
  return dist;
}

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
  rs.dist = ring_distance(s, centre, max_ring);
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

struct Extents {
  double axial = 0, transverse = 0, thickness = 0, width_max = 0, width_min = 0;
};
// Widths of the membrane across the pull: extents along x, y, z, and the largest and smallest
// extent of its projection on the y-z plane over directions 0.5 deg apart.
Extents extents(const Vec& x) {
  const Eigen::Index n = x.size() / 3;
  const auto xs = x(Eigen::seqN(0, n, 3)), ys = x(Eigen::seqN(1, n, 3)), zs = x(Eigen::seqN(2, n, 3));
  Extents e{xs.maxCoeff() - xs.minCoeff(), ys.maxCoeff() - ys.minCoeff(), zs.maxCoeff() - zs.minCoeff(), 0,
            std::numeric_limits<double>::infinity()};
  constexpr int kDirections = 360;
  for (int k = 0; k < kDirections; ++k) {
    const double a = M_PI * k / kDirections, c = std::cos(a), s = std::sin(a);
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (Eigen::Index i = 0; i < n; ++i) {
      const double t = c * ys[i] + s * zs[i];
      lo = std::min(lo, t);
      hi = std::max(hi, t);
    }
    e.width_max = std::max(e.width_max, hi - lo);
    e.width_min = std::min(e.width_min, hi - lo);
  }
  return e;
}

// Turns x (size 3N) about the x axis so that the membrane's widest direction across the pull lies
// along y (the major axis of the y-z second moments): an exact symmetry while the patches may slide
// over beads centred on the x axis, so the cell's plane is x-y again.
void align_about_pull(Vec& x) {
  const Eigen::Index n = x.size() / 3;
  const double count = static_cast<double>(n);
  double my = 0, mz = 0;
  for (Eigen::Index i = 0; i < n; ++i) my += x[3 * i + 1] / count, mz += x[3 * i + 2] / count;
  double syy = 0, szz = 0, syz = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double y = x[3 * i + 1] - my, z = x[3 * i + 2] - mz;
    syy += y * y, szz += z * z, syz += y * z;
  }
  const double a = 0.5 * std::atan2(2 * syz, syy - szz);  // angle of the major axis from y
  const double c = std::cos(a), s = std::sin(a);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double y = x[3 * i + 1], z = x[3 * i + 2];
    x[3 * i + 1] = c * y + s * z;
    x[3 * i + 2] = -s * y + c * z;
  }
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
  if (!(max_um > 0) || !std::isfinite(max_um)) throw InputError("stretch max", fmt::format("{} um", max_um), "a length > 0");
  if (!(step_um > 0) || !(step_um <= max_um))
    throw InputError("stretch step", fmt::format("{} um", step_um), fmt::format("a length in (0, stretch max = {} um]", max_um));
  std::vector<double> s;
  const long count = std::lround(max_um / step_um);
  for (long k = 0; k <= count; ++k) s.push_back(std::min(max_um, static_cast<double>(k) * step_um));
  if (s.back() < max_um - 1e-12) s.push_back(max_um);
  return s;
}

void StretchOptions::validate() const {
  if (!(bead_diameter_um > 0) || !std::isfinite(bead_diameter_um))
    throw InputError("bead diameter", fmt::format("{} um", bead_diameter_um), "a diameter > 0");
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
  if (!(rest_scan_step_um > 0) || !std::isfinite(rest_scan_step_um))
    throw InputError("rest scan step", fmt::format("{} um", rest_scan_step_um), "a length > 0");
  if (!(rest_load_tolerance_pN > 0) || !std::isfinite(rest_load_tolerance_pN))
    throw InputError("rest load tolerance", fmt::format("{} pN", rest_load_tolerance_pN), "a force > 0");
  if (rest_curve_points < 0) throw InputError("rest curve points", std::to_string(rest_curve_points), "a count >= 0");
  minimizer_options.validate();
}

StretchResult run_stretch(const Membrane& rest, const ModelParameters& params, const StretchOptions& o) {
  o.validate();
  require_stretch_dimension(rest.surface ? rest.dim : 2);
  const auto t0 = Clock::now();
  StretchResult r;
  const std::vector<double> stretches = o.stretches_um.empty() ? default_stretches() : o.stretches_um;

  // The stretch frame: the cell flat (principal frame), then turned about the small angle that
  // puts both contact centres (the particles furthest along +-x) on the x axis, origin midway.
  Membrane cell = to_principal_frame(rest, measure_shape(rest));
  const int n = cell.num_particles();
  {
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
    r.plus.centre = ip;
    r.minus.centre = im;
  }
  r.cell = cell;
  const Extents free = extents(cell.positions);
  r.free_axial_um = free.axial;
  r.free_transverse_um = free.transverse;
  r.free_thickness_um = free.thickness;

  // Contact patches: the same number of rings at both ends.
  const double edge = mean_edge_length(cell);
  const RingSet rings_p = grow_rings(cell, r.plus.centre, +1), rings_m = grow_rings(cell, r.minus.centre, -1);
  const int rings = choose_rings(rings_p, o, edge);
  if (rings > rings_m.near_rings)
    throw InputError("contact diameter", fmt::format("{} um", o.contact_diameter_min_um),
                     fmt::format("a patch the -x end can take too (at most {} rings there: {})", rings_m.near_rings, ring_list(rings_m)));
  r.plus = make_patch(rings_p, r.plus.centre, rings);
  r.minus = make_patch(rings_m, r.minus.centre, rings);
  r.bead_of.assign(static_cast<std::size_t>(n), -1);
  for (int i : r.plus.particles) r.bead_of[static_cast<std::size_t>(i)] = kBeadPlus;
  for (int i : r.minus.particles) r.bead_of[static_cast<std::size_t>(i)] = kBeadMinus;

  // The model: membrane terms + beads.
  const double rb = 0.5 * o.bead_diameter_um;
  r.bead_radius_um = rb;
  r.contact_stiffness = o.contact_stiffness > 0
                            ? o.contact_stiffness
                            : default_contact_stiffness(params, cell, o.contact_factor > 0 ? o.contact_factor : kDefaultStretchContactFactor);
  EnergyModel model = build_energy_model(cell, params);
  auto beads_owned = std::make_unique<BeadAttachment>(n, std::vector<double>{rb, rb}, r.bead_of, r.contact_stiffness);
  BeadAttachment* beads = beads_owned.get();
  model.add(std::move(beads_owned));
  for (std::size_t t = 0; t < model.num_terms(); ++t) {
    r.term_names.emplace_back(model.term(t).name());
    r.term_symbols.emplace_back(model.term(t).symbol());
  }
  // While the patches may slide over the beads, the cell can turn freely about the beads' axis:
  // that rotation is projected out of the gradient (it changes no energy, and nothing would stop
  // the minimisers wandering along it). Offset-mode attachment pins it, so it is dropped there.
  model.set_projected_rotation({0, 0, 0}, {1, 0, 0});
  MinimizerOptions mo = with_bending_force_scale(model, o.minimizer_options);
  if (!mo.newton_cache) mo.newton_cache = make_newton_cache();

  auto place = [&](double separation) {
    beads->set_centre(kBeadPlus, Eigen::Vector3d(0.5 * separation, 0, 0));
    beads->set_centre(kBeadMinus, Eigen::Vector3d(-0.5 * separation, 0, 0));
  };
  // A bead must not reach a particle of the cell's far half (beyond the mid-plane x = 0).
  auto check_far_side = [&](double separation, const Vec& x, const std::string& field, const std::string& value) {
    if (separation <= 2 * rb)
      throw InputError(field, value,
                       fmt::format("a bead separation above the bead diameter ({} um): at {:.4f} um the beads would "
                                   "overlap each other, through the cell's far side",
                                   o.bead_diameter_um, separation));
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector3d p = x.segment<3>(3 * i);
      for (const double sign : {+1.0, -1.0})
        if (sign * p.x() < 0 && (p - Eigen::Vector3d(sign * 0.5 * separation, 0, 0)).norm() < rb)
          throw InputError(field, value,
                           fmt::format("a bead separation that keeps each {} um bead out of the cell's far side: at "
                                       "{:.4f} um the {} bead reaches past the cell's mid-plane",
                                       o.bead_diameter_um, separation, sign > 0 ? "+x" : "-x"));
    }
  };
  // Axial load per bead (> 0: the beads pull outwards), from the forces the membrane exerts.
  auto loads = [&](const Vec& x, double& plus, double& minus, double& net) {
    const Eigen::Vector3d fp = beads->force_on_bead(view(x), kBeadPlus), fm = beads->force_on_bead(view(x), kBeadMinus);
    plus = -fp.x();
    minus = fm.x();
    net = (fp + fm).norm();
    return 0.5 * (plus + minus);
  };
  // Warm start for a new separation: the patches move with their beads, the rest of the cell by a
  // linear ramp in x between them; kept only when lower in energy than the unmoved state (both
  // with the beads at the new separation, where they are left).
  const double x_inner = 0.5 * (cell.positions[3 * r.plus.centre] - cell.positions[3 * r.minus.centre]);
  Vec trial(3 * n);
  auto predict = [&](Vec& x, double from, double to) {
    const double half = 0.5 * (to - from);
    place(to);
    trial = x;
    for (int i = 0; i < n; ++i) {
      const int b = r.bead_of[static_cast<std::size_t>(i)];
      trial[3 * i] += b == kBeadPlus ? half : b == kBeadMinus ? -half : half * std::clamp(x[3 * i] / x_inner, -1.0, 1.0);
    }
    const double e_plain = model.evaluate(view(x), {}), e_trial = model.evaluate(view(trial), {});
    if (std::isfinite(e_trial) && e_trial < e_plain) x = trial;
  };
  bool all_converged = true;
  auto account = [&](const MinimizerSummary& s) {
    r.evaluations += s.evaluations;
    if (!s.converged()) all_converged = false;
    if (s.termination == Termination::Diverged) r.diverged = true;
  };

  // ---- Rest with beads: the separation where the axial load vanishes (dE/dS = load). ----
  struct State {
    RestWithBeadsPoint point;
    Vec x;
    MinimizerSummary summary;
  };
  int rest_evals = 0;
  auto solve_at = [&](double separation, const Vec& start, double start_separation) {
    check_far_side(separation, start, "rest with beads",
                   fmt::format("bead separation {:.4f} um (the search for the unloaded state)", separation));
    State st;
    st.x = start;
    predict(st.x, start_separation, separation);
    st.summary = minimize_loading(o.minimizer, model, st.x, mo);
    align_about_pull(st.x);
    account(st.summary);
    double p, m, net;
    st.point.separation_um = separation;
    st.point.load_pN = loads(st.x, p, m, net);
    st.point.energy = st.summary.energy;
    const Extents e = extents(st.x);
    st.point.axial_um = e.axial;
    st.point.transverse_um = e.transverse;
    st.point.converged = st.summary.converged();
    r.rest_curve.push_back(st.point);
    ++rest_evals;
    if (o.progress) o.progress({"rest with beads", rest_evals, 0, separation, st.point.load_pN, &st.summary});
    return st;
  };
  const double s0 = 2 * x_inner + 2 * rb;  // beads touching the contact centres
  // Start with the patches on the bead surfaces (each patch particle moved radially onto its bead).
  Vec x0 = cell.positions;
  place(s0);
  for (int i = 0; i < n; ++i) {
    const int bi = r.bead_of[static_cast<std::size_t>(i)];
    if (bi < 0) continue;
    const Eigen::Vector3d c = beads->centre(bi), p = x0.segment<3>(3 * i);
    x0.segment<3>(3 * i) = c + rb * (p - c).normalized();
  }
  State a = solve_at(s0, x0, s0);
  const State first = a;
  const double dir = a.point.load_pN > 0 ? -1.0 : 1.0;  // stretched: bring the beads closer
  State b = solve_at(s0 + dir * o.rest_scan_step_um, a.x, s0);
  // Secant steps on L(S) (at most kMaxSecantJump per step), keeping the last two points; a
  // bracket, once found, is kept (Illinois) so the iteration cannot leave it.
  State best = std::abs(a.point.load_pN) < std::abs(b.point.load_pN) ? a : b;
  bool bracketed = (a.point.load_pN > 0) != (b.point.load_pN > 0);
  int side = 0, unbracketed = 0;
  std::string failure;
  for (int it = 0; !r.diverged && std::abs(best.point.load_pN) > o.rest_load_tolerance_pN; ++it) {
    if (it >= kMaxRefinements || (!bracketed && ++unbracketed > kMaxUnbracketed)) {
      failure = fmt::format("no unloaded separation found in {} minimisations: the load did not {} (best {:.4g} pN at {:.4f} um)",
                            rest_evals, bracketed ? "fall below the tolerance" : "change sign", best.point.load_pN,
                            best.point.separation_um);
      break;
    }
    const double sa = a.point.separation_um, sb = b.point.separation_um;
    double la = a.point.load_pN, lb = b.point.load_pN;
    if (bracketed && side == -1) la *= 0.5;
    if (bracketed && side == +1) lb *= 0.5;
    double sc = lb != la ? sb - lb * (sb - sa) / (lb - la) : sb + dir * o.rest_scan_step_um;
    if (!bracketed) sc = std::clamp(sc, sb - kMaxSecantJump_um, sb + kMaxSecantJump_um);
    if (bracketed && std::abs(sb - sa) < 1e-7) {  // the load jumps across zero: no state carries none
      failure = fmt::format("no unloaded separation found: the load jumps from {:.4g} to {:.4g} pN at {:.6f} um",
                            a.point.load_pN, b.point.load_pN, sb);
      break;
    }
    const State& near = std::abs(sc - sa) < std::abs(sc - sb) ? a : b;
    State c;
    try {
      c = solve_at(sc, near.x, near.point.separation_um);
    } catch (const InputError&) {  // the next separation would put a bead through the cell
      failure = fmt::format("no unloaded separation found: the load stayed {} (best {:.4g} pN at {:.4f} um) until the "
                            "next separation, {:.4f} um, would put a bead through the cell",
                            best.point.load_pN > 0 ? "positive (the cell pulls the beads in)" : "negative", best.point.load_pN,
                            best.point.separation_um, sc);
      break;
    }
    if (bracketed) {
      if ((c.point.load_pN > 0) == (b.point.load_pN > 0)) {
        b = std::move(c);
        side = -1;  // a retained: halve its weight next time
      } else {
        a = std::move(c);
        side = +1;
      }
    } else {
      bracketed = (c.point.load_pN > 0) != (b.point.load_pN > 0);
      a = std::move(b);
      b = std::move(c);
    }
    const State& cand = std::abs(a.point.load_pN) < std::abs(b.point.load_pN) ? a : b;
    if (std::abs(cand.point.load_pN) < std::abs(best.point.load_pN)) best = cand;
  }
  // Without an unloaded state (the cell pulls the beads in at every separation tried, seen for
  // T6.1 with k_B x 3 or k_L x 0.1-0.3: the load falls to a positive minimum of ~1-3 pN), the
  // stretch starts where the beads touch the free cell; reported, and the run counts as not converged.
  if (!failure.empty()) {
    r.rest_found = false;
    best = bracketed ? best : first;
  }
  r.rest = best.point;
  r.rest_separation_um = best.point.separation_um;
  r.rest_summary = best.summary;
  r.rest_positions = best.x;
  // A few separations either side of the minimum, for the energy curve (thesis Fig. 6.3).
  const int search_evals = rest_evals;
  for (const double side_dir : {-1.0, 1.0}) {
    Vec x = best.x;
    double from = r.rest_separation_um;
    for (int k = 1; k <= o.rest_curve_points && r.rest_found && !r.diverged; ++k) {
      const double sk = r.rest_separation_um + side_dir * k * o.rest_scan_step_um;
      State c = solve_at(sk, x, from);
      x = c.x;
      from = sk;
    }
  }
  std::sort(r.rest_curve.begin(), r.rest_curve.end(),
            [](const RestWithBeadsPoint& p, const RestWithBeadsPoint& q) { return p.separation_um < q.separation_um; });
  r.rest_method = fmt::format(
      "root of the axial load per bead L(S) = dE/dS, i.e. the minimum of the stored energy against bead separation S "
      "(thesis Fig. 6.3); patches held on the bead surfaces (distance to the surface, Eq. 4.2); from the beads "
      "touching the free cell (S = {:.4f} um) and one step of {} um, secant steps on L (bracketed: Illinois) to "
      "|L| <= {} pN; {} minimisations ({} of them for the curve either side of the minimum)",
      s0, o.rest_scan_step_um, o.rest_load_tolerance_pN, rest_evals, rest_evals - search_evals);
  if (!r.rest_found)
    r.rest_method += fmt::format("; {}: the stretch starts from {} (load {:.4g} pN)", failure,
                                 bracketed ? "the separation of least load" : "the beads touching the free cell",
                                 best.point.load_pN);
  r.rest_wall_s = std::chrono::duration<double>(Clock::now() - t0).count();

  // ---- Stretch: patches keep their shape relative to the beads (offsets). ----
  const auto t1 = Clock::now();
  place(r.rest_separation_um);
  beads->attach_at_offsets(view(r.rest_positions));
  model.clear_projected_rotation();
  check_far_side(r.rest_separation_um + stretches.front(), r.rest_positions, "stretch 1",
                 fmt::format("{} um", stretches.front()));
  Vec x = r.rest_positions, x_prev = x, pen(n);
  double prev_sep = r.rest_separation_um, prev_step = 0;
  for (std::size_t k = 0; k < stretches.size() && !r.diverged; ++k) {
    const double sep = r.rest_separation_um + stretches[k];
    // Predictor: the secant through the last two shapes when that is lower in energy, else the ramp.
    Vec start = x;
    predict(start, prev_sep, sep);
    if (k >= 2 && prev_step > 0) {
      trial = x + (x - x_prev) * ((sep - prev_sep) / prev_step);
      if (model.evaluate(view(trial), {}) < model.evaluate(view(start), {})) start = trial;
    }
    x_prev = x;
    x = start;
    StretchStep s;
    s.stretch_um = stretches[k];
    s.separation_um = sep;
    s.summary = minimize_loading(o.minimizer, model, x, mo);
    account(s.summary);
    s.force_pN = loads(x, s.force_plus_pN, s.force_minus_pN, s.net_force_pN);
    const Extents e = extents(x);
    s.axial_um = e.axial;
    s.transverse_um = e.transverse;
    s.thickness_um = e.thickness;
    s.width_max_um = e.width_max;
    s.width_min_um = e.width_min;
    s.term_energy = s.summary.term_energy;
    beads->attachment_offsets(view(x), {pen.data(), static_cast<std::size_t>(n)});
    double sum = 0;
    int count = 0;
    for (int i = 0; i < n; ++i) {
      if (r.bead_of[static_cast<std::size_t>(i)] < 0) continue;
      s.max_offset_um = std::max(s.max_offset_um, pen[i]);
      sum += pen[i];
      ++count;
    }
    s.mean_offset_um = count ? sum / count : 0.0;
    s.max_bead_penetration_um = beads->max_penetration(view(x));
    if (o.keep_shapes) s.positions = x;
    if (o.progress) o.progress({"stretch", static_cast<int>(k) + 1, static_cast<int>(stretches.size()), sep, s.force_pN, &s.summary});
    r.steps.push_back(std::move(s));
    prev_step = sep - prev_sep;
    prev_sep = sep;
  }
  r.converged = all_converged && r.rest_found && !r.diverged;
  r.stretch_wall_s = std::chrono::duration<double>(Clock::now() - t1).count();
  return r;
}

}  // namespace erythro
