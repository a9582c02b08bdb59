#pragma once
#include <vector>

#include "erythro/mesh/surface_topology.hpp"

namespace erythro {

// Hop distance (number of mesh edges on a shortest path) of every vertex from `source`, by
// breadth-first search over the vertex graph. Size num_vertices; -1 for a vertex further than
// max_hops (max_hops < 0: no limit; on a closed genus-0 surface every vertex is reached).
// Throws erythro::Error for a source that is not a vertex.
std::vector<int> hop_distances(const SurfaceTopology& topology, int source, int max_hops = -1);

}  // namespace erythro
