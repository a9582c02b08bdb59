#include "erythro/energy/surface_terms.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "erythro/energy/build_energy_model.hpp"

#include "energy/test_shapes.hpp"
#include "support/gradient_check.hpp"

namespace erythro {
namespace {

using testing_support::check_gradient;
using testing_support::dimpled_sphere;
using testing_support::rigid_balance;

using testing_support::as_fn;
using testing_support::cs;
using testing_support::ms;
using testing_support::random_values;

struct Terms {
  SurfaceStretch stretch;
  SurfaceLocalArea area;
  SurfaceBending bending;
  SurfaceVolume volume;
  std::vector<const EnergyTerm*> all() const { return {&stretch, &area, &bending, &volume}; }
};

Terms random_terms(const Membrane& m, unsigned seed) {
  const auto& t = m.surface;
  const int ne = t->num_edges(), nt = t->num_triangles();
  return Terms{SurfaceStretch(t, random_values(ne, 0.5, 2.0, seed), random_values(ne, 0.2, 0.6, seed + 1)),
               SurfaceLocalArea(t, random_values(nt, 0.5, 2.0, seed + 2), random_values(nt, 0.05, 0.2, seed + 3)),
               SurfaceBending(t, random_values(ne, 0.5, 2.0, seed + 4),
                              random_values(ne, 150 * M_PI / 180, 210 * M_PI / 180, seed + 5), 0.4),
               SurfaceVolume(t, 50.0, 60.0, 0.4)};
}

TEST(SurfaceTerms, DimpledShapeHasConvexAndConcaveHinges) {
  const Membrane m = dimpled_sphere(482, 3.3, 0.02, 1);
  int convex = 0, concave = 0;
  for (const Hinge& h : m.surface->hinges()) (SurfaceBending::internal_angle(cs(m.positions), h) < M_PI ? convex : concave)++;
  EXPECT_GT(convex, 50);
  EXPECT_GT(concave, 20);
}

TEST(SurfaceTerms, SphereHingesAreConvex) {
  const Membrane m = make_sphere_with_count(122, 1.0);
  for (const Hinge& h : m.surface->hinges()) {
    const double a = SurfaceBending::internal_angle(cs(m.positions), h);
    EXPECT_LT(a, M_PI);
    EXPECT_GT(a, 0.8 * M_PI);
  }
}

TEST(SurfaceTerms, InternalAngleClosedForm) {
  // Hinge along x with opposite vertices at (0.5, +-1, -h): both triangles tilt down by atan(h),
  // so beta = 2 atan(h) and the convex internal angle is pi - 2 atan(h); with +h it is concave.
  std::vector<std::array<int, 3>> tris = {{0, 1, 2}, {1, 0, 3}, {0, 2, 3}, {1, 3, 2}};  // tetrahedron-like closure
  for (double h : {0.3, -0.3}) {
    Eigen::VectorXd x(12);
    x << 0, 0, 0, 1, 0, 0, 0.5, 1, -h, 0.5, -1, -h;
    Hinge hinge{0, 1, 2, 3, 0, 1};
    const double expected = h > 0 ? M_PI - 2 * std::atan(h) : M_PI + 2 * std::atan(-h);
    EXPECT_NEAR(SurfaceBending::internal_angle(cs(x), hinge), expected, 1e-13);
  }
}

TEST(SurfaceTerms, VolumeAndAreaOfRegularSolids) {
  // The icosahedron (class I, n = 1) of circumradius 1: V = 5/12 (3 + sqrt5) a^3 with edge a.
  const Membrane m = make_icosphere(GeodesicClass::I, 1, 1.0);
  const double a = 1.0 / std::sin(2 * M_PI / 5);
  EXPECT_NEAR(SurfaceVolume::enclosed_volume(cs(m.positions), *m.surface), 5.0 / 12.0 * (3 + std::sqrt(5.0)) * a * a * a, 1e-12);
}

TEST(SurfaceTerms, GradientsMatchFiniteDifferences) {
  for (unsigned seed : {1u, 2u}) {
    const Membrane m = dimpled_sphere(122, 3.3, 0.05, seed);
    const Terms terms = random_terms(m, seed);
    for (const EnergyTerm* t : terms.all()) {
      const auto r = check_gradient(as_fn(*t), m.positions, 1e-6);
      EXPECT_LT(r.relative(), 1e-6) << t->name() << " seed " << seed << " abs err " << r.max_abs_error;
      EXPECT_GT(r.max_abs_grad, 0.0) << t->name();
    }
  }
}

// Every term's exact Hessian (EnergyTerm::add_hessian; the volume's sparse part plus its rank-one
// part) against central differences of its analytic gradient, on a perturbed biconcave-like mesh
// with convex and concave hinges and random coefficients, away from V_ref so that the volume's
// sparse part (dE/dV) d2V is not zero.
TEST(SurfaceTerms, HessiansMatchFiniteDifferencesOfTheGradient) {
  for (unsigned seed : {1u, 2u}) {
    const Membrane m = dimpled_sphere(42, 3.3, 0.05, seed);
    const Terms terms = random_terms(m, seed);
    const auto graph = surface_interaction_graph(m.num_particles(), *m.surface);
    for (const EnergyTerm* t : terms.all()) {
      const auto r = testing_support::check_hessian(*t, 3, graph, m.positions, 1e-6);
      EXPECT_TRUE(r.supplied) << t->name();
      EXPECT_LT(r.relative(), 1e-6) << t->name() << " seed " << seed << " abs err " << r.max_abs_error << " of " << r.max_abs;
      EXPECT_LT(r.max_asymmetry, 1e-9 * r.max_abs) << t->name();
      EXPECT_GT(r.max_abs, 0.0) << t->name();
    }
  }
}

TEST(SurfaceTerms, RigidMotionsGiveZeroNetForceAndTorque) {
  const Membrane m = dimpled_sphere(482, 3.3, 0.05, 3);
  const Terms terms = random_terms(m, 9);
  const Eigen::Matrix3d rot = Eigen::AngleAxisd(0.9, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  for (const EnergyTerm* t : terms.all()) {
    Eigen::VectorXd g = Eigen::VectorXd::Zero(m.positions.size());
    const double e0 = t->evaluate(cs(m.positions), ms(g));
    const auto bal = rigid_balance(3, m.positions, g);
    EXPECT_LT(bal.net_force_rel, 1e-12) << t->name();
    EXPECT_LT(bal.net_torque_rel, 1e-12) << t->name();
    Eigen::VectorXd y = m.positions;
    for (int i = 0; i < m.num_particles(); ++i) y.segment<3>(3 * i) = rot * y.segment<3>(3 * i) + Eigen::Vector3d(0.3, -2, 5);
    EXPECT_NEAR(t->evaluate(cs(y), {}), e0, 1e-10 * std::max(1.0, std::abs(e0))) << t->name();
  }
}

// The volume penalty's rank-one Hessian part (the Newton preconditioner's Sherman-Morrison term).
TEST(SurfaceVolume, RankOneHessianIsTheVolumeGradientWithKOverVrefSquared) {
  const Membrane m = dimpled_sphere(122, 3.0, 0.05, 9);
  const double v = SurfaceVolume::enclosed_volume(cs(m.positions), *m.surface);
  const SurfaceVolume term(m.surface, 50.0, v, 0.4);
  Eigen::VectorXd dv(m.positions.size());
  EXPECT_DOUBLE_EQ(term.rank_one_hessian(cs(m.positions), ms(dv)), 50.0 / (v * v));
  EXPECT_LT(testing_support::check_rank_one_hessian(
                term, [&](std::span<const double> x) { return SurfaceVolume::enclosed_volume(x, *m.surface); }, m.positions, 1e-6, 4),
            1e-5);
}

}  // namespace
}  // namespace erythro

namespace erythro {
namespace {

// The 12-vertex icosphere is the regular icosahedron: 20 equilateral triangles of side
// a = R / sin(2 pi / 5).
TEST(SurfaceLocalArea, SurfaceAreaOfTheIcosahedron) {
  const Membrane m = make_icosphere(GeodesicClass::I, 1, 2.0);
  ASSERT_EQ(m.num_particles(), 12);
  const double a = 2.0 / std::sin(2 * M_PI / 5);
  EXPECT_NEAR(SurfaceLocalArea::surface_area({m.positions.data(), static_cast<std::size_t>(m.positions.size())}, *m.surface),
              20 * std::sqrt(3.0) / 4 * a * a, 1e-12);
}

}  // namespace
}  // namespace erythro
