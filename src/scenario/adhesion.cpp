#include "erythro/scenario/adhesion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include <fmt/format.h>

#include "erythro/analysis/cross_section.hpp"
#include "erythro/analysis/shape_metrics.hpp"
#include "erythro/contact/contact_stiffness.hpp"
#include "erythro/contact/substrate_contact.hpp"
#include "erythro/core/error.hpp"
#include "erythro/scenario/loading_engine.hpp"

namespace erythro {
namespace {

// A free particle this close to the substrate (um) counts as resting on it.
constexpr double kTouchTolerance = 1e-3;
// The upper surface is a "dome" when its dimple is at most this fraction of the cell's height.
constexpr double kDomeDimpleFraction = 0.01;
// Vertical lines for the top-surface profile.
constexpr int kProfileLines = 801;

std::vector<unsigned char> choose_adhered(const Membrane& m, const ShapeMetrics& metrics, const AdhesionOptions& o) {
  const int n = m.num_particles();
  const int d = m.dim;
  const int v = d - 1;
  auto z = [&](int i) { return m.positions[d * i + v]; };
  auto rho = [&](int i) {
    const double x = m.positions[d * i];
    const double y = d == 3 ? m.positions[d * i + 1] : 0.0;
    return std::sqrt(x * x + y * y);
  };
  std::vector<unsigned char> a(static_cast<std::size_t>(n), 0);
  switch (o.mode) {
    case AdhesionMode::ContactDiameter: {
      const double cell = metrics.dim == 3 ? std::min(metrics.diameter_um, metrics.diameter_minor_um) : metrics.diameter_um;
      if (!(o.value > 0) || !std::isfinite(o.value))
        throw InputError("contact diameter", fmt::format("{} um", o.value), "a length > 0");
      if (o.value > cell)
        throw InputError("contact diameter", fmt::format("{} um", o.value),
                         fmt::format("at most the resting cell's diameter, {:.3f} um", cell));
      for (int i = 0; i < n; ++i) a[static_cast<std::size_t>(i)] = (z(i) < 0 && rho(i) <= 0.5 * o.value) ? 1 : 0;
      const int count = static_cast<int>(std::count(a.begin(), a.end(), 1));
      if (count < (d == 3 ? 3 : 2))
        throw InputError("contact diameter", fmt::format("{} um", o.value),
                         fmt::format("large enough to hold at least {} particles (it holds {}; the mean edge is {:.3f} um)",
                                     d == 3 ? 3 : 2, count, mean_edge_length(m)));
      break;
    }
    case AdhesionMode::Fraction: {
      if (!(o.value > 0 && o.value < 1))
        throw InputError("adhered fraction", fmt::format("{}", o.value), "a fraction of the particles in (0, 1)");
      const int count = static_cast<int>(std::lround(o.value * n));
      if (count < (d == 3 ? 3 : 2) || count > n - 3)
        throw InputError("adhered fraction", fmt::format("{}", o.value),
                         fmt::format("a fraction that adheres at least {} and leaves at least 3 of the {} particles free",
                                     d == 3 ? 3 : 2, n));
      std::vector<int> order(static_cast<std::size_t>(n));
      std::iota(order.begin(), order.end(), 0);
      std::stable_sort(order.begin(), order.end(), [&](int p, int q) { return z(p) < z(q); });
      for (int k = 0; k < count; ++k) a[static_cast<std::size_t>(order[static_cast<std::size_t>(k)])] = 1;
      break;
    }
    case AdhesionMode::ContactLength: {
      if (d != 2)
        throw InputError("contact length", fmt::format("{} um", o.value),
                         "a 2D setting; for a 3D cell give a contact diameter or an adhered fraction");
      const double perimeter = metrics.perimeter_um;
      if (!(o.value > 0) || !(o.value < perimeter))
        throw InputError("contact length", fmt::format("{} um", o.value),
                         fmt::format("a length in (0, {:.3f}) um (the ring's length)", perimeter));
      int start = -1;
      for (int i = 0; i < n; ++i)
        if (z(i) < 0 && (start < 0 || std::abs(m.positions[d * i]) < std::abs(m.positions[d * start]))) start = i;
      if (start < 0) throw Error("adhere: the ring has no particle below its mid-plane");
      a[static_cast<std::size_t>(start)] = 1;
      for (int dir : {1, -1}) {
        double arc = 0;
        int prev = start;
        for (int k = 1; k < n; ++k) {
          const int i = ((start + dir * k) % n + n) % n;
          arc += (m.positions.segment(d * i, d) - m.positions.segment(d * prev, d)).norm();
          if (arc > 0.5 * o.value) break;
          a[static_cast<std::size_t>(i)] = 1;
          prev = i;
        }
      }
      const int count = static_cast<int>(std::count(a.begin(), a.end(), 1));
      if (count < 2)
        throw InputError("contact length", fmt::format("{} um", o.value),
                         fmt::format("at least one link long ({:.3f} um)", mean_edge_length(m)));
      if (count > n - 3)
        throw InputError("contact length", fmt::format("{} um", o.value), "a length that leaves at least 3 particles free");
      break;
    }
  }
  return a;
}

}  // namespace

std::string to_string(AdhesionMode mode) {
  switch (mode) {
    case AdhesionMode::ContactDiameter: return "contact_diameter";
    case AdhesionMode::Fraction: return "fraction";
    case AdhesionMode::ContactLength: return "contact_length";
  }
  return "?";
}

std::vector<Eigen::Vector2d> lab_section(const Membrane& m) {
  const int n = m.num_particles();
  if (m.dim == 2) {
    std::vector<Eigen::Vector2d> ring(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) ring[static_cast<std::size_t>(i)] = m.positions.segment<2>(2 * i);
    return ring;
  }
  std::vector<Eigen::Vector3d> v(static_cast<std::size_t>(n));
  double size = 0;
  for (int i = 0; i < n; ++i) {
    v[static_cast<std::size_t>(i)] = m.positions.segment<3>(3 * i);
    size = std::max(size, v[static_cast<std::size_t>(i)].cwiseAbs().maxCoeff());
  }
  auto loops = section_at_y0(v, m.surface->triangles(), 1e-10 * size);
  if (loops.empty()) return {};
  return loops.front();
}

void AdhesionOptions::validate(int dim) const {
  switch (mode) {
    case AdhesionMode::Fraction:
      if (!(value > 0 && value < 1))
        throw InputError("adhered fraction", fmt::format("{}", value), "a fraction of the particles in (0, 1)");
      break;
    case AdhesionMode::ContactLength:
      if (dim != 2)
        throw InputError("contact length", fmt::format("{} um", value),
                         "a 2D setting; for a 3D cell give a contact diameter or an adhered fraction");
      [[fallthrough]];
    default:
      if (!(value > 0) || !std::isfinite(value))
        throw InputError(mode == AdhesionMode::ContactLength ? "contact length" : "contact diameter",
                         fmt::format("{} um", value), "a finite length > 0");
  }
}

AdheredState adhere(const Membrane& rest, const ModelParameters& params, const AdhesionOptions& o) {
  o.validate(rest.dim);
  const ShapeMetrics metrics = measure_shape(rest);
  Membrane m = to_principal_frame(rest, metrics);
  const int d = m.dim, v = d - 1, n = m.num_particles();
  std::vector<unsigned char> adhered = choose_adhered(m, metrics, o);

  // Lay the cell on the substrate (height 0 at its lowest point), move the adhered particles
  // straight down onto it, and centre the adhered patch on the vertical axis.
  double zmin = std::numeric_limits<double>::infinity();
  for (int i = 0; i < n; ++i) zmin = std::min(zmin, m.positions[d * i + v]);
  Eigen::VectorXd centre = Eigen::VectorXd::Zero(d);
  int count = 0;
  for (int i = 0; i < n; ++i) {
    m.positions[d * i + v] -= zmin;
    if (adhered[static_cast<std::size_t>(i)] != 0) {
      m.positions[d * i + v] = 0.0;
      centre += m.positions.segment(d * i, d);
      ++count;
    }
  }
  centre /= count;
  centre[v] = 0;
  for (int i = 0; i < n; ++i) m.positions.segment(d * i, d) -= centre;

  // The held particles' interactions are left out of the minimised model and their constant
  // energy added back to the reported energies (LoadingEngine).
  LoadingEngine engine(m, params, adhered);
  AdheredState s;
  s.substrate_stiffness = engine.contact_stiffness({o.substrate_stiffness, o.contact_factor}, kDefaultContactFactor);
  engine.add(std::make_unique<SubstrateContact>(d, n, 0.0, s.substrate_stiffness));
  s.term_names = engine.term_names();
  engine.set_minimizer(o.minimizer, o.minimizer_options);

  Eigen::VectorXd x = m.positions;
  s.summary = engine.minimize(x, true);
  s.summary.energy = engine.cell_energy(s.summary);
  s.summary.term_energy = engine.cell_term_energy(s.summary);
  m.positions = x;
  s.membrane = m;
  s.adhered = adhered;
  s.num_adhered = count;
  s.max_substrate_penetration_um = std::max(0.0, -x(Eigen::seqN(v, n, d)).minCoeff());

  // Measurements.
  std::vector<unsigned char> touching(static_cast<std::size_t>(n));
  double top = -std::numeric_limits<double>::infinity(), rho_max = 0, xmin = 1e300, xmax = -1e300;
  for (int i = 0; i < n; ++i) {
    const double z = x[d * i + v];
    top = std::max(top, z);
    touching[static_cast<std::size_t>(i)] = (adhered[static_cast<std::size_t>(i)] != 0 || z < kTouchTolerance) ? 1 : 0;
    if (touching[static_cast<std::size_t>(i)] != 0) {
      const double px = x[d * i], py = d == 3 ? x[d * i + 1] : 0.0;
      rho_max = std::max(rho_max, std::hypot(px, py));
      xmin = std::min(xmin, px);
      xmax = std::max(xmax, px);
    }
  }
  s.height_um = top;
  if (d == 3) {
    s.contact_diameter_um = 2 * rho_max;
    for (const auto& t : m.surface->triangles()) {
      if (!touching[static_cast<std::size_t>(t[0])] || !touching[static_cast<std::size_t>(t[1])] ||
          !touching[static_cast<std::size_t>(t[2])])
        continue;
      const Eigen::Vector2d a = x.segment<2>(3 * t[0]), b = x.segment<2>(3 * t[1]), c = x.segment<2>(3 * t[2]);
      s.contact_area_um2 += 0.5 * std::abs((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
    }
  } else {
    s.contact_diameter_um = xmax - xmin;
    for (int i = 0; i < n; ++i) {
      const int j = (i + 1) % n;
      if (touching[static_cast<std::size_t>(i)] && touching[static_cast<std::size_t>(j)])
        s.contact_length_um += (x.segment<2>(2 * j) - x.segment<2>(2 * i)).norm();
    }
  }
  // Upper surface: the top of the section on vertical lines across it.
  s.section = lab_section(m);
  if (!s.section.empty()) {
    double sx0 = 1e300, sx1 = -1e300;
    for (const auto& p : s.section) {
      sx0 = std::min(sx0, p.x());
      sx1 = std::max(sx1, p.x());
    }
    std::vector<double> xs;
    for (int k = 0; k < kProfileLines; ++k) xs.push_back(sx0 + (sx1 - sx0) * (k + 0.5) / kProfileLines);
    xs.push_back(0.0);
    const auto chords = vertical_chords(s.section, xs);
    for (std::size_t k = 0; k + 1 < chords.size(); ++k)
      if (chords[k].hit) s.top_max_height_um = std::max(s.top_max_height_um, chords[k].top);
    s.centre_height_um = chords.back().hit ? chords.back().top : 0.0;
    s.top_max_height_um = std::max(s.top_max_height_um, s.centre_height_um);
    s.dimple_depth_um = s.top_max_height_um - s.centre_height_um;
  }
  s.upper_surface = s.dimple_depth_um <= kDomeDimpleFraction * s.height_um ? "dome" : "biconcave";
  return s;
}

}  // namespace erythro
