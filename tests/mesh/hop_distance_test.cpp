#include "erythro/mesh/hop_distance.hpp"

#include <algorithm>
#include <map>

#include <gtest/gtest.h>

#include "erythro/core/error.hpp"
#include "erythro/mesh/generators.hpp"

namespace erythro {
namespace {

TEST(HopDistance, IcosahedronHasRingsOfOneFiveFiveOne) {
  // The regular icosahedron (12 vertices): from any vertex, 5 neighbours, 5 at two hops and the
  // antipode at three.
  const Membrane m = make_sphere_with_count(12, 1.0);
  const std::vector<int> d = hop_distances(*m.surface, 0);
  std::map<int, int> count;
  for (int x : d) ++count[x];
  EXPECT_EQ(count, (std::map<int, int>{{0, 1}, {1, 5}, {2, 5}, {3, 1}}));
}

TEST(HopDistance, EveryEdgeChangesTheDistanceByAtMostOneAndNeighboursAreOneHop) {
  const Membrane m = make_sphere_with_count(482, 3.3);
  const SurfaceTopology& s = *m.surface;
  const int source = 17;
  const std::vector<int> d = hop_distances(s, source);
  ASSERT_EQ(d.size(), 482u);
  EXPECT_TRUE(std::none_of(d.begin(), d.end(), [](int x) { return x < 0; }));  // closed surface: all reached
  for (const auto& e : s.edges()) EXPECT_LE(std::abs(d[e[0]] - d[e[1]]), 1);
  // Every vertex but the source has a neighbour one hop nearer (a shortest path exists).
  for (int v = 0; v < s.num_vertices(); ++v) {
    if (v == source) continue;
    bool nearer = false;
    for (int k = s.neighbor_offset()[v]; k < s.neighbor_offset()[v + 1]; ++k)
      nearer = nearer || d[s.neighbor_index()[k]] == d[v] - 1;
    EXPECT_TRUE(nearer) << v;
  }
}

TEST(HopDistance, MaxHopsLeavesFurtherVerticesUnreached) {
  const Membrane m = make_sphere_with_count(122, 1.0);
  const std::vector<int> all = hop_distances(*m.surface, 3), two = hop_distances(*m.surface, 3, 2);
  for (std::size_t i = 0; i < all.size(); ++i) EXPECT_EQ(two[i], all[i] <= 2 ? all[i] : -1) << i;
}

TEST(HopDistance, RefusesASourceThatIsNoVertex) {
  const Membrane m = make_sphere_with_count(12, 1.0);
  EXPECT_THROW(hop_distances(*m.surface, 12), Error);
  EXPECT_THROW(hop_distances(*m.surface, -1), Error);
}

}  // namespace
}  // namespace erythro
