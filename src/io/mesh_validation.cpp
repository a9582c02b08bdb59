#include "mesh_validation.hpp"

#include <cmath>
#include <string>

#include <fmt/format.h>

#include "erythro/core/error.hpp"
#include "erythro/core/limits.hpp"

namespace erythro::io_detail {
namespace {

// Coordinates beyond limits::kMaxCoordinateUm are no cell (um): refused, not computed with.
void check_coordinates(const std::filesystem::path& path, const Eigen::VectorXd& positions, int dim) {
  for (Eigen::Index k = 0; k < positions.size(); ++k)
    if (!(std::abs(positions[k]) <= limits::kMaxCoordinateUm))
      throw MeshError(fmt::format("{}: vertex {} has coordinate {} = {:g} um: coordinates within +-{:g} um "
                                  "(lengths are in um; a red blood cell is about 8 um across)",
                                  path.string(), k / dim, "xyz"[k % dim], positions[k], limits::kMaxCoordinateUm));
}

}  // namespace

MeshData make_surface_mesh(const std::filesystem::path& path, int num_vertices,
                           std::vector<std::array<int, 3>> triangles, Eigen::VectorXd positions) {
  check_coordinates(path, positions, 3);
  std::shared_ptr<const SurfaceTopology> surface;
  try {
    surface = std::make_shared<const SurfaceTopology>(num_vertices, std::move(triangles));
  } catch (const MeshError& e) {
    throw MeshError(fmt::format("{}: {}", path.string(), e.what()));
  }
  // Signed volume: sum over triangles of a . (b x c) / 6; positive for outward triangles.
  double volume = 0.0;
  for (const auto& t : surface->triangles()) {
    const Eigen::Vector3d a = positions.segment<3>(3 * t[0]);
    const Eigen::Vector3d b = positions.segment<3>(3 * t[1]);
    const Eigen::Vector3d c = positions.segment<3>(3 * t[2]);
    volume += a.dot(b.cross(c)) / 6.0;
  }
  if (!(volume > 0.0)) {
    if (volume < 0.0)
      throw MeshError(fmt::format("{}: triangles are oriented inward (negative enclosed volume)",
                                  path.string()));
    throw MeshError(fmt::format("{}: the surface encloses no volume (signed volume {})",
                                path.string(), volume));
  }
  MeshData data;
  data.dim = 3;
  data.surface = std::move(surface);
  data.positions = std::move(positions);
  return data;
}

MeshData make_ring_mesh(const std::filesystem::path& path, Eigen::VectorXd positions) {
  const Eigen::Index n = positions.size() / 2;
  check_coordinates(path, positions, 2);
  if (n < 3)
    throw MeshError(fmt::format("{}: a ring needs at least 3 points, the file has {}", path.string(), n));
  // Shoelace formula: positive for a counter-clockwise ring.
  double area = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Index j = (i + 1) % n;
    area += 0.5 * (positions[2 * i] * positions[2 * j + 1] - positions[2 * j] * positions[2 * i + 1]);
  }
  if (!(area > 0.0)) {
    if (area < 0.0)
      throw MeshError(fmt::format("{}: the ring runs clockwise (negative enclosed area); erythro "
                                  "needs it counter-clockwise",
                                  path.string()));
    throw MeshError(fmt::format("{}: the ring encloses no area (signed area {})", path.string(), area));
  }
  MeshData data;
  data.dim = 2;
  data.positions = std::move(positions);
  return data;
}

}  // namespace erythro::io_detail
