#include "erythro/mesh/prolongate.hpp"

#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "erythro/core/error.hpp"
#include "erythro/mesh/generators.hpp"

namespace erythro {
namespace {

TEST(CoarseSphereChain, HalvesTheSubdivisionWhileTheCountStaysAboveTheMinimum) {
  EXPECT_EQ(coarse_sphere_chain(30722, 400), (std::vector<int>{482, 1922, 7682, 30722}));  // class II (32,32)
  EXPECT_EQ(coarse_sphere_chain(7682, 400), (std::vector<int>{482, 1922, 7682}));
  EXPECT_EQ(coarse_sphere_chain(1922, 400), (std::vector<int>{482, 1922}));
  EXPECT_EQ(coarse_sphere_chain(1922, 483), (std::vector<int>{1922}));
  EXPECT_EQ(coarse_sphere_chain(482, 100), (std::vector<int>{122, 482}));
  EXPECT_EQ(coarse_sphere_chain(482, 400), (std::vector<int>{482}));
  EXPECT_EQ(coarse_sphere_chain(2562, 400), (std::vector<int>{642, 2562}));  // class I (16,0)
  EXPECT_EQ(coarse_sphere_chain(272, 4), (std::vector<int>{272}));           // class II (3,3): odd
  EXPECT_EQ(coarse_sphere_chain(500, 4), (std::vector<int>{500}));           // no geodesic sphere
}

// The coarse shape an affine map A r + t of its reference sphere: the transfer is the same map of
// the point where the ray through each fine reference vertex crosses the coarse polyhedron, so
// A^-1 (x - t) is parallel to that vertex and lies between the polyhedron's inradius and R.
TEST(ProlongateShape, ReproducesAnAffineMapOfTheCoarsePolyhedron) {
  const double r = 3.3;
  Membrane coarse = make_sphere_with_count(482, r);
  const Membrane fine = make_sphere_with_count(1922, r);
  Eigen::Matrix3d a;
  a << 1.2, 0.1, 0.0, -0.05, 0.9, 0.2, 0.0, 0.1, 0.4;
  const Eigen::Vector3d t(0.3, -0.2, 1.0);
  for (int i = 0; i < coarse.num_particles(); ++i) coarse.positions.segment<3>(3 * i) = a * coarse.reference.segment<3>(3 * i) + t;
  const Eigen::VectorXd x = prolongate_shape(coarse, fine);
  ASSERT_EQ(x.size(), fine.positions.size());
  const Eigen::Matrix3d inv = a.inverse();
  double lo = r, hi = 0;
  for (int i = 0; i < fine.num_particles(); ++i) {
    const Eigen::Vector3d q = inv * (x.segment<3>(3 * i) - t);
    const Eigen::Vector3d u = fine.reference.segment<3>(3 * i).normalized();
    EXPECT_LT((q - q.dot(u) * u).norm(), 1e-12 * r) << "vertex " << i;
    lo = std::min(lo, q.norm());
    hi = std::max(hi, q.norm());
  }
  EXPECT_LE(hi, r * (1 + 1e-12));
  EXPECT_GT(lo, 0.98 * r);  // the 482 polyhedron's chords sag by under 2%
}

// The operator form (what the multilevel solver transfers corrections and gradients with) is the
// same map, and its transpose the exact adjoint: (P v) . g = v . (P^T g) for any v, g.
TEST(Prolongation, IsProlongateShapeAndItsTransposeIsTheAdjoint) {
  const double r = 3.3;
  Membrane coarse = make_sphere_with_count(482, r);
  const Membrane fine = make_sphere_with_count(1922, r);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < coarse.positions.size(); ++i) coarse.positions[i] *= 1.0 + 0.3 * u(rng);
  const Prolongation p = make_prolongation(coarse, fine);
  EXPECT_EQ(p.coarse_n, 482);
  EXPECT_EQ(p.fine_n(), 1922);
  const Eigen::VectorXd a = p.apply(coarse.positions), b = prolongate_shape(coarse, fine);
  EXPECT_EQ(a, b);  // bit for bit: the coarse-to-fine start is unchanged
  Eigen::VectorXd v(3 * 482), g(3 * 1922), pt(3 * 482);
  for (auto* w : {&v, &g})
    for (Eigen::Index i = 0; i < w->size(); ++i) (*w)[i] = u(rng);
  p.apply_transpose({g.data(), static_cast<std::size_t>(g.size())}, {pt.data(), static_cast<std::size_t>(pt.size())});
  const double lhs = p.apply(v).dot(g), rhs = v.dot(pt);
  EXPECT_NEAR(lhs, rhs, 1e-12 * (std::abs(lhs) + p.apply(v).norm() * g.norm()));
  // A uniform force on the fine particles restricts to the same total force.
  Eigen::VectorXd ones = Eigen::VectorXd::Zero(3 * 1922);
  for (int i = 0; i < 1922; ++i) ones[3 * i] = 1.0;
  p.apply_transpose({ones.data(), static_cast<std::size_t>(ones.size())}, {pt.data(), static_cast<std::size_t>(pt.size())});
  double fx = 0;
  for (int i = 0; i < 482; ++i) fx += pt[3 * i];
  EXPECT_NEAR(fx, 1922.0, 1e-9);
  EXPECT_THROW((void)p.apply(g), Error);
  EXPECT_THROW(p.apply_transpose({v.data(), static_cast<std::size_t>(v.size())}, {pt.data(), static_cast<std::size_t>(pt.size())}), Error);
}

TEST(ProlongateShape, IsTheIdentityOnTheCoarseVerticesOfARefinedMesh) {
  Membrane coarse = make_sphere_with_count(482, 3.3);
  for (int i = 0; i < coarse.num_particles(); ++i) coarse.positions[3 * i + 2] *= 0.5;
  const Membrane fine = refine(coarse);  // its first 482 vertices are the coarse ones
  const Eigen::VectorXd x = prolongate_shape(coarse, fine);
  for (int i = 0; i < coarse.num_particles(); ++i)
    EXPECT_LT((x.segment<3>(3 * i) - coarse.positions.segment<3>(3 * i)).norm(), 1e-12) << "vertex " << i;
}

TEST(ProlongateShape, RefusesReferencesOfAnotherRadius) {
  const Membrane coarse = make_sphere_with_count(482, 3.3);
  const Membrane fine = make_sphere_with_count(1922, 3.0);
  try {
    (void)prolongate_shape(coarse, fine);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("one radius and centre"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)prolongate_shape(make_ring(20, 3.3), fine), Error);
}

}  // namespace
}  // namespace erythro
