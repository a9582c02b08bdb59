#include "erythro/mesh/generators.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "erythro/core/error.hpp"

namespace erythro {
namespace {

double signed_volume(const Membrane& m) {
  double v = 0;
  for (const auto& t : m.surface->triangles()) {
    const Eigen::Vector3d a = m.positions.segment<3>(3 * t[0]);
    const Eigen::Vector3d b = m.positions.segment<3>(3 * t[1]);
    const Eigen::Vector3d c = m.positions.segment<3>(3 * t[2]);
    v += a.dot(b.cross(c)) / 6.0;
  }
  return v;
}

TEST(Generators, ThesisCountsExistExactly) {
  for (int count : {122, 482, 1922}) {
    const Membrane m = make_sphere_with_count(count, 3.3);
    EXPECT_EQ(m.num_particles(), count);
    EXPECT_EQ(m.surface->num_triangles(), 2 * count - 4);
    EXPECT_EQ(m.surface->num_edges(), 3 * count - 6);
  }
}

TEST(Generators, ClassOneAndTwoVertexCounts) {
  for (int n = 1; n <= 5; ++n) {
    EXPECT_EQ(make_icosphere(GeodesicClass::I, n, 1.0).num_particles(), 10 * n * n + 2);
    EXPECT_EQ(make_icosphere(GeodesicClass::II, n, 1.0).num_particles(), 30 * n * n + 2);
  }
}

TEST(Generators, SphereVerticesOnSphereAndOutward) {
  const Membrane m = make_icosphere(GeodesicClass::II, 4, 3.3);
  for (int i = 0; i < m.num_particles(); ++i)
    EXPECT_NEAR(m.positions.segment<3>(3 * i).norm(), 3.3, 1e-12);
  const double v = signed_volume(m);
  const double sphere = 4.0 / 3.0 * M_PI * std::pow(3.3, 3);
  EXPECT_GT(v, 0.97 * sphere);  // inscribed polyhedron: slightly less than the sphere
  EXPECT_LT(v, sphere);
}

TEST(Generators, ValenceIsFiveOrSix) {
  const Membrane m = make_icosphere(GeodesicClass::II, 3, 1.0);
  int fives = 0;
  for (int v = 0; v < m.num_particles(); ++v) {
    const int deg = m.surface->neighbor_offset()[v + 1] - m.surface->neighbor_offset()[v];
    ASSERT_TRUE(deg == 5 || deg == 6) << "vertex " << v << " has valence " << deg;
    fives += deg == 5;
  }
  EXPECT_EQ(fives, 12);
}

TEST(Generators, RefuseUnrealisableCount) {
  try {
    make_sphere_with_count(500, 3.3);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "n");
    EXPECT_EQ(e.value(), "500");
    EXPECT_NE(std::string(e.what()).find("482"), std::string::npos);
  }
}

TEST(Generators, RefinementOf482Gives1922And7682) {
  Membrane m = make_sphere_with_count(482, 3.3);
  m = refine(m);
  EXPECT_EQ(m.num_particles(), 1922);
  m = refine(m);
  EXPECT_EQ(m.num_particles(), 7682);
  for (int i = 0; i < m.num_particles(); ++i)
    ASSERT_NEAR(m.reference.segment<3>(3 * i).norm(), 3.3, 1e-12);
  EXPECT_GT(signed_volume(m), 0);
}

TEST(Generators, RingRefinementDoublesAndStaysOnCircle) {
  Membrane m = make_ring(50, 3.0);
  m = refine(m);
  ASSERT_EQ(m.num_particles(), 100);
  for (int i = 0; i < 100; ++i) {
    const double phi = std::atan2(m.reference[2 * i + 1], m.reference[2 * i]);
    double expected = 2 * M_PI * i / 100.0;
    if (expected > M_PI) expected -= 2 * M_PI;
    EXPECT_NEAR(phi, expected, 1e-12);
    EXPECT_NEAR(m.reference.segment<2>(2 * i).norm(), 3.0, 1e-12);
  }
}

}  // namespace
}  // namespace erythro
