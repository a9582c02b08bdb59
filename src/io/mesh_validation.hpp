#pragma once
// Private to the io module: turns what a reader parsed into a validated MeshData.
#include <array>
#include <filesystem>
#include <vector>

#include "erythro/io/mesh_io.hpp"

namespace erythro::io_detail {

// 3D: validates the connectivity with SurfaceTopology and requires outward orientation
// (positive signed volume). positions: um, size 3*num_vertices. Throws MeshError prefixed
// with the file name.
MeshData make_surface_mesh(const std::filesystem::path& path, int num_vertices,
                           std::vector<std::array<int, 3>> triangles, Eigen::VectorXd positions);

// 2D: positions (um, size 2*N, ring order) must form a counter-clockwise ring of N >= 3
// particles (positive signed area). Throws MeshError prefixed with the file name.
MeshData make_ring_mesh(const std::filesystem::path& path, Eigen::VectorXd positions);

}  // namespace erythro::io_detail
