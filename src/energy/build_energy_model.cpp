#include "erythro/energy/build_energy_model.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "erythro/energy/interaction_coefficients.hpp"
#include "erythro/core/error.hpp"
#include "erythro/energy/area_difference_terms.hpp"
#include "erythro/energy/ring_terms.hpp"
#include "erythro/energy/surface_passes.hpp"
#include "erythro/morphology/spicule_regions.hpp"
#include "erythro/energy/surface_terms.hpp"

namespace erythro {
namespace {

std::vector<double> per_interaction(std::vector<double> out, const std::vector<double>& factor, const char* field) {
  const std::size_t count = out.size();
  if (factor.empty()) return out;
  if (factor.size() != count)
    throw InputError(field, std::to_string(factor.size()) + " entries", "one entry per interaction (" + std::to_string(count) + ")");
  for (std::size_t i = 0; i < count; ++i) out[i] *= factor[i];
  return out;
}

// Spontaneous angles: the caller's field, else the morphology's spicule regions, else uniform.
std::vector<double> angles(const Membrane& m, std::size_t count, const ModelParameters& p, const std::vector<double>& field) {
  const double uniform = p.alpha0_deg * M_PI / 180.0;
  if (field.empty()) {
    if (!p.morphology.spicules.active()) return std::vector<double>(count, uniform);
    return spicule_alpha0_field(m, build_spicule_regions(m, p.morphology.spicules), uniform);
  }
  if (p.morphology.spicules.active())
    throw InputError("alpha0 field", std::to_string(field.size()) + " entries", "none when the morphology has spicule regions (they set alpha0)");
  if (field.size() != count)
    throw InputError("alpha0 field", std::to_string(field.size()) + " entries",
                     "one entry per bending interaction (" + std::to_string(count) + ")");
  return field;
}

double mean(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size()); }

}  // namespace

InteractionFields without_frozen_interactions(const Membrane& m, const std::vector<unsigned char>& fixed) {
  const int n = m.num_particles();
  if (fixed.size() != static_cast<std::size_t>(n))
    throw Error("without_frozen_interactions: mask has " + std::to_string(fixed.size()) + " entries for " + std::to_string(n) + " particles");
  auto f = [&](int i) { return fixed[static_cast<std::size_t>(i)] != 0; };
  InteractionFields out;
  if (m.dim == 2) {
    out.stretch_factor.resize(static_cast<std::size_t>(n));
    out.bend_factor.resize(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
      const int j = (i + 1) % n, p = (i + n - 1) % n;
      out.stretch_factor[static_cast<std::size_t>(i)] = f(i) && f(j) ? 0.0 : 1.0;
      out.bend_factor[static_cast<std::size_t>(i)] = f(p) && f(i) && f(j) ? 0.0 : 1.0;
    }
    return out;
  }
  const auto& topo = *m.surface;
  for (int e = 0; e < topo.num_edges(); ++e) {
    const auto [a, b] = topo.edges()[static_cast<std::size_t>(e)];
    const Hinge& h = topo.hinges()[static_cast<std::size_t>(e)];
    out.stretch_factor.push_back(f(a) && f(b) ? 0.0 : 1.0);
    out.bend_factor.push_back(f(h.v0) && f(h.v1) && f(h.a) && f(h.b) ? 0.0 : 1.0);
  }
  for (const auto& t : topo.triangles()) out.area_factor.push_back(f(t[0]) && f(t[1]) && f(t[2]) ? 0.0 : 1.0);
  return out;
}

EnergyModel build_energy_model(const Membrane& membrane, const ModelParameters& params, const InteractionFields& fields) {
  if (params.family != ModelFamily::Cgpm) {
    if (!fields.alpha0_rad.empty())
      throw InputError("alpha0 field", std::to_string(fields.alpha0_rad.size()) + " entries", "none for model " + to_string(params.family));
    return build_field_energy_model(membrane, params);
  }
  params.morphology.validate(membrane.dim);
  const int n = membrane.num_particles();
  // The per-interaction coefficients of this mesh (a refined shape may come with the parameters
  // of the first, coarser stage: the k/N switch and the moduli follow this membrane's own count).
  const ReferenceGeometry geometry = reference_geometry(membrane);
  InteractionCoefficients coeff = interaction_coefficients(params, geometry);
  EnergyModel model(membrane.dim, n);
  if (membrane.dim == 2) {
    const std::vector<double>& l0 = geometry.link_length;
    const double lm = mean(l0);
    model.add(std::make_unique<RingStretch>(per_interaction(std::move(coeff.stretch), fields.stretch_factor, "stretch_factor"), l0));
    model.add(std::make_unique<RingBending>(per_interaction(std::move(coeff.bend), fields.bend_factor, "bend_factor"),
                                            angles(membrane, static_cast<std::size_t>(n), params, fields.alpha0_rad), lm));
    model.add(std::make_unique<RingArea>(coeff.global_area, coeff.reference_enclosed, lm));
    if (const LeafletSpec& lf = params.morphology.leaflet; lf.active()) {
      // App. C: sections of L_i (whole reference links) spread evenly along the ring.
      const int links = std::max(1, static_cast<int>(std::lround(lf.section_length_um / lm)));
      model.add(std::make_unique<RingLeafletDifference>(n, evenly_spaced_sections(n, lf.sections, links), lf.offset_um,
                                                        lf.stiffness, std::vector<double>(static_cast<std::size_t>(lf.sections), lf.target_um), lm));
    }
    model.set_interaction_graph(ring_interaction_graph(n));
    return model;
  }
  const auto& topo = membrane.surface;
  const auto ne = static_cast<std::size_t>(topo->num_edges());
  const std::vector<double>& l0 = geometry.link_length;
  const std::vector<double>& a0 = geometry.triangle_area;
  const double lm = mean(l0);
  auto stretch = std::make_unique<SurfaceStretch>(topo, per_interaction(std::move(coeff.stretch), fields.stretch_factor, "stretch_factor"), l0);
  auto area = std::make_unique<SurfaceLocalArea>(topo, per_interaction(std::move(coeff.area), fields.area_factor, "area_factor"), a0);
  auto bending = std::make_unique<SurfaceBending>(topo, per_interaction(std::move(coeff.bend), fields.bend_factor, "bend_factor"),
                                                  angles(membrane, ne, params, fields.alpha0_rad), lm);
  auto volume = std::make_unique<SurfaceVolume>(topo, coeff.volume, coeff.reference_enclosed, lm);
  // One pass over the edges for stretch and bending, one over the triangles for local area and
  // volume (surface_passes.hpp): the same energies, two loops instead of four.
  auto edge_pass = std::make_unique<SurfaceEdgePass>(*stretch, *bending);
  auto triangle_pass = std::make_unique<SurfaceTrianglePass>(*area, *volume);
  model.add(std::move(stretch));
  model.add(std::move(area));
  model.add(std::move(bending));
  model.add(std::move(volume));
  model.add_fused(std::move(edge_pass));
  model.add_fused(std::move(triangle_pass));
  if (const AreaDifferenceSpec& ade = params.morphology.area_difference; ade.active())
    model.add(std::make_unique<SurfaceAreaDifference>(topo, ade.stiffness, ade.reduced_target,
                                                      std::accumulate(a0.begin(), a0.end(), 0.0), lm));
  model.set_interaction_graph(surface_interaction_graph(n, *topo));
  return model;
}

std::vector<std::vector<int>> ring_interaction_graph(int n) {
  // Bending at i couples i-1, i, i+1: particles up to two links apart interact.
  std::vector<std::vector<int>> graph(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    auto& g = graph[static_cast<std::size_t>(i)];
    for (int k : {-2, -1, 1, 2}) g.push_back(((i + k) % n + n) % n);
    std::sort(g.begin(), g.end());
    g.erase(std::unique(g.begin(), g.end()), g.end());
    g.erase(std::remove(g.begin(), g.end(), i), g.end());
  }
  return graph;
}

std::vector<std::vector<int>> surface_interaction_graph(int n, const SurfaceTopology& topo) {
  // Stretch couples an edge's ends, local area a triangle's corners, bending a hinge's four vertices.
  std::vector<std::vector<int>> graph(static_cast<std::size_t>(n));
  for (const Hinge& h : topo.hinges()) {
    const int v[4] = {h.v0, h.v1, h.a, h.b};
    for (int p : v)
      for (int q : v)
        if (p != q) graph[static_cast<std::size_t>(p)].push_back(q);
  }
  for (auto& g : graph) {
    std::sort(g.begin(), g.end());
    g.erase(std::unique(g.begin(), g.end()), g.end());
  }
  return graph;
}
}  // namespace erythro
