#include "erythro/minimize/multilevel.hpp"

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "erythro/config/presets.hpp"
#include "erythro/core/error.hpp"
#include "erythro/energy/build_energy_model.hpp"
#include "erythro/mesh/generators.hpp"
#include "erythro/mesh/prolongate.hpp"
#include "support/input_error.hpp"

namespace erythro {
namespace {

ModelParameters t33(int n) {
  ModelParameters p = find_preset("T3.3").params;
  p.n = n;
  return p;
}

// T3.3's discocyte problem on two levels, as run_rest's coarse-to-fine start builds them: the
// coarse sphere (482 particles by default) minimised from a perturbed start, its shape carried
// onto the fine sphere (1922).
struct TwoLevels {
  int nc, nf;
  Membrane coarse, fine;
  Prolongation transfer;
  explicit TwoLevels(int coarse_n = 482, int fine_n = 1922)
      : nc(coarse_n), nf(fine_n), coarse(make_sphere_with_count(nc, t33(nc).radius_um)),
        fine(make_sphere_with_count(nf, t33(nf).radius_um)) {
    for (int i = 0; i < coarse.num_particles(); ++i)
      coarse.positions.segment<3>(3 * i) *= 1.0 + 1e-3 * std::sin(1.7 * i);  // breaks the sphere's symmetry
    const EnergyModel cm = build_energy_model(coarse, t33(nc));
    const MinimizerSummary s = minimize(MinimizerKind::Lbfgs, cm, coarse.positions, {});
    EXPECT_TRUE(s.converged()) << s.message;
    transfer = make_prolongation(coarse, fine);
    fine.positions = transfer.apply(coarse.positions);
  }
  std::vector<MultilevelLevel> levels() const {
    std::vector<MultilevelLevel> v;
    v.emplace_back(build_energy_model(coarse, t33(nc)), transfer, coarse.positions);
    return v;
  }
};

TEST(MultilevelOptions, RefusesBadValuesNamingTheField) {
  auto field = [](auto set) {
    MultilevelOptions o;
    set(o);
    return test::input_error_field([&] { o.validate(); });
  };
  EXPECT_NO_THROW(MultilevelOptions{}.validate());
  EXPECT_EQ(field([](MultilevelOptions& o) { o.smoothing_iterations = 0; }), "multilevel smoothing_iterations");
  EXPECT_EQ(field([](MultilevelOptions& o) { o.coarse_tolerance = 1.0; }), "multilevel coarse_tolerance");
  EXPECT_EQ(field([](MultilevelOptions& o) { o.coarse_tolerance = 0.0; }), "multilevel coarse_tolerance");
  EXPECT_EQ(field([](MultilevelOptions& o) { o.coarse_max_iterations = 0; }), "multilevel coarse_max_iterations");
  EXPECT_EQ(field([](MultilevelOptions& o) { o.max_cycles = -1; }), "multilevel max_cycles");
}

// The fine level converges to the same resting shape as L-BFGS alone from the same start (both
// to the run's force tolerance: the energies then agree far below the printed digits), in fewer
// of its own iterations: the coarse corrections take the smooth error the fine L-BFGS removes
// slowly. The callback sees the level's cumulative iterations at multiples of callback_every.
TEST(Multilevel, ReachesLbfgsMinimumInFewerFineIterations) {
  const TwoLevels t;
  const EnergyModel fm = build_energy_model(t.fine, t33(1922));
  Eigen::VectorXd plain = t.fine.positions, ml = t.fine.positions;
  const MinimizerSummary a = minimize(MinimizerKind::Lbfgs, fm, plain, {});
  ASSERT_TRUE(a.converged()) << a.message;
  std::vector<MultilevelLevel> levels = t.levels();
  MinimizerOptions o;
  o.callback_every = 40;
  std::vector<long> seen;
  o.callback = [&](const MinimizerProgress& p) {
    seen.push_back(p.iteration);
    return true;
  };
  const MinimizerSummary b = minimize_multilevel(MinimizerKind::Lbfgs, fm, ml, levels, o);
  ASSERT_TRUE(b.converged()) << b.message;
  EXPECT_NE(b.message.find("multilevel: "), std::string::npos) << b.message;
  EXPECT_EQ(b.message.find("multilevel: 0 coarse corrections"), std::string::npos) << b.message;
  EXPECT_LE(b.max_force, b.force_tolerance_abs);
  EXPECT_NEAR(b.energy, a.energy, 1e-7 * std::abs(a.energy));
  EXPECT_LT(b.iterations, a.iterations) << b.message;
  ASSERT_FALSE(seen.empty());
  for (std::size_t i = 0; i < seen.size(); ++i) EXPECT_EQ(seen[i], 40 * static_cast<long>(i + 1));
  EXPECT_LE(seen.back(), b.iterations);
  // The coarse state moved with the corrections (it is where the next correction starts).
  EXPECT_GT((levels.front().x() - t.coarse.positions).norm(), 0.0);
}

// Without coarser levels, or with held particles (a boundary condition the coarse levels do not
// share), it is the level's minimiser alone, iterate for iterate.
TEST(Multilevel, IsTheMinimiserAloneWithoutCoarserLevelsOrWithHeldParticles) {
  const TwoLevels t(122, 482);
  EnergyModel fm = build_energy_model(t.fine, t33(482));
  MinimizerOptions o;
  o.max_iterations = 150;
  std::vector<MultilevelLevel> none;
  Eigen::VectorXd a = t.fine.positions, b = t.fine.positions;
  (void)minimize(MinimizerKind::Lbfgs, fm, a, o);
  (void)minimize_multilevel(MinimizerKind::Lbfgs, fm, b, none, o);
  EXPECT_EQ(a, b);
  std::vector<unsigned char> fixed(482, 0);
  fixed[0] = fixed[100] = 1;
  fm.set_fixed(fixed);
  std::vector<MultilevelLevel> levels = t.levels();
  a = b = t.fine.positions;
  (void)minimize(MinimizerKind::Lbfgs, fm, a, o);
  const MinimizerSummary s = minimize_multilevel(MinimizerKind::Lbfgs, fm, b, levels, o);
  EXPECT_EQ(a, b);
  EXPECT_EQ(s.message.find("multilevel"), std::string::npos);
}

TEST(Multilevel, RefusesLevelsThatDoNotChain) {
  const TwoLevels t(122, 482);
  const EnergyModel coarse_model = build_energy_model(t.coarse, t33(122));
  Eigen::VectorXd x = t.coarse.positions;
  std::vector<MultilevelLevel> levels = t.levels();
  // The 122 model given as the fine one: the level transfers to 482 particles.
  EXPECT_THROW((void)minimize_multilevel(MinimizerKind::Lbfgs, coarse_model, x, levels, {}), Error);
  // A level whose transfer does not start from its own model's particle count.
  EXPECT_THROW(MultilevelLevel(build_energy_model(t.fine, t33(482)), t.transfer, t.fine.positions), Error);
}

}  // namespace
}  // namespace erythro
