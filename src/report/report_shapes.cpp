// Frames and fields of a report's 3D view (see report/report_shapes.hpp).
#include "erythro/report/report_shapes.hpp"

#include <cmath>

#include "erythro/analysis/spicule_metrics.hpp"
#include "erythro/core/error.hpp"
#include "erythro/core/units.hpp"
#include "erythro/energy/build_energy_model.hpp"

namespace erythro {
namespace {

std::vector<double> positions3(int dim, const Eigen::VectorXd& x) {
  const auto n = static_cast<std::size_t>(x.size() / dim);
  std::vector<double> p(3 * n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    for (int d = 0; d < dim; ++d) p[3 * i + static_cast<std::size_t>(d)] = x[dim * static_cast<Eigen::Index>(i) + d];
  return p;
}

std::vector<int> flat_triangles(const SurfaceTopology& s) {
  std::vector<int> t;
  t.reserve(3 * s.triangles().size());
  for (const auto& tri : s.triangles()) t.insert(t.end(), tri.begin(), tri.end());
  return t;
}

// Per-particle share of the surface area (3D) or of the ring's length (2D), um^2 or um.
std::vector<double> particle_measure(int dim, const SurfaceTopology* surface, const Eigen::VectorXd& x) {
  const int n = static_cast<int>(x.size()) / dim;
  std::vector<double> m(static_cast<std::size_t>(n), 0.0);
  if (dim == 3) {
    for (const auto& t : surface->triangles()) {
      const Eigen::Vector3d a = x.segment<3>(3 * t[0]), b = x.segment<3>(3 * t[1]), c = x.segment<3>(3 * t[2]);
      const double area = 0.5 * (b - a).cross(c - a).norm();
      for (int v : t) m[static_cast<std::size_t>(v)] += area / 3;
    }
  } else {
    for (int i = 0; i < n; ++i) {
      const int j = (i + 1) % n;
      const double l = (x.segment<2>(2 * j) - x.segment<2>(2 * i)).norm();
      m[static_cast<std::size_t>(i)] += l / 2;
      m[static_cast<std::size_t>(j)] += l / 2;
    }
  }
  return m;
}

}  // namespace

ReportShapes report_shapes(int dim, const std::vector<ShapeFrameInput>& frames, const Eigen::VectorXd* base, std::string title,
                           const EnergyModel* model, int model_particles) {
  if (dim != 2 && dim != 3) throw Error("report_shapes: dim must be 2 or 3");
  ReportShapes out;
  out.dim = dim;
  out.title = std::move(title);
  if (frames.empty()) return out;
  bool shared = true;
  for (const ShapeFrameInput& f : frames) {
    if (dim == 3 && !f.surface) throw Error("report_shapes: a 3D frame needs its surface");
    if (f.positions.size() != frames.front().positions.size() || f.surface != frames.front().surface) shared = false;
  }
  const bool relative = base != nullptr && shared && base->size() == frames.front().positions.size();
  if (dim == 3 && shared) out.triangles = flat_triangles(*frames.front().surface);
  ReportField curvature{"mean curvature", "1/um", {}}, axis{dim == 3 ? "height z" : "y", "um", {}};
  ReportField displacement{"displacement", "um", {}}, strain{dim == 3 ? "area strain" : "link strain", "1", {}};
  const std::vector<double> base_measure =
      relative ? particle_measure(dim, frames.front().surface.get(), *base) : std::vector<double>{};
  for (const ShapeFrameInput& f : frames) {
    ReportFrame rf;
    rf.label = f.label;
    rf.positions = positions3(dim, f.positions);
    rf.spheres = f.spheres;
    if (dim == 3 && !shared) rf.triangles = flat_triangles(*f.surface);
    out.frames.push_back(std::move(rf));
    Membrane m;
    m.dim = dim;
    m.surface = f.surface;
    m.positions = f.positions;
    curvature.values.push_back(vertex_mean_curvature(m));
    const int n = static_cast<int>(f.positions.size()) / dim;
    std::vector<double> a(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) a[static_cast<std::size_t>(i)] = f.positions[dim * i + dim - 1];
    axis.values.push_back(std::move(a));
    if (relative) {
      std::vector<double> d(static_cast<std::size_t>(n)), s = particle_measure(dim, f.surface.get(), f.positions);
      for (int i = 0; i < n; ++i) {
        const auto k = static_cast<std::size_t>(i);
        d[k] = (f.positions.segment(dim * i, dim) - base->segment(dim * i, dim)).norm();
        s[k] = base_measure[k] > 0 ? s[k] / base_measure[k] - 1 : std::nan("");
      }
      displacement.values.push_back(std::move(d));
      strain.values.push_back(std::move(s));
    }
  }
  if (relative) {
    out.fields.push_back(std::move(displacement));
    out.fields.push_back(std::move(strain));
  }
  out.fields.push_back(std::move(curvature));
  if (model != nullptr) {
    for (std::size_t t = 0; t < model->num_terms(); ++t) {
      const EnergyTerm& term = model->term(t);
      ReportField f{std::string(term.name()) + " energy", "J", {}};
      bool attributed = false;
      for (const ShapeFrameInput& fr : frames) {
        const auto n = static_cast<std::size_t>(fr.positions.size() / dim);
        std::vector<double> e(n, std::nan(""));
        if (static_cast<int>(n) == model_particles) {
          std::fill(e.begin(), e.end(), 0.0);
          attributed = term.energy_per_particle({fr.positions.data(), static_cast<std::size_t>(fr.positions.size())}, e);
          if (!attributed) break;
          for (double& v : e) v = units::to_joule(v);
        }
        f.values.push_back(std::move(e));
      }
      if (attributed) out.fields.push_back(std::move(f));
    }
  }
  out.fields.push_back(std::move(axis));
  return out;
}

ReportShapes report_shapes(int dim, const std::vector<ShapeFrameInput>& frames, const Eigen::VectorXd* base, std::string title,
                           const Membrane& membrane, const ModelParameters& params) {
  ModelParameters p = params;
  p.n = membrane.num_particles();
  const EnergyModel model = build_energy_model(membrane, p);
  return report_shapes(dim, frames, base, std::move(title), &model, membrane.num_particles());
}

}  // namespace erythro
