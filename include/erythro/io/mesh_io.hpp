#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "erythro/mesh/membrane.hpp"

namespace erythro {

// A per-point or per-cell data array for VTK output. values.size() == components * count.
struct VtkField {
  std::string name;  // include the unit, e.g. "displacement_um", "bending_energy_J"
  int components = 1;
  std::vector<double> values;
};

// Shape read from a file: positions (um) and, for 3D, the validated surface connectivity.
struct MeshData {
  int dim = 3;
  std::shared_ptr<const SurfaceTopology> surface;  // null for a 2D ring
  Eigen::VectorXd positions;                       // um, size dim*N
  std::vector<VtkField> point_fields;              // .vtp <PointData> arrays, in particle order (OFF: none)
};

// OFF (3D only): "OFF", counts line, vertices, then "3 a b c" faces. Positions in um.
void write_off(const std::filesystem::path& path, const SurfaceTopology& surface,
               const Eigen::VectorXd& positions);
// Reads an OFF file; the connectivity is validated by SurfaceTopology (closed, manifold,
// consistently oriented, genus 0), and the orientation must be outward (positive signed volume):
// otherwise throws MeshError naming the file and the defect. Malformed text -> InputError naming
// the file and line.
MeshData read_off(const std::filesystem::path& path);

// VTK XML PolyData, ASCII. 3D: triangles in <Polys>. 2D: points at z = 0 and one closed
// polyline in <Lines> (the ring order). Optional point and cell data arrays.
void write_vtp(const std::filesystem::path& path, int dim, const SurfaceTopology* surface,
               const Eigen::VectorXd& positions, const std::vector<VtkField>& point_fields = {},
               const std::vector<VtkField>& cell_fields = {});
// Reads a .vtp written by erythro (or any ASCII PolyData with triangle <Polys>, or one closed
// <Lines> polyline for 2D). Same validation as read_off.
MeshData read_vtp(const std::filesystem::path& path);

// By extension: .off or .vtp.
MeshData read_mesh(const std::filesystem::path& path);

// A membrane from a mesh file (read_mesh), for starting a resting-shape minimisation from it.
// Its stress-free reference: where the file has a point array "displacement_um" (erythro's
// shape.vtp: position - reference), reference = position - displacement, exactly the reference
// the shape was computed with; otherwise the mesh projected centrally onto the circle/sphere of
// radius reference_radius_um about its centroid, which must keep every triangle's orientation
// (3D) or the ring's order (2D) -- a star-shaped mesh -- else MeshError. expected_dim: 2 or 3,
// refused (InputError naming the file) when the file holds the other dimension.
Membrane load_membrane(const std::filesystem::path& path, int expected_dim, double reference_radius_um);

// ParaView collection of snapshots: each entry a time value and a file path relative to the
// .pvd's directory; entries sharing a time with different parts are shown together (e.g. a cell
// and its beads).
struct PvdEntry {
  double time = 0.0;
  std::string file;
  int part = 0;
};
void write_pvd(const std::filesystem::path& path, const std::vector<PvdEntry>& entries);

}  // namespace erythro
