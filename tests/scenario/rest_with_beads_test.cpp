#include "erythro/scenario/rest_with_beads.hpp"

#include <cmath>
#include <functional>
#include <string>

#include <gtest/gtest.h>

#include "erythro/core/error.hpp"

namespace erythro {
namespace {

// A solver with a load L(S) given in closed form (no membrane): each call is one "minimisation".
// The state's x holds the separation it came from, to check that each solve starts from the
// state the search chose.
struct Synthetic {
  explicit Synthetic(std::function<double(double)> l, double through = -1e300) : load(std::move(l)), through_cell_below(through) {}
  std::function<double(double)> load;
  double through_cell_below;           // separations below this throw, as a bead through the cell
  double diverge_below = -1e300;       // minimisations below this separation diverge
  int calls = 0;
  std::vector<double> from_separations;
  BeadRestSolver solver() {
    return [this](double s, const BeadRestState& from) {
      if (s < through_cell_below) throw InputError("rest with beads", std::to_string(s), "a bead outside the cell");
      ++calls;
      from_separations.push_back(from.point.separation_um);
      EXPECT_EQ(from.x.size(), 1);
      if (from.x.size() == 1) {
        EXPECT_EQ(from.x[0], from.point.separation_um);  // a state of the search, not a copy of another
      }
      BeadRestState st;
      st.point.separation_um = s;
      st.point.load_pN = load(s);
      st.point.energy = s * s;
      st.point.converged = true;
      st.x = Eigen::VectorXd::Constant(1, s);
      st.summary.termination = s < diverge_below ? Termination::Diverged : Termination::Converged;
      return st;
    };
  }
};

BeadRestState touching(double s0) {
  BeadRestState st;
  st.point.separation_um = s0;
  st.x = Eigen::VectorXd::Constant(1, s0);
  return st;
}

TEST(RestWithBeads, LinearLoadIsSolvedByTheFirstSecantStep) {
  // L = 40 pN/um (S - 11.3): a stretched start (L > 0 at 12), so the search steps inwards; the
  // first secant through two points of a line lands on the root.
  Synthetic f([](double s) { return 40 * (s - 11.3); });
  RestSearchOptions o;
  o.curve_points = 0;
  const RestSearchResult r = find_rest_with_beads(touching(12.0), f.solver(), o);
  EXPECT_TRUE(r.found);
  EXPECT_TRUE(r.failure.empty());
  EXPECT_NEAR(r.best.point.separation_um, 11.3, 1e-9);
  EXPECT_LE(std::abs(r.best.point.load_pN), o.load_tolerance_pN);
  EXPECT_EQ(r.minimisations, 3);  // 12, 11.9, then the root
  EXPECT_EQ(f.from_separations[1], 12.0);  // the second point starts from the first
  EXPECT_EQ(r.curve.size(), 3u);
}

TEST(RestWithBeads, NonlinearLoadConvergesToTheToleranceAndCurveIsSortedWithPointsEitherSide) {
  // A compressed start (L < 0): outwards; L = 25 tanh(S - 9.2) + 3 (S - 9.2)^3, root at 9.2.
  Synthetic f([](double s) { return 25 * std::tanh(s - 9.2) + 3 * std::pow(s - 9.2, 3); });
  RestSearchOptions o;
  o.curve_points = 2;
  o.load_tolerance_pN = 1e-6;
  const RestSearchResult r = find_rest_with_beads(touching(8.6), f.solver(), o);
  ASSERT_TRUE(r.found) << r.failure;
  EXPECT_NEAR(r.best.point.separation_um, 9.2, 1e-6 / 25 * 1.01);
  EXPECT_EQ(r.curve_minimisations, 4);
  EXPECT_EQ(static_cast<int>(r.curve.size()), r.minimisations);
  EXPECT_EQ(f.calls, r.minimisations);
  for (std::size_t i = 1; i < r.curve.size(); ++i) EXPECT_LE(r.curve[i - 1].separation_um, r.curve[i].separation_um);
  // The curve points: 9.2 -+ 0.1, 0.2 (each from its neighbour).
  int near = 0;
  for (const auto& p : r.curve)
    for (const double d : {-0.2, -0.1, 0.1, 0.2}) near += std::abs(p.separation_um - (r.best.point.separation_um + d)) < 1e-12;
  EXPECT_EQ(near, 4);
}

TEST(RestWithBeads, ALoadThatNeverChangesSignGivesUpAndKeepsTheTouchingState) {
  // The cell pulls the beads in at every separation (a positive minimum of 2 pN, seen for T6.1 with
  // k_B x 3): no unloaded state.
  Synthetic f([](double s) { return 2 + (s - 10) * (s - 10); });
  const RestSearchResult r = find_rest_with_beads(touching(12.0), f.solver());
  EXPECT_FALSE(r.found);
  EXPECT_FALSE(r.bracketed);
  EXPECT_NE(r.failure.find("the load did not change sign"), std::string::npos) << r.failure;
  EXPECT_EQ(r.best.point.separation_um, 12.0);
  EXPECT_EQ(r.curve_minimisations, 0);
  EXPECT_EQ(r.minimisations, 2 + RestSearchOptions{}.max_unbracketed);
}

TEST(RestWithBeads, ALoadThatJumpsAcrossZeroIsReportedAsSuch) {
  Synthetic f([](double s) { return s > 10.5 ? 5.0 : -5.0; });
  RestSearchOptions o;
  o.max_minimisations = 100;  // the bracket shrinks by 2/3 per step here: ~37 steps to 1e-7 um
  const RestSearchResult r = find_rest_with_beads(touching(11.0), f.solver(), o);
  EXPECT_FALSE(r.found);
  EXPECT_TRUE(r.bracketed);
  EXPECT_NE(r.failure.find("the load jumps from 5 to -5 pN at 10.5000"), std::string::npos) << r.failure;
}

TEST(RestWithBeads, ASeparationThatCannotBeTakenEndsTheSearchWithWhy) {
  // Root at 9 but beads would pass through the cell below 10.6.
  Synthetic f([](double s) { return 3 * (s - 9); }, 10.6);
  const RestSearchResult r = find_rest_with_beads(touching(11.0), f.solver());
  EXPECT_FALSE(r.found);
  EXPECT_NE(r.failure.find("would put a bead through the cell"), std::string::npos) << r.failure;
  EXPECT_NE(r.failure.find("positive (the cell pulls the beads in)"), std::string::npos) << r.failure;
}

TEST(RestWithBeads, AnInputErrorAtTheFirstPointsPropagates) {
  Synthetic f([](double s) { return s; }, 100.0);
  EXPECT_THROW(find_rest_with_beads(touching(12.0), f.solver()), InputError);
}

TEST(RestWithBeads, ADivergedMinimisationStopsTheSearchAndIsNoRest) {
  Synthetic f([](double s) { return 40 * (s - 11.3); });
  f.diverge_below = 11.95;  // the second point, 11.9
  const RestSearchResult r = find_rest_with_beads(touching(12.0), f.solver());
  EXPECT_TRUE(r.diverged);
  EXPECT_FALSE(r.found);
  EXPECT_EQ(r.minimisations, 2);
  EXPECT_NE(r.failure.find("11.9000 um diverged"), std::string::npos) << r.failure;
}

TEST(RestWithBeads, GivesUpAfterTheMinimisationLimitWhenBracketed) {
  // A root the secant steps approach only slowly: L = sign(S - 10) |S - 10|^0.1.
  Synthetic f([](double s) { return (s > 10 ? 1.0 : -1.0) * std::pow(std::abs(s - 10), 0.1); });
  RestSearchOptions o;
  o.max_minimisations = 5;
  o.load_tolerance_pN = 1e-9;
  const RestSearchResult r = find_rest_with_beads(touching(10.4), f.solver(), o);
  EXPECT_FALSE(r.found);
  EXPECT_TRUE(r.bracketed);
  EXPECT_NE(r.failure.find("did not fall below the tolerance"), std::string::npos) << r.failure;
  EXPECT_EQ(r.minimisations, 2 + 5);
  // Not found but bracketed: the best is the point of least |load|, not the touching state.
  for (const auto& p : r.curve) EXPECT_GE(std::abs(p.load_pN), std::abs(r.best.point.load_pN));
}

TEST(RestWithBeads, RefusesBadOptionsByName) {
  Synthetic f([](double s) { return s; });
  auto refused = [&](RestSearchOptions o, const std::string& field) {
    try {
      find_rest_with_beads(touching(12.0), f.solver(), o);
      ADD_FAILURE() << field << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  RestSearchOptions o;
  o.scan_step_um = 0;
  refused(o, "rest scan step");
  o = {};
  o.load_tolerance_pN = std::nan("");
  refused(o, "rest load tolerance");
  o = {};
  o.curve_points = -1;
  refused(o, "rest curve points");
  o = {};
  o.max_minimisations = 0;
  refused(o, "rest search minimisations");
  EXPECT_EQ(f.calls, 0);
}

}  // namespace
}  // namespace erythro
