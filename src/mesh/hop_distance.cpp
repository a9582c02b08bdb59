#include "erythro/mesh/hop_distance.hpp"

#include <string>

#include "erythro/core/error.hpp"

namespace erythro {

std::vector<int> hop_distances(const SurfaceTopology& s, int source, int max_hops) {
  if (source < 0 || source >= s.num_vertices())
    throw Error("hop_distances: source vertex " + std::to_string(source) + " of a mesh with " +
                std::to_string(s.num_vertices()) + " vertices");
  const auto& off = s.neighbor_offset();
  const auto& idx = s.neighbor_index();
  std::vector<int> dist(static_cast<std::size_t>(s.num_vertices()), -1);
  std::vector<int> frontier{source}, next;
  dist[static_cast<std::size_t>(source)] = 0;
  for (int hop = 1; !frontier.empty() && (max_hops < 0 || hop <= max_hops); ++hop) {
    next.clear();
    for (const int v : frontier)
      for (int k = off[static_cast<std::size_t>(v)]; k < off[static_cast<std::size_t>(v) + 1]; ++k) {
        const int w = idx[static_cast<std::size_t>(k)];
        if (dist[static_cast<std::size_t>(w)] >= 0) continue;
        dist[static_cast<std::size_t>(w)] = hop;
        next.push_back(w);
      }
    std::swap(frontier, next);
  }
  return dist;
}

}  // namespace erythro
