#include "erythro/mesh/surface_topology.hpp"

#include <algorithm>
#include <string>
#include <unordered_map>

#include <fmt/format.h>

#include "erythro/core/error.hpp"

namespace erythro {
namespace {

std::uint64_t directed_key(int u, int v) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(u)) << 32) |
         static_cast<std::uint32_t>(v);
}

}  // namespace

SurfaceTopology::SurfaceTopology(int num_vertices, std::vector<std::array<int, 3>> triangles)
    : num_vertices_(num_vertices), triangles_(std::move(triangles)) {
  if (num_vertices_ < 4) {
    throw MeshError(fmt::format("mesh has {} vertices; a closed surface needs at least 4", num_vertices_));
  }
  if (triangles_.empty()) throw MeshError("mesh has no triangles");
  const int nt = num_triangles();

  // Directed half-edges: each must occur once (else non-manifold or inconsistently oriented).
  std::unordered_map<std::uint64_t, int> half_edge;  // (u,v) -> triangle containing u->v
  half_edge.reserve(static_cast<std::size_t>(3 * nt));
  for (int t = 0; t < nt; ++t) {
    const auto& tri = triangles_[t];
    for (int k = 0; k < 3; ++k) {
      if (tri[k] < 0 || tri[k] >= num_vertices_) {
        throw MeshError(fmt::format("triangle {} references vertex {}, outside 0..{}", t, tri[k],
                                    num_vertices_ - 1));
      }
    }
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2]) {
      throw MeshError(fmt::format("triangle {} is degenerate (repeats a vertex: {} {} {})", t, tri[0],
                                  tri[1], tri[2]));
    }
    for (int k = 0; k < 3; ++k) {
      const int u = tri[k], v = tri[(k + 1) % 3];
      auto [it, inserted] = half_edge.emplace(directed_key(u, v), t);
      if (!inserted) {
        throw MeshError(fmt::format(
            "edge {}-{} is traversed in the same direction by triangles {} and {}: the mesh is "
            "inconsistently oriented or non-manifold",
            u, v, it->second, t));
      }
    }
  }
  // Every half-edge needs its twin (closed surface); build undirected edges and hinges.
  edges_.reserve(half_edge.size() / 2);
  hinges_.reserve(half_edge.size() / 2);
  auto opposite = [&](int t, int u, int v) {
    const auto& tri = triangles_[t];
    for (int k = 0; k < 3; ++k)
      if (tri[k] != u && tri[k] != v) return tri[k];
    return -1;
  };
  for (int t = 0; t < nt; ++t) {
    const auto& tri = triangles_[t];
    for (int k = 0; k < 3; ++k) {
      const int u = tri[k], v = tri[(k + 1) % 3];
      auto twin = half_edge.find(directed_key(v, u));
      if (twin == half_edge.end()) {
        throw MeshError(fmt::format("edge {}-{} of triangle {} has no neighbouring triangle: the mesh is open", u, v, t));
      }
      if (u < v) {
        edges_.push_back({u, v});
        hinges_.push_back(Hinge{u, v, opposite(t, u, v), opposite(twin->second, u, v), t, twin->second});
      }
    }
  }
  // Vertex adjacency (CSR), sorted by neighbour index.
  std::vector<int> degree(num_vertices_, 0);
  for (const auto& e : edges_) {
    ++degree[e[0]];
    ++degree[e[1]];
  }
  nbr_offset_.assign(num_vertices_ + 1, 0);
  for (int v = 0; v < num_vertices_; ++v) {
    if (degree[v] == 0) throw MeshError(fmt::format("vertex {} belongs to no triangle", v));
    nbr_offset_[v + 1] = nbr_offset_[v] + degree[v];
  }
  nbr_index_.assign(nbr_offset_.back(), -1);
  vtx_edge_.assign(nbr_offset_.back(), -1);
  std::vector<int> fill(nbr_offset_.begin(), nbr_offset_.end() - 1);
  for (int e = 0; e < num_edges(); ++e) {
    const auto [a, b] = edges_[e];
    nbr_index_[fill[a]] = b;
    vtx_edge_[fill[a]++] = e;
    nbr_index_[fill[b]] = a;
    vtx_edge_[fill[b]++] = e;
  }
  for (int v = 0; v < num_vertices_; ++v) {
    const int begin = nbr_offset_[v], end = nbr_offset_[v + 1];
    std::vector<std::pair<int, int>> pairs;
    for (int i = begin; i < end; ++i) pairs.emplace_back(nbr_index_[i], vtx_edge_[i]);
    std::sort(pairs.begin(), pairs.end());
    for (int i = begin; i < end; ++i) {
      nbr_index_[i] = pairs[i - begin].first;
      vtx_edge_[i] = pairs[i - begin].second;
    }
  }
  // Vertex manifoldness: the triangles around each vertex form one fan (one cycle).
  std::vector<int> tri_count(num_vertices_, 0);
  for (const auto& tri : triangles_)
    for (int k = 0; k < 3; ++k) ++tri_count[tri[k]];
  for (int v = 0; v < num_vertices_; ++v) {
    // Walk the fan: from a triangle containing v with outgoing edge v->w, the next triangle is the
    // one containing w->v's twin... i.e. the triangle holding v->x where x is the third vertex.
    int start_t = -1;
    for (int i = nbr_offset_[v]; i < nbr_offset_[v + 1] && start_t < 0; ++i) {
      auto it = half_edge.find(directed_key(v, nbr_index_[i]));
      if (it != half_edge.end()) start_t = it->second;
    }
    int steps = 0, t = start_t;
    do {
      const auto& tri = triangles_[t];
      int k = 0;
      while (tri[k] != v) ++k;
      const int prev = tri[(k + 2) % 3];  // edge prev->v in t; next triangle holds v->prev
      t = half_edge.at(directed_key(v, prev));
      ++steps;
    } while (t != start_t && steps <= tri_count[v]);
    if (steps != tri_count[v]) {
      throw MeshError(fmt::format("vertex {} is non-manifold: its {} triangles form more than one fan", v,
                                  tri_count[v]));
    }
  }
  const int euler = num_vertices_ - num_edges() + nt;
  if (euler != 2) {
    throw MeshError(fmt::format("surface has Euler characteristic {} (V={}, E={}, F={}); erythro needs a "
                                "closed genus-0 surface (characteristic 2)",
                                euler, num_vertices_, num_edges(), nt));
  }
}

int SurfaceTopology::find_edge(int u, int v) const {
  if (u < 0 || u >= num_vertices_) return -1;
  const auto first = nbr_index_.begin() + nbr_offset_[u];
  const auto last = nbr_index_.begin() + nbr_offset_[u + 1];
  auto it = std::lower_bound(first, last, v);
  if (it == last || *it != v) return -1;
  return vtx_edge_[static_cast<std::size_t>(it - nbr_index_.begin())];
}

}  // namespace erythro
