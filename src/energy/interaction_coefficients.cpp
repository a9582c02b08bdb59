#include "erythro/energy/interaction_coefficients.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <numeric>
#include <tuple>

#include <fmt/format.h>

#include "erythro/config/coefficient_table.hpp"
#include "erythro/core/error.hpp"
#include "erythro/core/units.hpp"
#include "erythro/energy/ring_terms.hpp"
#include "erythro/energy/surface_terms.hpp"
#include "erythro/mesh/generators.hpp"

namespace erythro {
namespace {

const double kSqrt3 = std::sqrt(3.0);
// The relations of analysis/physical_moduli (docs/studies/moduli.md): mu = sqrt(3)/4 k_L,
// K_L = sqrt(3)/2 k_L, kappa = sqrt(3)/8 k_B.
const double kShearPerSpring = kSqrt3 / 4.0;
const double kAreaPerSpring = kSqrt3 / 2.0;
const double kBendingPerHinge = kSqrt3 / 8.0;

double sum(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0); }
double sum_sq(const std::vector<double>& v) {
  return std::accumulate(v.begin(), v.end(), 0.0, [](double s, double x) { return s + x * x; });
}

std::string si(double internal, double internal_per_si, const char* unit) {
  return fmt::format("{:.6g} {}", internal / internal_per_si, unit);
}

constexpr double kNPerM = units::N / units::m;

// A coefficient converted to a modulus and back may differ from the table's value in the last
// bits; that is round-off, not physics, and some paths (the 2D T4.1-2D rest) are chaotic enough to
// end elsewhere for a 1e-15 change of k_l. Within 1e-12 the table's own value is used, so moduli
// mode at the table's N gives exactly the table's coefficients wherever the element is the table's.
double snap(double value, double table_value) {
  return std::abs(value - table_value) <= 1e-12 * std::abs(table_value) ? table_value : value;
}

}  // namespace

ReferenceGeometry reference_geometry(const Membrane& membrane) {
  ReferenceGeometry g;
  g.dim = membrane.dim;
  g.n = membrane.num_particles();
  const auto& x = membrane.reference;
  if (g.dim == 2) {
    const int n = g.n;
    g.link_length.resize(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i)
      g.link_length[static_cast<std::size_t>(i)] = (x.segment<2>(2 * ((i + 1) % n)) - x.segment<2>(2 * i)).norm();
    g.bend_length.resize(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i)
      g.bend_length[static_cast<std::size_t>(i)] =
          0.5 * (g.link_length[static_cast<std::size_t>((i + n - 1) % n)] + g.link_length[static_cast<std::size_t>(i)]);
    g.enclosed = RingArea::signed_area({x.data(), static_cast<std::size_t>(x.size())});
    return g;
  }
  const SurfaceTopology& topo = *membrane.surface;
  g.link_length.reserve(static_cast<std::size_t>(topo.num_edges()));
  for (const auto& [a, b] : topo.edges()) g.link_length.push_back((x.segment<3>(3 * b) - x.segment<3>(3 * a)).norm());
  g.triangle_area.reserve(static_cast<std::size_t>(topo.num_triangles()));
  for (const auto& [i0, i1, i2] : topo.triangles()) {
    const Eigen::Vector3d p0 = x.segment<3>(3 * i0);
    g.triangle_area.push_back(0.5 * (x.segment<3>(3 * i1) - p0).cross(x.segment<3>(3 * i2) - p0).norm());
  }
  g.enclosed = SurfaceVolume::enclosed_volume({x.data(), static_cast<std::size_t>(x.size())}, topo);
  return g;
}

const ReferenceGeometry& initial_reference_geometry(int dim, int n, double radius_um) {
  static std::mutex mutex;
  static std::map<std::tuple<int, int, double>, ReferenceGeometry> cache;
  const std::lock_guard<std::mutex> lock(mutex);
  const auto key = std::make_tuple(dim, n, radius_um);
  auto it = cache.find(key);
  if (it == cache.end()) {
    const Membrane m = dim == 2 ? make_ring(n, radius_um) : make_sphere_with_count(n, radius_um);
    it = cache.emplace(key, reference_geometry(m)).first;
  }
  return it->second;
}

const ReferenceGeometry* table_reference_geometry(const ModelParameters& p) {
  const int nt = p.coefficient_n();
  const bool constructible = p.dim == 2 ? nt >= 3 : is_geodesic_sphere_count(nt);
  return constructible ? &initial_reference_geometry(p.dim, nt, p.coefficient_radius_um()) : nullptr;
}

InteractionCoefficients interaction_coefficients(const ModelParameters& p, const ReferenceGeometry& g) {
  if (p.dim != g.dim)
    throw InputError("dim", std::to_string(p.dim), fmt::format("the mesh's dimension ({})", g.dim));
  InteractionCoefficients c;
  c.dim = g.dim;
  c.n = g.n;
  c.mode = p.mode;
  c.table_n = p.coefficient_n();
  const int nt = c.table_n;
  // The table's per-interaction value of a local coefficient (its scaling counted at table N),
  // and what a Literal / ThesisTransfer run at this mesh's N makes of it.
  const double table_factor = p.local_factor(nt);
  auto run_value = [&](double k) {
    switch (p.mode) {
      case CoefficientMode::Literal: return k * p.local_factor(g.n);
      case CoefficientMode::ThesisTransfer: return k * table_factor * static_cast<double>(g.n) / static_cast<double>(nt);
      case CoefficientMode::Moduli: return k * table_factor;
    }
    return k;
  };
  const bool moduli_mode = p.mode == CoefficientMode::Moduli;
  // The table's mesh (table_reference_geometry), or the mesh itself when no initial mesh has the
  // table's count. Built only in moduli mode (the other modes never read it).
  const ReferenceGeometry* table_mesh = moduli_mode ? table_reference_geometry(p) : nullptr;
  const ReferenceGeometry& table = table_mesh != nullptr ? *table_mesh : g;
  const std::string table_text = fmt::format("from the table's {{}} at N = {}", nt);
  auto literal_rule = [&](std::string_view key) {
    switch (p.mode) {
      case CoefficientMode::Literal:
        return p.scaling == CoefficientScaling::None
                   ? fmt::format("{} per interaction as given (literal)", key)
                   : fmt::format("{} per interaction as given times {} (literal, scaling {})", key, p.local_factor(g.n), to_string(p.scaling));
      case CoefficientMode::ThesisTransfer:
        return fmt::format("{} as given times N / N_table = {} / {} (thesis transfer)", key, g.n, nt);
      case CoefficientMode::Moduli: break;
    }
    return std::string(key);
  };
  const double enclosed_ref = p.reduction * g.enclosed;
  c.reference_enclosed = enclosed_ref;
  const MembraneModuli& given = p.moduli;
  // A global penalty (3D k_V, 2D k_a; never scaled): k = beta ref (the reference volume / area,
  // R times the polyhedron's / polygon's), beta given or, in moduli mode, the table's k / ref.
  auto global_penalty = [&](const std::optional<double>& given_beta, double k, std::optional<double>& beta_out,
                            const char* key, const char* beta_key, const char* ref_key, const char* ref_unit,
                            double beta_per_si, const char* beta_unit) {
    if (!given_beta && !moduli_mode) {
      c.rules.push_back(fmt::format("{} as given (global)", key));
      return k;
    }
    const double beta = given_beta ? *given_beta : k / (p.reduction * table.enclosed);
    beta_out = beta;
    c.rules.push_back(fmt::format("{} = {} {}, {} = {:.6g} {}; {} = {} {}", key, beta_key, ref_key, ref_key, enclosed_ref, ref_unit,
                                  beta_key, si(beta, beta_per_si, beta_unit),
                                  given_beta ? "given" : fmt::format(fmt::runtime(table_text), key)));
    return given_beta ? beta * enclosed_ref : snap(beta * enclosed_ref, k);
  };

  if (g.dim == 3) {
    // Stretch: one k_L for every edge.
    double k_L = 0.0;
    std::string rule;
    if (given.mu || moduli_mode) {
      const double mu = given.mu ? *given.mu : kShearPerSpring * p.k_stretch * table_factor;
      c.moduli.mu = mu;
      k_L = given.mu ? mu / kShearPerSpring : snap(mu / kShearPerSpring, p.k_stretch * table_factor);
      rule = fmt::format("k_L = 4 mu / sqrt(3) per edge; mu = {} {}", si(mu, kNPerM, "N/m"),
                         given.mu ? "given" : fmt::format(fmt::runtime(table_text), "k_L"));
    } else {
      k_L = run_value(p.k_stretch);
      rule = literal_rule("k_L");
    }
    c.stretch.assign(g.link_length.size(), k_L);
    c.rules.push_back(rule);
    // Bending: one k_B for every hinge.
    double k_B = 0.0;
    if (given.kappa || moduli_mode) {
      const double kappa = given.kappa ? *given.kappa : kBendingPerHinge * p.k_bend * table_factor;
      c.moduli.kappa = kappa;
      k_B = given.kappa ? kappa / kBendingPerHinge : snap(kappa / kBendingPerHinge, p.k_bend * table_factor);
      rule = fmt::format("k_B = 8 kappa / sqrt(3) per hinge; kappa = {} {}", si(kappa, units::J, "J"),
                         given.kappa ? "given" : fmt::format(fmt::runtime(table_text), "k_B"));
    } else {
      k_B = run_value(p.k_bend);
      rule = literal_rule("k_B");
    }
    c.bend.assign(g.link_length.size(), k_B);
    c.rules.push_back(rule);
    // Local area: K_A / A0 per triangle (a homogeneous modulus), or one k_A.
    const double K_L = kAreaPerSpring * k_L;
    std::optional<double> K_A;
    std::string origin;
    if (given.K_A) {
      K_A = *given.K_A;
      origin = "given";
    } else if (given.K) {
      if (*given.K < K_L)
        throw InputError("K", si(*given.K, kNPerM, "N/m"),
                         fmt::format("at least the springs' share K_L = sqrt(3)/2 k_L = {} (K = K_L + K_A, K_A >= 0)", si(K_L, kNPerM, "N/m")));
      K_A = *given.K - K_L;
      origin = fmt::format("= K - K_L, K = {} given, K_L = sqrt(3)/2 k_L = {}", si(*given.K, kNPerM, "N/m"), si(K_L, kNPerM, "N/m"));
    } else if (given.nu) {
      const double mu = kShearPerSpring * k_L;
      const double K = mu * (1.0 + *given.nu) / (1.0 - *given.nu);
      K_A = std::max(0.0, K - K_L);
      origin = fmt::format("= K - K_L, K = mu (1 + nu)/(1 - nu) with nu = {:g} given", *given.nu);
    } else if (moduli_mode) {
      K_A = p.k_area * table_factor * sum_sq(table.triangle_area) / sum(table.triangle_area);
      origin = fmt::format(fmt::runtime(table_text), "k_A") + " (K_A = k_A <A0^2>/<A0>)";
    }
    if (K_A) {
      c.moduli.K_A = *K_A;
      c.area.resize(g.triangle_area.size());
      for (std::size_t t = 0; t < g.triangle_area.size(); ++t) c.area[t] = *K_A / g.triangle_area[t];
      c.rules.push_back(fmt::format("k_A = K_A / A0 per triangle; K_A = {} {}", si(*K_A, kNPerM, "N/m"), origin));
    } else {
      c.area.assign(g.triangle_area.size(), run_value(p.k_area));
      c.rules.push_back(literal_rule("k_A"));
    }
    c.volume = global_penalty(given.beta_V, p.k_volume, c.moduli.beta_V, "k_V", "beta_V", "V_ref", "um^3", units::Pa, "Pa");
    return c;
  }

  // 2D ring. Stretch: K_l / l0 per link.
  if (given.K_l || moduli_mode) {
    const double K_l = given.K_l ? *given.K_l : p.k_stretch * table_factor * sum_sq(table.link_length) / sum(table.link_length);
    c.moduli.K_l = K_l;
    c.stretch.resize(g.link_length.size());
    for (std::size_t i = 0; i < g.link_length.size(); ++i)
      c.stretch[i] = given.K_l ? K_l / g.link_length[i] : snap(K_l / g.link_length[i], p.k_stretch * table_factor);
    c.rules.push_back(fmt::format("k_l = K_l / l0 per link; K_l = {} {}", si(K_l, units::N, "N"),
                                  given.K_l ? "given" : fmt::format(fmt::runtime(table_text), "k_l") + " (K_l = k_l <l0^2>/<l0>)"));
  } else {
    c.stretch.assign(g.link_length.size(), run_value(p.k_stretch));
    c.rules.push_back(literal_rule("k_l"));
  }
  // Bending: 4 B / lb per particle.
  if (given.B || moduli_mode) {
    const double B = given.B ? *given.B : p.k_bend * table_factor * (sum(table.link_length) / static_cast<double>(table.n)) / 4.0;
    c.moduli.B = B;
    c.bend.resize(g.bend_length.size());
    for (std::size_t i = 0; i < g.bend_length.size(); ++i)
      c.bend[i] = given.B ? 4.0 * B / g.bend_length[i] : snap(4.0 * B / g.bend_length[i], p.k_bend * table_factor);
    c.rules.push_back(fmt::format("k_b = 4 B / lb per particle (lb the mean of its two links); B = {:.6g} J*m {}", B / 1e24,
                                  given.B ? "given" : fmt::format(fmt::runtime(table_text), "k_b") + " (B = k_b <l0>/4)"));
  } else {
    c.bend.assign(g.bend_length.size(), run_value(p.k_bend));
    c.rules.push_back(literal_rule("k_b"));
  }
  c.global_area = global_penalty(given.beta_A, p.k_area, c.moduli.beta_A, "k_a", "beta_A", "A_ref", "um^2", kNPerM, "N/m");
  return c;
}

ModelParameters mean_coefficients(const ModelParameters& params, const InteractionCoefficients& c) {
  ModelParameters out = params;
  // (One value for every interaction, as literal coefficients have: that value exactly.)
  auto mean = [](const std::vector<double>& v) {
    if (v.empty()) return 0.0;
    const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
    return *lo == *hi ? *lo : sum(v) / static_cast<double>(v.size());
  };
  out.k_stretch = mean(c.stretch);
  out.k_bend = mean(c.bend);
  out.k_area = c.dim == 2 ? c.global_area : mean(c.area);
  out.k_volume = c.dim == 3 ? c.volume : params.k_volume;
  out.scaling = CoefficientScaling::None;
  out.mode = CoefficientMode::Literal;
  out.table_n = 0;
  out.moduli = MembraneModuli{};
  out.n = c.n;
  return out;
}

ModelParameters mean_coefficients(const ModelParameters& params, const Membrane& membrane) {
  return mean_coefficients(params, interaction_coefficients(params, reference_geometry(membrane)));
}

}  // namespace erythro
