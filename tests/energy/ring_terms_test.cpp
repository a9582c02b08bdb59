#include "erythro/energy/ring_terms.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "erythro/energy/build_energy_model.hpp"

#include "energy/test_shapes.hpp"
#include "support/gradient_check.hpp"

namespace erythro {
namespace {

using testing_support::check_gradient;
using testing_support::lobed_ring;
using testing_support::rigid_balance;

using testing_support::as_fn;
using testing_support::cs;
using testing_support::ms;
using testing_support::random_values;

TEST(RingTerms, LobedRingHasConvexAndConcaveAngles) {
  const Membrane m = lobed_ring(64, 3.0, 0.01, 1);
  int convex = 0, concave = 0;
  for (int i = 0; i < 64; ++i) {
    const double a = RingBending::internal_angle(cs(m.positions), i);
    (a < M_PI ? convex : concave)++;
  }
  EXPECT_GT(convex, 5);
  EXPECT_GT(concave, 5);
}

TEST(RingTerms, InternalAngleOfRegularPolygon) {
  const Membrane m = make_ring(12, 2.0);
  for (int i = 0; i < 12; ++i) EXPECT_NEAR(RingBending::internal_angle(cs(m.positions), i), M_PI - 2 * M_PI / 12, 1e-13);
  // Reflect one vertex inward past the chord: the angle becomes reflex (> pi).
  Eigen::VectorXd x = m.positions;
  x.segment<2>(2 * 3) *= 0.8;
  EXPECT_GT(RingBending::internal_angle(cs(x), 3), M_PI);
}

TEST(RingTerms, RegularPolygonBendingEnergyClosedForm) {
  // Each of the N angles deviates from pi by 2 pi / N: E = N k/2 tan^2(pi/N).
  const int n = 20;
  const Membrane m = make_ring(n, 3.0);
  RingBending b(std::vector<double>(n, 7.0), std::vector<double>(n, M_PI), 1.0);
  EXPECT_NEAR(b.evaluate(cs(m.positions), {}), n * 3.5 * std::pow(std::tan(M_PI / n), 2), 1e-12);
}

TEST(RingTerms, SignedAreaOfPolygon) {
  const Membrane m = make_ring(6, 1.0);
  EXPECT_NEAR(RingArea::signed_area(cs(m.positions)), 1.5 * std::sqrt(3.0), 1e-14);
}

// The three ring terms with random per-interaction coefficients (rest lengths 0.9 of the
// circle's links, spontaneous angles 150-210 deg, the area's reference 0.7 of the circle's).
struct RingTermSet {
  RingStretch s;
  RingBending b;
  RingArea a;
  RingTermSet(int n, unsigned seed)
      : s(random_values(n, 0.5, 2.0, seed), std::vector<double>(static_cast<std::size_t>(n), 2 * M_PI * 3.0 / n * 0.9)),
        b(random_values(n, 0.5, 2.0, seed + 10), random_values(n, 150 * M_PI / 180, 210 * M_PI / 180, seed + 20), 0.3),
        a(3.0, 0.7 * M_PI * 9.0, 0.3) {}
  std::vector<const EnergyTerm*> all() const { return {&s, &b, &a}; }
};

TEST(RingTerms, GradientsMatchFiniteDifferences) {
  const int n = 64;
  for (unsigned seed : {1u, 2u, 3u}) {
    const Membrane m = lobed_ring(n, 3.0, 0.05, seed);
    const RingTermSet terms(n, seed);
    for (const EnergyTerm* t : terms.all()) {
      const auto r = check_gradient(as_fn(*t), m.positions, 1e-6);
      EXPECT_LT(r.relative(), 1e-6) << t->name() << " seed " << seed << " abs err " << r.max_abs_error;
      EXPECT_GT(r.max_abs_grad, 0.0) << t->name();
    }
  }
}

// Exact Hessians (EnergyTerm::add_hessian; the area's sparse part plus c v v^T) against central
// differences of the analytic gradients, on a lobed ring (convex and concave angles), the area
// away from its reference so that (dE/dA) d2A is not zero.
TEST(RingTerms, HessiansMatchFiniteDifferencesOfTheGradient) {
  const int n = 40;
  for (unsigned seed : {1u, 2u}) {
    const Membrane m = lobed_ring(n, 3.0, 0.05, seed);
    const RingTermSet terms(n, seed);
    for (const EnergyTerm* t : terms.all()) {
      const auto r = testing_support::check_hessian(*t, 2, ring_interaction_graph(n), m.positions, 1e-6);
      EXPECT_TRUE(r.supplied) << t->name();
      EXPECT_LT(r.relative(), 1e-6) << t->name() << " seed " << seed << " abs err " << r.max_abs_error << " of " << r.max_abs;
      EXPECT_LT(r.max_asymmetry, 1e-9 * r.max_abs) << t->name();
      EXPECT_GT(r.max_abs, 0.0) << t->name();
    }
  }
}

TEST(RingTerms, RigidMotionsGiveZeroNetForceAndTorque) {
  const int n = 48;
  const Membrane m = lobed_ring(n, 3.0, 0.05, 7);
  RingStretch s(random_values(n, 0.5, 2.0, 1), std::vector<double>(n, 0.3));
  RingBending b(random_values(n, 0.5, 2.0, 2), random_values(n, 2.8, 3.5, 3), 0.3);
  RingArea a(3.0, 20.0, 0.3);
  for (const EnergyTerm* t : std::initializer_list<const EnergyTerm*>{&s, &b, &a}) {
    Eigen::VectorXd g = Eigen::VectorXd::Zero(2 * n);
    const double e0 = t->evaluate(cs(m.positions), ms(g));
    const auto bal = rigid_balance(2, m.positions, g);
    EXPECT_LT(bal.net_force_rel, 1e-12) << t->name();
    EXPECT_LT(bal.net_torque_rel, 1e-12) << t->name();
    // Energy unchanged by a rotation + translation.
    Eigen::VectorXd y(2 * n);
    const double c = std::cos(0.7), sn = std::sin(0.7);
    for (int i = 0; i < n; ++i) {
      y[2 * i] = c * m.positions[2 * i] - sn * m.positions[2 * i + 1] + 1.3;
      y[2 * i + 1] = sn * m.positions[2 * i] + c * m.positions[2 * i + 1] - 0.4;
    }
    EXPECT_NEAR(t->evaluate(cs(y), {}), e0, 1e-10 * std::max(1.0, std::abs(e0))) << t->name();
  }
}

// The section-area penalty's rank-one Hessian part (the Newton preconditioner's Sherman-Morrison term).
TEST(RingArea, RankOneHessianIsTheAreaGradientWithKOverArefSquared) {
  const Membrane m = lobed_ring(40, 3.0, 0.05, 9);
  const double a = RingArea::signed_area(cs(m.positions));
  const RingArea term(3.0, a, 0.3);
  Eigen::VectorXd da(m.positions.size());
  EXPECT_DOUBLE_EQ(term.rank_one_hessian(cs(m.positions), ms(da)), 3.0 / (a * a));
  EXPECT_LT(testing_support::check_rank_one_hessian(term, [](std::span<const double> x) { return RingArea::signed_area(x); },
                                                    m.positions, 1e-6, 4),
            1e-5);
}

}  // namespace
}  // namespace erythro
