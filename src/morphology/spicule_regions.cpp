#include "erythro/morphology/spicule_regions.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "erythro/core/error.hpp"
#include "erythro/mesh/hop_distance.hpp"

namespace erythro {
namespace {

double mean_reference_length(const Membrane& m) {
  const auto& r = m.reference;
  double sum = 0;
  int count = 0;
  if (m.dim == 2) {
    const int n = m.num_particles();
    for (int i = 0; i < n; ++i) {
      sum += (r.segment<2>(2 * ((i + 1) % n)) - r.segment<2>(2 * i)).norm();
      ++count;
    }
  } else {
    for (const auto& e : m.surface->edges()) {
      sum += (r.segment<3>(3 * e[1]) - r.segment<3>(3 * e[0])).norm();
      ++count;
    }
  }
  return sum / count;
}

}  // namespace

double spicule_alpha0_rad(int dim, double l0_um, double tip_radius_um) {
  const double r = std::abs(tip_radius_um);
  const double arg = dim == 2 ? l0_um / (2 * r) : std::sqrt(3.0) * l0_um / (4 * r);
  const double convex = 2 * std::acos(std::min(1.0, arg));
  return tip_radius_um < 0 ? 2 * M_PI - convex : convex;  // a concave region: the mirror angle
}

std::vector<Eigen::Vector3d> evenly_spread_directions(int count) {
  std::vector<Eigen::Vector3d> p(static_cast<std::size_t>(std::max(count, 0)));
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < count; ++i) {
    const double z = 1 - (2 * i + 1.0) / count;
    const double r = std::sqrt(std::max(0.0, 1 - z * z));
    p[static_cast<std::size_t>(i)] = {r * std::cos(golden * i), r * std::sin(golden * i), z};
  }
  if (count < 2 || count > 400) return p;
  // Relax as charges on the unit sphere: steepest descent along the tangential Coulomb force;
  // the largest move per iteration shrinks geometrically from a tenth of the spacing to 1e-4 of
  // it (stable for any count, and settles).
  std::vector<Eigen::Vector3d> f(p.size());
  const double spacing = std::sqrt(4 * M_PI / count);
  const int iterations = count <= 60 ? 3000 : 600;
  const double decay = std::pow(1e-3, 1.0 / iterations);
  double move = 0.1 * spacing;
  for (int it = 0; it < iterations; ++it, move *= decay) {
    double fmax = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      Eigen::Vector3d fi = Eigen::Vector3d::Zero();
      for (std::size_t j = 0; j < p.size(); ++j) {
        if (j == i) continue;
        const Eigen::Vector3d d = p[i] - p[j];
        const double r = d.norm();
        fi += d / (r * r * r);
      }
      fi -= fi.dot(p[i]) * p[i];
      f[i] = fi;
      fmax = std::max(fmax, fi.norm());
    }
    if (!(fmax > 0)) break;
    for (std::size_t i = 0; i < p.size(); ++i) p[i] = (p[i] + (move / fmax) * f[i]).normalized();
  }
  return p;
}

SpiculeRegions build_spicule_regions(const Membrane& m, const SpiculeSpec& spec) {
  SpiculeRegions out;
  if (!spec.active()) return out;
  const int n = m.num_particles();
  out.l0_mean_um = mean_reference_length(m);
  const double l0 = out.l0_mean_um;
  if (std::abs(spec.tip_radius_um) < 0.5 * l0)
    throw InputError("r_spic", fmt::format("{:g} um", spec.tip_radius_um),
                     fmt::format("a magnitude of at least half the mean {} of this mesh, {:.4g} um (Eq. 7.{}: a tip tighter than "
                                 "its edges cannot be resolved; refine the mesh)",
                                 m.dim == 2 ? "link" : "edge", 0.5 * l0, m.dim == 2 ? 5 : 7));
  out.alpha0_rad = spicule_alpha0_rad(m.dim, l0, spec.tip_radius_um);
  const int count = spec.count;

  if (m.dim == 2) {
    const double perimeter = l0 * n;
    const int per = std::max(1, static_cast<int>(std::lround(spec.perimeter_um / l0)));
    out.web_rings = per;
    if (2 * per >= n)
      throw InputError("L_spic", fmt::format("{:g} um", spec.perimeter_um),
                       fmt::format("a region shorter than half the ring ({:.4g} um of {:.4g} um here)", 0.5 * perimeter, perimeter));
    if (count * (per + 1) > n)
      throw InputError("N_spic", std::to_string(count),
                       fmt::format("at most {} spicules on this {}-particle ring: each region takes {} particles "
                                   "(L_spic {:g} um / l0 {:.4g} um) and regions must be separated by one",
                                   n / (per + 1), n, per, spec.perimeter_um, l0));
    for (int k = 0; k < count; ++k) {
      const int c = static_cast<int>(std::lround(static_cast<double>(k) * n / count)) % n;
      out.centres.push_back(c);
      std::vector<int> region;
      for (int j = 0; j < per; ++j) region.push_back(((c - (per - 1) / 2 + j) % n + n) % n);
      out.interactions.push_back(std::move(region));
    }
    return out;
  }

  const SurfaceTopology& topo = *m.surface;
  const int rings = spec.web_rings > 0
                        ? spec.web_rings
                        : std::max(1, static_cast<int>(std::lround(spec.perimeter_um / ((1 + std::sqrt(3.0) / 2) * l0))));
  out.web_rings = rings;
  const std::string size_field = spec.web_rings > 0 ? "N_web" : "L_spic";
  const std::string size_value = spec.web_rings > 0 ? std::to_string(spec.web_rings) : fmt::format("{:g} um", spec.perimeter_um);
  // Centres: vertices nearest to evenly spread directions about the reference centroid.
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (int i = 0; i < n; ++i) centroid += m.reference.segment<3>(3 * i) / n;
  std::vector<int> owner(static_cast<std::size_t>(topo.num_edges()), -1);
  for (const Eigen::Vector3d& dir : evenly_spread_directions(count)) {
    int best = 0;
    double best_dot = -2;
    for (int i = 0; i < n; ++i) {
      const double d = (m.reference.segment<3>(3 * i) - centroid).normalized().dot(dir);
      if (d > best_dot) {
        best_dot = d;
        best = i;
      }
    }
    const int region = static_cast<int>(out.centres.size());
    out.centres.push_back(best);
    const std::vector<int> dist = hop_distances(topo, best);
    std::vector<int> edges;
    for (int e = 0; e < topo.num_edges(); ++e) {
      const auto [a, b] = topo.edges()[static_cast<std::size_t>(e)];
      if (std::min(dist[static_cast<std::size_t>(a)], dist[static_cast<std::size_t>(b)]) < rings) edges.push_back(e);
    }
    if (2 * edges.size() >= static_cast<std::size_t>(topo.num_edges()))
      throw InputError(size_field, size_value,
                       fmt::format("a region smaller than half the surface: N_web = {} rings of edges reach {} of the "
                                   "mesh's {} edges (l0_avg {:.4g} um)",
                                   rings, edges.size(), topo.num_edges(), l0));
    // Regions may not share an edge (they may touch at a vertex).
    for (int e : edges) {
      const int other = owner[static_cast<std::size_t>(e)];
      if (other >= 0) {
        const double region_vertices = 1 + 3.0 * rings * (rings + 1);
        throw InputError("N_spic", std::to_string(count),
                         fmt::format("at most about {:.0f} spicule regions of N_web = {} rings fit on this {}-vertex "
                                     "mesh (regions {} and {} overlap); fewer or smaller spicules, or a finer mesh",
                                     n / region_vertices, rings, n, other, region));
      }
      owner[static_cast<std::size_t>(e)] = region;
    }
    out.interactions.push_back(std::move(edges));
  }
  return out;
}

std::vector<double> spicule_alpha0_field(const Membrane& m, const SpiculeRegions& regions, double alpha0_elsewhere_rad) {
  const std::size_t count = m.dim == 2 ? static_cast<std::size_t>(m.num_particles()) : static_cast<std::size_t>(m.surface->num_edges());
  std::vector<double> field(count, alpha0_elsewhere_rad);
  for (const auto& region : regions.interactions)
    for (int i : region) field[static_cast<std::size_t>(i)] = regions.alpha0_rad;
  return field;
}

}  // namespace erythro
