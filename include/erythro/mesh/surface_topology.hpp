#pragma once
#include <array>
#include <cstdint>
#include <vector>

namespace erythro {

// A hinge is an interior edge with its two triangles: the unit of the 3D bending energy.
// The edge runs v0 -> v1 in triangle t0 (so v1 -> v0 in t1); a is the vertex of t0 opposite
// the edge, b the vertex of t1 opposite the edge. With outward-oriented triangles,
// t0 = (v0, v1, a) and t1 = (v1, v0, b) up to cyclic rotation.
struct Hinge {
  int v0, v1, a, b;
  int t0, t1;
};

// Connectivity of a closed, orientable, manifold triangle surface of genus 0, kept apart
// from positions (geometry-central style). Triangles are vertex-index triples, counter-clockwise
// seen from outside. The constructor validates and throws MeshError naming the defect when the
// surface is open, non-manifold (edge or vertex), inconsistently oriented, not genus 0, or has
// unused vertices.
class SurfaceTopology {
 public:
  SurfaceTopology(int num_vertices, std::vector<std::array<int, 3>> triangles);

  int num_vertices() const { return num_vertices_; }
  int num_edges() const { return static_cast<int>(edges_.size()); }
  int num_triangles() const { return static_cast<int>(triangles_.size()); }

  const std::vector<std::array<int, 3>>& triangles() const { return triangles_; }
  // edges()[e] = {v0, v1} with v0 < v1; hinges()[e] is the hinge of the same edge.
  const std::vector<std::array<int, 2>>& edges() const { return edges_; }
  const std::vector<Hinge>& hinges() const { return hinges_; }

  // Vertex -> neighbouring vertices, CSR layout: neighbours of v are
  // neighbor_index()[neighbor_offset()[v] .. neighbor_offset()[v+1]).
  const std::vector<int>& neighbor_offset() const { return nbr_offset_; }
  const std::vector<int>& neighbor_index() const { return nbr_index_; }
  // Vertex -> incident edges, same CSR offsets as neighbours (edge to the same neighbour).
  const std::vector<int>& vertex_edge() const { return vtx_edge_; }

  // Index of edge {u, v}, or -1.
  int find_edge(int u, int v) const;

 private:
  int num_vertices_;
  std::vector<std::array<int, 3>> triangles_;
  std::vector<std::array<int, 2>> edges_;
  std::vector<Hinge> hinges_;
  std::vector<int> nbr_offset_, nbr_index_, vtx_edge_;
};

}  // namespace erythro
