#include <cmath>

#include <fmt/format.h>

#include "erythro/core/error.hpp"
#include "erythro/io/mesh_io.hpp"

namespace erythro {

Membrane load_membrane(const std::filesystem::path& path, int expected_dim, double reference_radius_um) {
  MeshData mesh = read_mesh(path);
  if (mesh.dim != expected_dim)
    throw InputError(path.string(), fmt::format("a {}D mesh", mesh.dim),
                     fmt::format("a {}D mesh, as the model is {}D", expected_dim, expected_dim));
  Membrane m;
  m.dim = mesh.dim;
  m.surface = mesh.surface;
  m.positions = std::move(mesh.positions);
  m.reference_radius = reference_radius_um;
  const int d = m.dim, n = m.num_particles();
  for (const VtkField& f : mesh.point_fields) {
    if (f.name != "displacement_um") continue;
    if (f.components != 3)
      throw InputError(path.string() + ": displacement_um", fmt::format("{} components", f.components), "3 (x y z)");
    m.reference = m.positions;
    for (int i = 0; i < n; ++i)
      for (int k = 0; k < d; ++k) m.reference[d * i + k] -= f.values[3 * static_cast<std::size_t>(i) + static_cast<std::size_t>(k)];
    return m;
  }
  // No reference in the file: central projection onto the circle/sphere about the centroid.
  Eigen::VectorXd c = Eigen::VectorXd::Zero(d);
  for (int i = 0; i < n; ++i) c += m.positions.segment(d * i, d) / n;
  m.reference.resize(m.positions.size());
  for (int i = 0; i < n; ++i) {
    const Eigen::VectorXd p = m.positions.segment(d * i, d) - c;
    if (!(p.norm() > 0)) throw MeshError(fmt::format("{}: vertex {} sits at the centroid; cannot project it onto a sphere", path.string(), i));
    m.reference.segment(d * i, d) = reference_radius_um * p.normalized();
  }
  if (d == 2) {
    // The ring must turn once about the centroid, counter-clockwise, without going back.
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector2d a = m.reference.segment<2>(2 * i), b = m.reference.segment<2>(2 * ((i + 1) % n));
      if (a.x() * b.y() - a.y() * b.x() <= 0)
        throw MeshError(fmt::format("{}: the ring is not star-shaped about its centroid (link {} -> {} turns back); "
                                    "give a reference with a displacement_um point array",
                                    path.string(), i, (i + 1) % n));
    }
    return m;
  }
  for (std::size_t t = 0; t < m.surface->triangles().size(); ++t) {
    const auto [i0, i1, i2] = m.surface->triangles()[t];
    const Eigen::Vector3d p0 = m.reference.segment<3>(3 * i0), p1 = m.reference.segment<3>(3 * i1), p2 = m.reference.segment<3>(3 * i2);
    if ((p1 - p0).cross(p2 - p0).dot(p0 + p1 + p2) <= 0)
      throw MeshError(fmt::format("{}: the surface is not star-shaped about its centroid (triangle {} folds over when "
                                  "projected onto the reference sphere); give a reference with a displacement_um point array",
                                  path.string(), t));
  }
  return m;
}

}  // namespace erythro
