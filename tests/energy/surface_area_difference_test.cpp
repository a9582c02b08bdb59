#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "erythro/energy/build_energy_model.hpp"

#include "support/input_error.hpp"

#include "energy/test_shapes.hpp"
#include "erythro/core/error.hpp"
#include "erythro/energy/area_difference_terms.hpp"
#include "erythro/energy/surface_terms.hpp"
#include "support/gradient_check.hpp"

namespace erythro {
namespace {

using testing_support::as_fn;
using testing_support::check_gradient;
using testing_support::cs;
using testing_support::dimpled_sphere;
using testing_support::ms;
using testing_support::rigid_balance;


double mesh_area(const Eigen::VectorXd& x, const SurfaceTopology& topo) { return SurfaceLocalArea::surface_area(cs(x), topo); }

// Cube [0, a]^3, each face split along a diagonal, outward-oriented; vertex index x + 2y + 4z.
Membrane cube(double a) {
  Membrane m;
  m.dim = 3;
  m.surface = std::make_shared<const SurfaceTopology>(
      8, std::vector<std::array<int, 3>>{{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                                         {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}});
  m.positions.resize(24);
  for (int v = 0; v < 8; ++v)
    for (int d = 0; d < 3; ++d) m.positions[3 * v + d] = a * ((v >> d) & 1);
  m.reference = m.positions;
  return m;
}

TEST(SurfaceAreaDifference, PolyhedraClosedForms) {
  // Cube of side a: 12 edges at beta = pi/2, the face diagonals flat: M = (1/2) 12 a pi/2 = 3 pi a.
  const Membrane c = cube(1.7);
  EXPECT_NEAR(SurfaceAreaDifference::integrated_mean_curvature(cs(c.positions), *c.surface), 3 * M_PI * 1.7, 1e-13);
  // Regular icosahedron of circumradius R: 30 edges a = R / sin(2 pi/5), exterior dihedral angle
  // pi - arccos(-sqrt5/3) = arccos(sqrt5/3): M = 15 a arccos(sqrt5/3).
  const Membrane ico = make_icosphere(GeodesicClass::I, 1, 2.0);
  const double a = 2.0 / std::sin(2 * M_PI / 5);
  EXPECT_NEAR(SurfaceAreaDifference::integrated_mean_curvature(cs(ico.positions), *ico.surface),
              15 * a * std::acos(std::sqrt(5.0) / 3), 1e-12);
  // Mirrored (x -> -x) the triangles face inward, every hinge reads concave: M changes sign.
  Eigen::VectorXd mirrored = c.positions;
  for (int v = 0; v < 8; ++v) mirrored[3 * v] *= -1;
  EXPECT_NEAR(SurfaceAreaDifference::integrated_mean_curvature(cs(mirrored), *c.surface), -3 * M_PI * 1.7, 1e-13);
}

TEST(SurfaceAreaDifference, SphereApproachesFourPiR) {
  // A smooth sphere has M = integral of H dA = 4 pi r and Delta a = 1. The geodesic meshes are
  // inscribed polyhedra, so M falls short of 4 pi r; measured M/(4 pi r) - 1 = -8.3e-3, -2.1e-3,
  // -5.3e-4 for 122, 482, 1922 vertices (second order: /4 per refinement), and Delta a - 1 with
  // the mesh's own area = +4.2e-3, +1.1e-3, +2.7e-4. Bound 2e-3 at 1922 (4x the measured
  // deviation); a factor 2 would be off by 50-100%, a sign error by 200%.
  const double r = 3.3;
  double previous = 1.0;
  for (int count : {122, 482, 1922}) {
    const Membrane m = make_sphere_with_count(count, r);
    const double mc = SurfaceAreaDifference::integrated_mean_curvature(cs(m.positions), *m.surface);
    const double area = mesh_area(m.positions, *m.surface);
    const double da_mesh = SurfaceAreaDifference::reduced_area_difference(cs(m.positions), *m.surface, area);
    const double da_sphere = SurfaceAreaDifference::reduced_area_difference(cs(m.positions), *m.surface, 4 * M_PI * r * r);
    const double dev = std::abs(mc / (4 * M_PI * r) - 1);
    std::printf("[ measured ] sphere %d: M/(4 pi r) - 1 = %.3e, Delta a (mesh area) - 1 = %.3e, (4 pi r^2) - 1 = %.3e\n",
                count, mc / (4 * M_PI * r) - 1, da_mesh - 1, da_sphere - 1);
    EXPECT_LT(dev, previous) << count;  // converges
    previous = dev;
    EXPECT_NEAR(da_sphere, mc / (4 * M_PI * r), 1e-14);
    if (count == 1922) {
      EXPECT_NEAR(mc, 4 * M_PI * r, 2e-3 * 4 * M_PI * r);
      EXPECT_NEAR(da_mesh, 1.0, 2e-3);
      EXPECT_NEAR(da_sphere, 1.0, 2e-3);
    }
  }
}

TEST(SurfaceAreaDifference, EnergyClosedForm) {
  // Icosahedron of circumradius 2 with A0 = 4 pi: R_A = 1, M0 = 4 pi Delta a0, and
  // E = (2 pi k_r / A0) (M - M0)^2 = (k_r / 2) (M - 4 pi Delta a0)^2.
  const Membrane ico = make_icosphere(GeodesicClass::I, 1, 2.0);
  const double mc = 15 * 2.0 / std::sin(2 * M_PI / 5) * std::acos(std::sqrt(5.0) / 3);
  const SurfaceAreaDifference t(ico.surface, 3.0, 1.2, 4 * M_PI, 0.5);
  EXPECT_NEAR(t.evaluate(cs(ico.positions), {}), 1.5 * std::pow(mc - 4 * M_PI * 1.2, 2), 1e-11);
  // Equivalently (k_r pi / (2 A0 D^2)) (Delta A - Delta A0)^2 with Delta A = 2 D M, any D.
  const double d = 0.002, da = 2 * d * mc, da0 = 8 * M_PI * d * 1.0 * 1.2;
  EXPECT_NEAR(t.evaluate(cs(ico.positions), {}), 3.0 * M_PI / (2 * 4 * M_PI * d * d) * std::pow(da - da0, 2), 1e-10);
}

TEST(SurfaceAreaDifference, ZeroEnergyAtTheShapesOwnAreaDifference) {
  const Membrane m = dimpled_sphere(482, 3.3, 0.02, 5);
  const double a0 = mesh_area(m.positions, *m.surface);
  const double target = SurfaceAreaDifference::reduced_area_difference(cs(m.positions), *m.surface, a0);
  EXPECT_GT(std::abs(target - 1.0), 1e-3);  // not a sphere: the target is not the trivial 1
  const SurfaceAreaDifference t(m.surface, 2.0, target, a0, 0.3);
  Eigen::VectorXd g = Eigen::VectorXd::Zero(m.positions.size());
  EXPECT_NEAR(t.evaluate(cs(m.positions), ms(g)), 0.0, 1e-24);
  EXPECT_LT(g.cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_EQ(t.name(), "area_difference");
  EXPECT_EQ(t.symbol(), "E_ADE");
  EXPECT_TRUE(t.is_global());
  EXPECT_EQ(t.characteristic_force(), 0.0);
}

TEST(SurfaceAreaDifference, GradientMatchesFiniteDifferences) {
  // Same step and bound as SurfaceTerms.GradientsMatchFiniteDifferences (h = 1e-6 um, edges
  // ~ 1 um: truncation ~ (h/l)^2, rounding ~ 1e-16 E/h, both << 1e-6 of the largest component).
  for (unsigned seed : {1u, 2u, 3u}) {
    const Membrane m = dimpled_sphere(122, 3.3, 0.05, seed);
    const SurfaceAreaDifference t(m.surface, 1.5, 0.8 + 0.1 * seed, 4 * M_PI * 3.3 * 3.3, 0.4);
    const auto r = check_gradient(as_fn(t), m.positions, 1e-6);
    EXPECT_LT(r.relative(), 1e-6) << "seed " << seed << " abs err " << r.max_abs_error;
    EXPECT_GT(r.max_abs_grad, 0.0);
    std::printf("[ measured ] SurfaceAreaDifference FD seed %u: relative error %.3g\n", seed, r.relative());
  }
}

// The sparse part c (M - M0) d2M plus the rank-one c dM dM^T against central differences of the
// gradient, away from the target (M != M0) so that the sparse part is exercised.
TEST(SurfaceAreaDifference, HessianMatchesFiniteDifferencesOfTheGradient) {
  for (unsigned seed : {1u, 2u}) {
    const Membrane m = dimpled_sphere(42, 3.3, 0.05, seed);
    const SurfaceAreaDifference t(m.surface, 1.5, 0.8 + 0.1 * seed, 4 * M_PI * 3.3 * 3.3, 0.4);
    const auto r = testing_support::check_hessian(t, 3, surface_interaction_graph(m.num_particles(), *m.surface),
                                                  m.positions, 1e-6);
    EXPECT_TRUE(r.supplied);
    EXPECT_LT(r.relative(), 1e-6) << "seed " << seed << " abs err " << r.max_abs_error << " of " << r.max_abs;
    EXPECT_LT(r.max_asymmetry, 1e-9 * r.max_abs);
  }
}

TEST(SurfaceAreaDifference, RigidMotionsGiveZeroNetForceAndTorque) {
  const Membrane m = dimpled_sphere(482, 3.3, 0.05, 3);
  const SurfaceAreaDifference t(m.surface, 1.5, 1.1, 4 * M_PI * 3.3 * 3.3, 0.4);
  Eigen::VectorXd g = Eigen::VectorXd::Zero(m.positions.size());
  const double e0 = t.evaluate(cs(m.positions), ms(g));
  EXPECT_GT(e0, 0.0);
  const auto bal = rigid_balance(3, m.positions, g);
  EXPECT_LT(bal.net_force_rel, 1e-12);
  EXPECT_LT(bal.net_torque_rel, 1e-12);
  const Eigen::Matrix3d rot = Eigen::AngleAxisd(0.9, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  Eigen::VectorXd y = m.positions;
  for (int i = 0; i < m.num_particles(); ++i) y.segment<3>(3 * i) = rot * y.segment<3>(3 * i) + Eigen::Vector3d(0.3, -2, 5);
  EXPECT_NEAR(t.evaluate(cs(y), {}), e0, 1e-10 * std::max(1.0, e0));
}

// The rank-one Hessian part (the Newton preconditioner's Sherman-Morrison term), as for the volume.
TEST(SurfaceAreaDifference, RankOneHessianIsTheMeanCurvatureGradientWithFourPiKrOverA0) {
  const Membrane m = dimpled_sphere(122, 3.0, 0.05, 9);
  const double a0 = mesh_area(m.positions, *m.surface);
  const double target = SurfaceAreaDifference::reduced_area_difference(cs(m.positions), *m.surface, a0);
  const SurfaceAreaDifference term(m.surface, 2.0, target, a0, 0.4);
  Eigen::VectorXd dm(m.positions.size());
  EXPECT_DOUBLE_EQ(term.rank_one_hessian(cs(m.positions), ms(dm)), 4 * M_PI * 2.0 / a0);
  const double err = testing_support::check_rank_one_hessian(
      term, [&](std::span<const double> x) { return SurfaceAreaDifference::integrated_mean_curvature(x, *m.surface); },
      m.positions, 1e-6, 4);
  std::printf("[ measured ] SurfaceAreaDifference rank-one Hessian: relative error %.3g\n", err);
  EXPECT_LT(err, 1e-5);
}

TEST(SurfaceAreaDifference, BadInputIsRefusedNamingTheField) {
  const Membrane m = make_sphere_with_count(122, 1.0);
  auto make = [&](double k, double target, double a0) {
    return [=] { SurfaceAreaDifference(m.surface, k, target, a0, 0.3); };
  };
  EXPECT_EQ(erythro::test::input_error_field(make(-1.0, 1.0, 12.0)), "k_r");
  EXPECT_EQ(erythro::test::input_error_field(make(INFINITY, 1.0, 12.0)), "k_r");
  EXPECT_EQ(erythro::test::input_error_field(make(1.0, 1.0, 0.0)), "A0");
  EXPECT_EQ(erythro::test::input_error_field(make(1.0, 1.0, -3.0)), "A0");
  EXPECT_EQ(erythro::test::input_error_field(make(1.0, 1.0, NAN)), "A0");
  EXPECT_EQ(erythro::test::input_error_field(make(1.0, NAN, 12.0)), "Delta a0");
  EXPECT_EQ(erythro::test::input_error_field(make(1.0, INFINITY, 12.0)), "Delta a0");
  EXPECT_EQ(erythro::test::input_error_field(make(0.0, -0.5, 12.0)), "(no InputError thrown)");  // k_r = 0 off; a negative target is allowed
}

}  // namespace
}  // namespace erythro
