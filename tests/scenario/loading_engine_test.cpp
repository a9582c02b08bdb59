#include "erythro/scenario/loading_engine.hpp"

#include <cmath>
#include <memory>
#include <span>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "erythro/config/presets.hpp"
#include "erythro/contact/contact_stiffness.hpp"
#include "erythro/energy/build_energy_model.hpp"
#include "erythro/mesh/generators.hpp"

namespace erythro {
namespace {

// A load for the tests: particle `i` tethered by a spring of stiffness k (pN/um) to a target
// point the test moves: E = k/2 |x_i - target|^2.
class Tether final : public EnergyTerm {
 public:
  Tether(int dim, int i, double k) : dim_(dim), i_(i), k_(k), target_(dim, 0.0) {}
  std::string_view name() const override { return "tether"; }
  std::string_view symbol() const override { return "E_t"; }
  double evaluate(std::span<const double> x, std::span<double> grad) const override {
    double e = 0;
    for (int c = 0; c < dim_; ++c) {
      const double d = x[dim_ * i_ + c] - target_[c];
      e += 0.5 * k_ * d * d;
      if (!grad.empty()) grad[dim_ * i_ + c] += k_ * d;
    }
    return e;
  }
  double characteristic_force() const override { return 0; }
  void set_target(std::vector<double> t) { target_ = std::move(t); }
  const std::vector<double>& target() const { return target_; }

 private:
  int dim_, i_;
  double k_;
  std::vector<double> target_;
};

struct Ring {
  ModelParameters params;
  Membrane membrane;
};
Ring ring() {
  Ring r;
  r.params = find_preset("T3.2").params;
  r.params.n = 24;
  r.params.reduction = 1.0;  // the circle's own area: the ring stays near it
  r.membrane = make_ring(r.params.n, r.params.radius_um);
  return r;
}

std::vector<unsigned char> first_particles_held(int n, int held) {
  std::vector<unsigned char> h(static_cast<std::size_t>(n), 0);
  for (int i = 0; i < held; ++i) h[static_cast<std::size_t>(i)] = 1;
  return h;
}

TEST(LoadingEngine, CellEnergiesAddTheHeldInteractionsBackExactlyAsTheFullModelHasThem) {
  const Ring c = ring();
  const std::vector<unsigned char> held = first_particles_held(24, 6);
  LoadingEngine engine(c.membrane, c.params, held);
  Tether& t = engine.add(std::make_unique<Tether>(2, 12, 50.0));
  const double r = c.params.radius_um;
  t.set_target({-1.3 * r, 0.0});  // particle 12 sits at (-r, 0): pulled outwards
  Eigen::VectorXd x = c.membrane.positions;
  const MinimizerSummary s = engine.minimize(x);
  ASSERT_TRUE(s.converged()) << s.message;
  for (int i = 0; i < 12; ++i) EXPECT_EQ(x[i], c.membrane.positions[i]) << i;  // particles 0-5 held

  // The whole model, frozen interactions included, at the minimised state.
  EnergyModel full = build_energy_model(c.membrane, c.params);
  auto tether = std::make_unique<Tether>(2, 12, 50.0);
  tether->set_target(t.target());
  full.add(std::move(tether));
  std::vector<double> e_full(full.num_terms());
  full.evaluate({x.data(), static_cast<std::size_t>(x.size())}, {}, e_full);
  const std::vector<double> e = engine.cell_term_energy(s);
  ASSERT_EQ(e.size(), e_full.size());
  ASSERT_EQ(engine.term_names().back(), "tether");
  for (std::size_t k = 0; k < e.size(); ++k) EXPECT_NEAR(e[k], e_full[k], 1e-9 * std::abs(e_full[k]) + 1e-15) << engine.term_names()[k];
  // The held ring's bending (its angles are the polygon's, not alpha0) is a constant the
  // minimised model leaves out.
  EXPECT_GT(engine.held_energy(), 0);
  const double e_total = full.evaluate({x.data(), static_cast<std::size_t>(x.size())}, {});
  EXPECT_NEAR(s.energy + engine.held_energy(), e_total, 1e-9 * std::abs(e_total));
  EXPECT_NEAR(engine.cell_energy(s), e_total, 1e-9 * std::abs(e_total));
}

TEST(LoadingEngine, WithoutHeldParticlesTheEnergiesAreTheSummarys) {
  const Ring c = ring();
  LoadingEngine engine(c.membrane, c.params);
  Eigen::VectorXd x = c.membrane.positions;
  const MinimizerSummary s = engine.minimize(x);
  EXPECT_EQ(engine.cell_term_energy(s), s.term_energy);
  EXPECT_EQ(engine.held_energy(), 0.0);
  EXPECT_EQ(engine.model().num_fixed(), 0);
}

TEST(LoadingEngine, ContactStiffnessIsTheGivenValueOrTheDefaultRuleWithTheGivenFactor) {
  const Ring c = ring();
  const LoadingEngine engine(c.membrane, c.params);
  EXPECT_EQ(engine.contact_stiffness({123.0, 7.0}, 1000), 123.0);
  EXPECT_EQ(engine.contact_stiffness({0, 0}, 1000), default_contact_stiffness(c.params, c.membrane, 1000));
  EXPECT_EQ(engine.contact_stiffness({0, 5}, 1000), default_contact_stiffness(c.params, c.membrane, 5));
  EXPECT_NE(default_contact_stiffness(c.params, c.membrane, 5), default_contact_stiffness(c.params, c.membrane, 1000));
}

TEST(LoadingEngine, ForceToleranceIsRelativeToTheBendingForceUnlessAScaleIsGiven) {
  const Ring c = ring();
  LoadingEngine engine(c.membrane, c.params);
  double bending = 0;
  for (std::size_t t = 0; t < engine.model().num_terms(); ++t)
    if (engine.model().term(t).name() == "bending") bending = engine.model().term(t).characteristic_force();
  ASSERT_GT(bending, 0);
  EXPECT_EQ(engine.minimizer_options().force_scale_pN, bending);
  EXPECT_TRUE(engine.minimizer_options().newton_cache);
  MinimizerOptions o;
  o.force_scale_pN = 2.5;
  engine.set_minimizer(MinimizerKind::Lbfgs, o);
  EXPECT_EQ(engine.minimizer_options().force_scale_pN, 2.5);
  EXPECT_EQ(engine.minimizer(), MinimizerKind::Lbfgs);
}

// A sweep pulling particle 12 outwards step by step, recording what the hooks see.
struct PullSweep {
  Ring c = ring();
  LoadingEngine engine{c.membrane, c.params, first_particles_held(24, 3)};
  Tether* tether = &engine.add(std::make_unique<Tether>(2, 12, 50.0));
  std::string log;
  std::vector<double> pulled_x;  // particle 12's x after each step
  LoadingEngine::Sweep sweep(int stop_after = -1, int nan_at = -1) {
    LoadingEngine::Sweep s;
    s.values = {0.0, 0.1, 0.2, 0.3, 0.4};
    s.place = [this, nan_at](std::size_t k) {
      log += fmt::format("P{}", k);
      const double r = c.params.radius_um;
      tether->set_target({static_cast<int>(k) == nan_at ? std::nan("") : -r - 0.1 * static_cast<double>(k + 1), 0.0});
    };
    s.admit = [this](Eigen::VectorXd&) { log += "A"; };
    s.predict = [this](double from, double to, Eigen::VectorXd&) { log += fmt::format("p{}", std::lround((to - from) * 10)); };
    s.measure = [this, stop_after](std::size_t k, const Eigen::VectorXd& x, const MinimizerSummary& summary) {
      log += fmt::format("M{}{} ", k, summary.converged() ? "c" : "n");
      pulled_x.push_back(x[24]);
      return static_cast<int>(k) != stop_after;
    };
    return s;
  }
};

TEST(LoadingEngine, SweepPlacesAdmitsPredictsMinimisesAndMeasuresEachStepInOrder) {
  PullSweep p;
  Eigen::VectorXd x = p.c.membrane.positions;
  EXPECT_EQ(p.engine.run(p.sweep(), x), 5u);
  // From step 2 on the secant candidate is admitted too (the A after the prediction).
  EXPECT_EQ(p.log, "P0Ap0M0c P1Ap1M1c P2Ap1AM2c P3Ap1AM3c P4Ap1AM4c ");
  EXPECT_TRUE(p.engine.all_converged());
  EXPECT_FALSE(p.engine.diverged());
  EXPECT_GT(p.engine.evaluations(), 0);
  // Each step pulled further: the tethered particle moves out monotonically, towards its target.
  for (std::size_t k = 1; k < p.pulled_x.size(); ++k) EXPECT_LT(p.pulled_x[k], p.pulled_x[k - 1]);
  EXPECT_EQ(x[24], p.pulled_x.back());  // x is the last step's state
}

TEST(LoadingEngine, SecantPredictorOffSkipsTheCandidateButReachesTheSameStates) {
  PullSweep on, off;
  Eigen::VectorXd x_on = on.c.membrane.positions, x_off = off.c.membrane.positions;
  on.engine.run(on.sweep(), x_on);
  LoadingEngine::Sweep s = off.sweep();
  s.secant_predictor = false;
  off.engine.run(s, x_off);
  EXPECT_EQ(off.log, "P0Ap0M0c P1Ap1M1c P2Ap1M2c P3Ap1M3c P4Ap1M4c ");
  // A warm start only: the minima agree to the minimiser's tolerance (a fraction of an edge).
  EXPECT_LT((x_on - x_off).cwiseAbs().maxCoeff(), 1e-5);
}

TEST(LoadingEngine, SweepStopsWhenMeasureSaysSo) {
  PullSweep p;
  Eigen::VectorXd x = p.c.membrane.positions;
  EXPECT_EQ(p.engine.run(p.sweep(2), x), 3u);
  EXPECT_EQ(p.pulled_x.size(), 3u);
}

TEST(LoadingEngine, SweepStopsAfterADivergedStepAndDoesNotStartAgain) {
  PullSweep p;
  Eigen::VectorXd x = p.c.membrane.positions;
  EXPECT_EQ(p.engine.run(p.sweep(-1, 1), x), 2u);
  EXPECT_TRUE(p.engine.diverged());
  EXPECT_FALSE(p.engine.all_converged());
  EXPECT_EQ(p.log.substr(p.log.size() - 4), "M1n ");
  Eigen::VectorXd y = p.c.membrane.positions;
  EXPECT_EQ(p.engine.run(p.sweep(), y), 0u);  // a diverged engine runs no further sweep
}

}  // namespace
}  // namespace erythro
