#include "erythro/minimize/minimizer.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "erythro/core/error.hpp"
#include "erythro/energy/build_energy_model.hpp"
#include "erythro/energy/surface_terms.hpp"
#include "erythro/mesh/generators.hpp"

namespace erythro {
namespace {

ModelParameters sphere_params(double reduction) {
  ModelParameters p;
  p.dim = 3;
  p.n = 122;
  p.radius_um = 3.0;
  p.reduction = reduction;
  p.k_stretch = 100;   // pN/um
  p.k_bend = 50;       // pN*um
  p.k_area = 100;      // pN/um^3
  p.k_volume = 1000;   // pN*um
  return p;
}

class AllMinimizers : public ::testing::TestWithParam<MinimizerKind> {};

// R_V = 1, alpha0 = the sphere's own dihedral angles, and a jittered start: the minimum is the
// reference sphere itself (zero energy), up to a rigid motion.
TEST_P(AllMinimizers, RelaxJitteredSphereToReference) {
  Membrane m = make_sphere_with_count(122, 3.0);
  InteractionFields stress_free;
  for (const Hinge& h : m.surface->hinges())
    stress_free.alpha0_rad.push_back(SurfaceBending::internal_angle({m.positions.data(), static_cast<std::size_t>(m.positions.size())}, h));
  const EnergyModel model = build_energy_model(m, sphere_params(1.0), stress_free);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  for (Eigen::Index i = 0; i < m.positions.size(); ++i) m.positions[i] += u(rng);
  MinimizerOptions o;
  o.force_tolerance = 1e-8;
  const MinimizerSummary s = minimize(GetParam(), model, m.positions, o);
  EXPECT_TRUE(s.converged()) << to_string(s.termination) << ": " << s.message;
  EXPECT_LT(s.max_force, s.force_tolerance_abs);
  EXPECT_LT(s.energy, 1e-9);
  EXPECT_EQ(s.term_energy.size(), 4u);
  EXPECT_GT(s.evaluations, 0);
  EXPECT_GE(s.evaluations, s.iterations > 0 ? 1 : 0);
  // Edge lengths back at their reference values.
  for (const auto& [a, b] : m.surface->edges()) {
    const double l = (m.positions.segment<3>(3 * a) - m.positions.segment<3>(3 * b)).norm();
    const double l0 = (m.reference.segment<3>(3 * a) - m.reference.segment<3>(3 * b)).norm();
    ASSERT_NEAR(l, l0, 1e-5);
  }
}

INSTANTIATE_TEST_SUITE_P(Kinds, AllMinimizers,
                         ::testing::Values(MinimizerKind::Fire, MinimizerKind::Lbfgs, MinimizerKind::Damped, MinimizerKind::Newton,
                                           MinimizerKind::LbfgsNewton),
                         [](const auto& param_info) {
                           std::string name = to_string(param_info.param);
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

// An energy term that becomes NaN once any particle leaves a ball: the minimiser must report
// divergence, not converge or throw.
class NanOutside final : public EnergyTerm {
 public:
  std::string_view name() const override { return "nan_outside"; }
  std::string_view symbol() const override { return "E_nan"; }
  double evaluate(std::span<const double> x, std::span<double> grad) const override {
    double e = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      e -= 10.0 * x[i] * x[i];  // pushes everything outward
      if (!grad.empty()) grad[i] -= 20.0 * x[i];
    }
    for (double v : x)
      if (std::abs(v) > 5.0) return std::nan("");
    return e;
  }
  double characteristic_force() const override { return 1.0; }
};

TEST(Minimizer, NaNIsReportedAsDivergence) {
  for (MinimizerKind kind : {MinimizerKind::Fire, MinimizerKind::Damped, MinimizerKind::Lbfgs}) {
    EnergyModel model(3, 2);
    model.add(std::make_unique<NanOutside>());
    Eigen::VectorXd x(6);
    x << 1, 0.5, 0.2, -1, 0.3, 0.1;
    MinimizerOptions o;
    const MinimizerSummary s = minimize(kind, model, x, o);
    EXPECT_FALSE(s.converged()) << to_string(kind);
    EXPECT_TRUE(s.termination == Termination::Diverged || s.termination == Termination::LineSearchFailed)
        << to_string(kind) << " gave " << to_string(s.termination);
  }
}

// Unbounded energy growth: a term whose energy rises while its "gradient" points the wrong way.
class Runaway final : public EnergyTerm {
 public:
  std::string_view name() const override { return "runaway"; }
  std::string_view symbol() const override { return "E_r"; }
  double evaluate(std::span<const double> x, std::span<double> grad) const override {
    double e = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      e += x[i] * x[i];
      if (!grad.empty()) grad[i] -= 2.0 * x[i];  // deliberately inconsistent: drives energy up
    }
    return e;
  }
  double characteristic_force() const override { return 1e-3; }
};

TEST(Minimizer, RunawayEnergyIsReportedAsDivergence) {
  EnergyModel model(3, 1);
  model.add(std::make_unique<Runaway>());
  Eigen::VectorXd x(3);
  x << 1, 1, 1;
  MinimizerOptions o;
  o.max_displacement_um = 10;
  const MinimizerSummary s = minimize(MinimizerKind::Fire, model, x, o);
  EXPECT_EQ(s.termination, Termination::Diverged) << to_string(s.termination);
}

TEST(Minimizer, IterationLimitIsNotConvergence) {
  Membrane m = make_sphere_with_count(122, 3.0);
  const EnergyModel model = build_energy_model(m, sphere_params(0.7));
  MinimizerOptions o;
  o.max_iterations = 10;
  const MinimizerSummary s = minimize(MinimizerKind::Fire, model, m.positions, o);
  EXPECT_EQ(s.termination, Termination::MaxIterations);
  EXPECT_FALSE(s.converged());
}

TEST(Minimizer, CallbackCanCancel) {
  Membrane m = make_sphere_with_count(122, 3.0);
  const EnergyModel model = build_energy_model(m, sphere_params(0.7));
  MinimizerOptions o;
  o.callback_every = 5;
  int calls = 0;
  o.callback = [&](const MinimizerProgress& p) {
    EXPECT_EQ(p.x.size(), m.positions.size());
    return ++calls < 3;
  };
  const MinimizerSummary s = minimize(MinimizerKind::Fire, model, m.positions, o);
  EXPECT_EQ(s.termination, Termination::Cancelled);
  EXPECT_EQ(calls, 3);
}

// L-BFGS's carried pairs: an empty carry changes nothing (the same iterates as without one); a
// minimisation cut into short calls resumes each call along the pairs the last one left, so it
// needs fewer iterations in all than the same calls each starting with a steepest-descent step,
// and a carry sized for other unknowns is replaced, not used.
TEST(Lbfgs, CarriedPairsResumeWhereTheLastCallStopped) {
  Membrane m = make_sphere_with_count(482, 3.0);
  for (int i = 0; i < m.num_particles(); ++i) m.positions.segment<3>(3 * i) *= 1.0 + 1e-3 * std::sin(1.3 * i);
  const EnergyModel model = build_energy_model(m, sphere_params(0.7));
  MinimizerOptions o;
  o.max_iterations = 60;
  Eigen::VectorXd a = m.positions, b = m.positions;
  (void)minimize(MinimizerKind::Lbfgs, model, a, o);
  MinimizerOptions oc = o;
  oc.lbfgs_carry = make_lbfgs_memory();
  (void)minimize(MinimizerKind::Lbfgs, model, b, oc);
  EXPECT_EQ(a, b);
  auto chunked = [&](bool carry) {
    Eigen::VectorXd x = m.positions;
    MinimizerOptions c = o;
    c.max_iterations = 25;
    if (carry) c.lbfgs_carry = make_lbfgs_memory();
    long total = 0;
    for (int call = 0; call < 400; ++call) {
      const MinimizerSummary s = minimize(MinimizerKind::Lbfgs, model, x, c);
      total += s.iterations;
      if (s.converged()) return total;
      EXPECT_EQ(s.termination, Termination::MaxIterations) << s.message;
    }
    return -1L;
  };
  const long fresh = chunked(false), carried = chunked(true);
  ASSERT_GT(carried, 0);
  ASSERT_GT(fresh, 0);
  EXPECT_LT(carried, fresh);
  // The carry now holds pairs of 3 * 482 unknowns; a model of 122 particles gets a fresh history.
  Membrane small_m = make_sphere_with_count(122, 3.0);
  const EnergyModel small = build_energy_model(small_m, sphere_params(0.7));
  Eigen::VectorXd y = small_m.positions, z = small_m.positions;
  (void)minimize(MinimizerKind::Lbfgs, small, y, o);
  (void)minimize(MinimizerKind::Lbfgs, small, z, oc);
  EXPECT_EQ(y, z);
}

TEST(MinimizerOptions, RefusesBadValues) {
  auto expect_field = [](auto mutate, const std::string& field) {
    MinimizerOptions o;
    mutate(o);
    try {
      o.validate();
      ADD_FAILURE() << field << " accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), field);
    }
  };
  expect_field([](MinimizerOptions& o) { o.force_tolerance = 0; }, "force_tolerance");
  expect_field([](MinimizerOptions& o) { o.force_tolerance = std::nan(""); }, "force_tolerance");
  expect_field([](MinimizerOptions& o) { o.max_iterations = 0; }, "max_iterations");
  expect_field([](MinimizerOptions& o) { o.damped_c = 1.0; }, "damped_c");
  expect_field([](MinimizerOptions& o) { o.fire_f_dec = 1.5; }, "fire_f_dec");
  expect_field([](MinimizerOptions& o) { o.max_displacement_um = -1; }, "max_displacement");
  expect_field([](MinimizerOptions& o) { o.newton_refactor_cg = 0; }, "newton_refactor_cg");
  expect_field([](MinimizerOptions& o) { o.newton_max_displacement_um = -0.1; }, "newton_max_displacement_um");
  expect_field([](MinimizerOptions& o) { o.newton_max_displacement_um = std::nan(""); }, "newton_max_displacement_um");
  expect_field([](MinimizerOptions& o) { o.newton_switch_tolerance = 0; }, "newton_switch_tolerance");
  expect_field([](MinimizerOptions& o) { o.newton_switch_tolerance = 2; }, "newton_switch_tolerance");
  expect_field([](MinimizerOptions& o) { o.newton_switch_tolerance = std::nan(""); }, "newton_switch_tolerance");
  EXPECT_NO_THROW(MinimizerOptions{}.validate());
  EXPECT_THROW(parse_minimizer("simplex"), InputError);
  EXPECT_EQ(parse_minimizer("lbfgs"), MinimizerKind::Lbfgs);
  for (MinimizerKind k : {MinimizerKind::Fire, MinimizerKind::Lbfgs, MinimizerKind::Damped, MinimizerKind::Newton, MinimizerKind::LbfgsNewton})
    EXPECT_EQ(parse_minimizer(to_string(k)), k) << to_string(k);
}

TEST(Minimizer, MaxCurvatureOfAQuadraticSpring) {
  // Two particles joined by a spring k = 50 pN/um at rest: Hessian eigenvalue 2k along the bond.
  ModelParameters p = sphere_params(1.0);
  Membrane m = make_ring(3, 1.0);
  p.dim = 2;
  p.n = 3;
  p.k_stretch = 50;
  p.k_bend = 0;
  p.k_area = 0;
  const EnergyModel model = build_energy_model(m, p);
  // Equilateral triangle of springs: eigenvalues 3k (x2) and 0 (rigid) -> max 3k.
  EXPECT_NEAR(estimate_max_curvature(model, m.positions, 60), 150.0, 1.0);
}

}  // namespace
}  // namespace erythro

namespace erythro {
namespace {

// Newton: near a minimum it converges in a few steps (quadratic convergence), keeps fixed particles
// where they are, reuses a cached factorisation (none renewed the second time), and refuses a
// model without an interaction graph (its Hessian sparsity).
TEST(Newton, FewStepsFixedParticlesAndCache) {
  Membrane m = make_sphere_with_count(482, 3.0);
  InteractionFields stress_free;
  for (const Hinge& h : m.surface->hinges())
    stress_free.alpha0_rad.push_back(SurfaceBending::internal_angle({m.positions.data(), static_cast<std::size_t>(m.positions.size())}, h));
  EnergyModel model = build_energy_model(m, sphere_params(1.0), stress_free);
  std::vector<unsigned char> fixed(static_cast<std::size_t>(m.num_particles()), 0);
  for (int i = 0; i < m.num_particles(); ++i) fixed[static_cast<std::size_t>(i)] = m.positions[3 * i + 2] < -2.0 ? 1 : 0;
  model.set_fixed(fixed);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-0.01, 0.01);
  Eigen::VectorXd x = m.positions;
  for (int i = 0; i < m.num_particles(); ++i)
    if (!fixed[static_cast<std::size_t>(i)])
      for (int d = 0; d < 3; ++d) x[3 * i + d] += u(rng);
  MinimizerOptions o;
  o.force_tolerance = 1e-10;
  o.newton_cache = make_newton_cache();
  Eigen::VectorXd y = x;
  const MinimizerSummary s = minimize(MinimizerKind::Newton, model, y, o);
  ASSERT_TRUE(s.converged()) << s.message;
  EXPECT_LE(s.iterations, 15);
  for (int i = 0; i < m.num_particles(); ++i) {
    if (fixed[static_cast<std::size_t>(i)]) {
      EXPECT_EQ((y.segment<3>(3 * i) - x.segment<3>(3 * i)).norm(), 0.0);
    }
  }
  EXPECT_LT(s.energy, 1e-12);
  // The same start again with the cached factorisation: fewer factorisations (none needed).
  EXPECT_GE(s.factorisations, 1);
  Eigen::VectorXd z = x;
  const MinimizerSummary again = minimize(MinimizerKind::Newton, model, z, o);
  ASSERT_TRUE(again.converged()) << again.message;
  EXPECT_LT(again.factorisations, s.factorisations);
  EXPECT_LE(again.iterations, 15);
  EXPECT_LT((z - y).cwiseAbs().maxCoeff(), 1e-6);

  EnergyModel bare(3, m.num_particles());
  bare.add(std::make_unique<SurfaceVolume>(m.surface, 1.0, 100.0, 0.5));
  EXPECT_THROW(minimize(MinimizerKind::Newton, bare, z, o), Error);
}

// Two global penalties (volume and area difference, each with a rank-one Hessian part): Newton
// takes both into its preconditioner (Woodbury) and reaches the minimum L-BFGS finds.
TEST(Newton, TwoGlobalPenaltiesReachTheSameMinimum) {
  const Membrane m = make_sphere_with_count(122, 3.0);
  ModelParameters p = sphere_params(0.8);
  p.morphology.area_difference = {50.0, 1.05};
  const EnergyModel model = build_energy_model(m, p);
  int globals = 0;
  for (std::size_t t = 0; t < model.num_terms(); ++t) globals += model.term(t).is_global() ? 1 : 0;
  ASSERT_EQ(globals, 2);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  Eigen::VectorXd x = m.positions;
  for (Eigen::Index i = 0; i < x.size(); ++i) x[i] += u(rng);
  MinimizerOptions o;
  o.force_tolerance = 1e-8;
  o.max_iterations = 200000;
  Eigen::VectorXd a = x, b = x;
  const MinimizerSummary sn = minimize(MinimizerKind::Newton, model, a, o);
  const MinimizerSummary sl = minimize(MinimizerKind::Lbfgs, model, b, o);
  ASSERT_TRUE(sn.converged()) << sn.message;
  ASSERT_TRUE(sl.converged()) << sl.message;
  EXPECT_NEAR(sn.energy, sl.energy, 1e-6 * std::abs(sl.energy));
}

}  // namespace
}  // namespace erythro

namespace erythro {
namespace {

// A deflating sphere (R_V 0.7) from a jittered start, to a tight tolerance.
struct Deflation {
  Membrane m = make_sphere_with_count(122, 3.0);
  EnergyModel model = build_energy_model(m, sphere_params(0.7));
  Eigen::VectorXd x = m.positions;
  Deflation() {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-0.05, 0.05);
    for (Eigen::Index i = 0; i < x.size(); ++i) x[i] += u(rng);
  }
};

// lbfgs-newton: L-BFGS to the switch tolerance, then Newton. It is that composition exactly (the
// same iterates bit for bit); both phases are named in the message, their iterations and
// evaluations summed, Newton's factorisations counted; the progress reports number on across the
// phases and state the run's tolerance, as the summary does.
TEST(LbfgsNewton, IsLbfgsToTheSwitchThenNewton) {
  Deflation d;
  MinimizerOptions o;
  o.force_tolerance = 1e-9;
  o.callback_every = 1;
  std::vector<long> seen;
  std::vector<double> tolerances;
  o.callback = [&](const MinimizerProgress& p) {
    seen.push_back(p.iteration);
    tolerances.push_back(p.force_tolerance);
    return true;
  };
  Eigen::VectorXd a = d.x, b = d.x;
  const MinimizerSummary s = minimize(MinimizerKind::LbfgsNewton, d.model, a, o);
  ASSERT_TRUE(s.converged()) << s.message;
  EXPECT_EQ(s.kind, MinimizerKind::LbfgsNewton);
  EXPECT_LT(s.max_force, s.force_tolerance_abs);
  EXPECT_NEAR(s.force_tolerance_abs, 1e-9 * d.model.force_scale(), 1e-12 * s.force_tolerance_abs);
  EXPECT_NE(s.message.find("lbfgs "), std::string::npos) << s.message;
  EXPECT_NE(s.message.find(", newton "), std::string::npos) << s.message;
  EXPECT_GE(s.factorisations, 1);
  EXPECT_GE(s.evaluations, s.iterations);
  ASSERT_FALSE(seen.empty());
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
  EXPECT_LE(seen.back(), s.iterations);
  for (double t : tolerances) ASSERT_EQ(t, s.force_tolerance_abs);

  // The composition by hand: L-BFGS to the switch tolerance (not yet the run's: Newton has work to
  // do), then Newton to the run's.
  MinimizerOptions first = o, second = o;
  first.callback = second.callback = nullptr;
  first.force_tolerance = o.newton_switch_tolerance;
  const MinimizerSummary l = minimize(MinimizerKind::Lbfgs, d.model, b, first);
  ASSERT_TRUE(l.converged()) << l.message;
  EXPECT_GT(l.max_force, s.force_tolerance_abs);
  const MinimizerSummary n = minimize(MinimizerKind::Newton, d.model, b, second);
  ASSERT_TRUE(n.converged()) << n.message;
  EXPECT_EQ(s.iterations, l.iterations + n.iterations);
  EXPECT_EQ(s.evaluations, l.evaluations + n.evaluations);
  EXPECT_EQ(s.factorisations, n.factorisations);
  EXPECT_EQ(s.energy, n.energy);
  EXPECT_EQ((a - b).cwiseAbs().maxCoeff(), 0.0);
}

// A run's tolerance at or above the switch tolerance: L-BFGS alone, no Newton phase.
TEST(LbfgsNewton, IsLbfgsAloneWhenTheToleranceIsLooserThanTheSwitch) {
  Deflation d;
  MinimizerOptions o;
  o.force_tolerance = 1e-3;
  o.newton_switch_tolerance = 1e-4;
  Eigen::VectorXd a = d.x, b = d.x;
  const MinimizerSummary s = minimize(MinimizerKind::LbfgsNewton, d.model, a, o);
  const MinimizerSummary l = minimize(MinimizerKind::Lbfgs, d.model, b, o);
  ASSERT_TRUE(s.converged()) << s.message;
  EXPECT_EQ(s.message.find("newton"), std::string::npos) << s.message;
  EXPECT_EQ(s.factorisations, 0);
  EXPECT_EQ(s.iterations, l.iterations);
  EXPECT_EQ((a - b).cwiseAbs().maxCoeff(), 0.0);
}

// A Newton phase that stops short (here made to stagnate: handed over far from the minimum, steps
// capped at 1e-7 um, a window of one step) is finished by L-BFGS, to the run's tolerance.
TEST(LbfgsNewton, LbfgsFinishesANewtonPhaseThatStopsShort) {
  Deflation d;
  MinimizerOptions o;
  o.force_tolerance = 1e-7;
  o.newton_switch_tolerance = 1;
  o.newton_max_displacement_um = 1e-7;
  o.newton_stagnation_window = 1;
  const MinimizerSummary s = minimize(MinimizerKind::LbfgsNewton, d.model, d.x, o);
  ASSERT_TRUE(s.converged()) << s.message;
  const std::size_t newton = s.message.find(", newton "), after = s.message.find(", lbfgs ");
  ASSERT_NE(newton, std::string::npos) << s.message;
  ASSERT_NE(after, std::string::npos) << s.message;
  EXPECT_LT(newton, after) << s.message;
}

// The iteration limit holds over the phases together: a limit that ends the L-BFGS phase as it
// reaches the switch tolerance starts no Newton phase (and is not convergence); one more
// iteration goes to Newton, never past the limit.
TEST(LbfgsNewton, IterationLimitCoversBothPhases) {
  Deflation d;
  MinimizerOptions loose;
  loose.newton_switch_tolerance = 1e-4;
  loose.force_tolerance = loose.newton_switch_tolerance;
  Eigen::VectorXd y = d.x;
  const MinimizerSummary l = minimize(MinimizerKind::Lbfgs, d.model, y, loose);
  ASSERT_TRUE(l.converged()) << l.message;
  for (const long extra : {0L, 1L}) {
    MinimizerOptions o;
    o.force_tolerance = 1e-12;  // beyond one Newton step from the switch's 1e-4
    o.max_iterations = l.iterations + extra;
    Eigen::VectorXd x = d.x;
    const MinimizerSummary s = minimize(MinimizerKind::LbfgsNewton, d.model, x, o);
    EXPECT_EQ(s.termination, Termination::MaxIterations) << extra << ": " << s.message;
    EXPECT_LE(s.iterations, o.max_iterations) << extra << ": " << s.message;
    EXPECT_EQ(s.message.find(", newton ") != std::string::npos, extra > 0) << extra << ": " << s.message;
    EXPECT_NEAR(s.force_tolerance_abs, 1e-12 * d.model.force_scale(), 1e-12 * s.force_tolerance_abs);
  }
}

}  // namespace
}  // namespace erythro
