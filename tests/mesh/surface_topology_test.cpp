#include "erythro/mesh/surface_topology.hpp"

#include <gtest/gtest.h>

#include "erythro/core/error.hpp"
#include "erythro/mesh/generators.hpp"

namespace erythro {
namespace {

std::vector<std::array<int, 3>> tetrahedron() { return {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}}; }

TEST(SurfaceTopology, TetrahedronAdjacency) {
  SurfaceTopology t(4, tetrahedron());
  EXPECT_EQ(t.num_edges(), 6);
  for (const Hinge& h : t.hinges()) {
    EXPECT_NE(h.a, h.b);
    EXPECT_NE(h.t0, h.t1);
  }
  EXPECT_EQ(t.find_edge(0, 1), t.find_edge(1, 0));
  EXPECT_GE(t.find_edge(2, 3), 0);
}

TEST(SurfaceTopology, HingeOrientationMatchesTriangles) {
  const Membrane m = make_icosphere(GeodesicClass::I, 2, 1.0);
  for (const Hinge& h : m.surface->hinges()) {
    const auto& t0 = m.surface->triangles()[h.t0];
    // t0 contains v0 -> v1 in its cyclic order.
    bool found = false;
    for (int k = 0; k < 3; ++k) found |= (t0[k] == h.v0 && t0[(k + 1) % 3] == h.v1);
    EXPECT_TRUE(found);
  }
}

TEST(SurfaceTopology, RefusesOpenMesh) {
  auto tris = tetrahedron();
  tris.pop_back();
  EXPECT_THROW(SurfaceTopology(4, tris), MeshError);
}

TEST(SurfaceTopology, RefusesInconsistentOrientation) {
  auto tris = tetrahedron();
  std::swap(tris[0][1], tris[0][2]);
  try {
    SurfaceTopology t(4, tris);
    FAIL();
  } catch (const MeshError& e) {
    EXPECT_NE(std::string(e.what()).find("inconsistently oriented"), std::string::npos);
  }
}

TEST(SurfaceTopology, RefusesNonManifoldVertex) {
  // Two tetrahedra sharing one vertex (0): closed and consistently oriented per edge, but vertex 0
  // has two fans.
  std::vector<std::array<int, 3>> tris = tetrahedron();
  for (auto t : tetrahedron()) {
    for (int& v : t) v = (v == 0) ? 0 : v + 3;
    tris.push_back(t);
  }
  try {
    SurfaceTopology t(7, tris);
    FAIL();
  } catch (const MeshError& e) {
    EXPECT_NE(std::string(e.what()).find("non-manifold"), std::string::npos) << e.what();
  }
}

TEST(SurfaceTopology, RefusesUnusedVertexAndBadIndex) {
  EXPECT_THROW(SurfaceTopology(5, tetrahedron()), MeshError);
  auto tris = tetrahedron();
  tris[0][0] = 9;
  EXPECT_THROW(SurfaceTopology(4, tris), MeshError);
}

}  // namespace
}  // namespace erythro
