#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/input_error.hpp"

#include "energy/test_shapes.hpp"
#include "erythro/core/error.hpp"
#include "erythro/energy/area_difference_terms.hpp"
#include "support/gradient_check.hpp"

namespace erythro {
namespace {

using testing_support::as_fn;
using testing_support::check_gradient;
using testing_support::cs;
using testing_support::lobed_ring;
using testing_support::ms;
using testing_support::random_values;
using testing_support::rigid_balance;
using Section = RingLeafletDifference::Section;


// Perimeter difference of links first..first+links-1 by explicit construction of the two miter
// offset polygons: each link's line shifted by +-d0 along its outward normal, consecutive lines
// intersected, each offset segment measured along its link. Independent of the tan(phi/2) form.
double miter_offset_difference(const Eigen::VectorXd& x, int n, int first, int links, double d0) {
  auto pt = [&](int i) { return Eigen::Vector2d(x[2 * ((i % n + n) % n)], x[2 * ((i % n + n) % n) + 1]); };
  auto dir = [&](int j) { return Eigen::Vector2d((pt(j + 1) - pt(j)).normalized()); };
  auto out_normal = [&](int j) { const Eigen::Vector2d u = dir(j); return Eigen::Vector2d(u.y(), -u.x()); };  // CCW ring
  // Vertex i of the offset polygon on side s (+1 outer, -1 inner): lines of links i-1 and i.
  auto vertex = [&](int i, double s) {
    const Eigen::Vector2d a = pt(i) + s * d0 * out_normal(i - 1), b = pt(i) + s * d0 * out_normal(i);
    Eigen::Matrix2d m;
    m.col(0) = dir(i - 1);
    m.col(1) = -dir(i);
    const Eigen::Vector2d ts = m.lu().solve(b - a);
    return Eigen::Vector2d(a + ts[0] * dir(i - 1));
  };
  double diff = 0;
  for (int j = first; j < first + links; ++j)
    for (double s : {1.0, -1.0}) diff += s * (vertex(j + 1, s) - vertex(j, s)).dot(dir(j));
  return diff;
}

TEST(RingLeafletDifference, RegularPolygonWholeRingClosedForm) {
  // Every turning angle is 2 pi/N: dP = 4 N d0 tan(pi/N) (-> 4 pi d0, the circle's 2 pi (r+d0) - 2 pi (r-d0)).
  for (int n : {6, 20, 64}) {
    const Membrane m = make_ring(n, 3.0);
    const double d0 = 0.02, expected = 4 * n * d0 * std::tan(M_PI / n);
    for (int first : {0, 5, -1})
      EXPECT_NEAR(RingLeafletDifference::section_difference(cs(m.positions), n, Section{first, n}, d0), expected,
                  1e-14 * expected)
          << "n " << n << " first " << first;
  }
}

TEST(RingLeafletDifference, RegularPolygonSectionClosedForm) {
  const int n = 24;
  const double d0 = 0.05;
  const Membrane m = make_ring(n, 2.0);
  for (int k : {1, 2, 7, 23, 24})
    for (int first : {0, 3, 20, -2}) {
      const double expected = 4 * k * d0 * std::tan(M_PI / n);
      EXPECT_NEAR(RingLeafletDifference::section_difference(cs(m.positions), n, Section{first, k}, d0), expected,
                  1e-14 * expected)
          << "k " << k << " first " << first;
    }
}

TEST(RingLeafletDifference, MatchesExplicitMiterOffsetOnAnIrregularRing) {
  // Convex and concave turns, sections crossing link 0: the tan form equals the constructed offsets.
  const int n = 64;
  const Membrane m = lobed_ring(n, 3.0, 0.05, 4);
  const double d0 = 0.01;
  int negative = 0;
  for (const Section s : {Section{0, n}, Section{6, 4}, Section{60, 9}, Section{30, 1}, Section{5, 20}}) {
    const double expected = miter_offset_difference(m.positions, n, s.first_link, s.links, d0);
    negative += expected < 0;
    EXPECT_NEAR(RingLeafletDifference::section_difference(cs(m.positions), n, s, d0), expected, 1e-12)
        << s.first_link << "+" << s.links;
  }
  EXPECT_GT(negative, 0);  // the concave run between two lobes has dP < 0
}

TEST(RingLeafletDifference, EnergyClosedFormOnRegularPolygon) {
  const int n = 30;
  const double d0 = 0.03, k = 2.5;
  const Membrane m = make_ring(n, 3.0);
  const double dp_all = 4 * n * d0 * std::tan(M_PI / n), dp_ten = 4 * 10 * d0 * std::tan(M_PI / n);
  // At the relaxed differences the energy vanishes, with zero gradient.
  const RingLeafletDifference relaxed(n, {{0, n}, {7, 10}}, d0, k, {dp_all, dp_ten}, 0.6);
  Eigen::VectorXd g = Eigen::VectorXd::Zero(2 * n);
  EXPECT_NEAR(relaxed.evaluate(cs(m.positions), ms(g)), 0.0, 1e-25);
  EXPECT_LT(g.cwiseAbs().maxCoeff(), 1e-11);
  // dP_ref = 0.8 dP and 1.25 dP: E = k/2 (0.25^2 + 0.2^2).
  const RingLeafletDifference strained(n, {{0, n}, {7, 10}}, d0, k, {0.8 * dp_all, 1.25 * dp_ten}, 0.6);
  EXPECT_NEAR(strained.evaluate(cs(m.positions), {}), 0.5 * k * (0.0625 + 0.04), 1e-13);
}

std::vector<Section> test_sections(int n) {
  std::vector<Section> s = evenly_spaced_sections(n, 4, n / 6);
  s.push_back({n - 4, n});  // the whole ring, starting past link 0
  s.push_back({-5, 9});     // across link 0
  return s;
}

TEST(RingLeafletDifference, GradientMatchesFiniteDifferences) {
  // Same step and bound as the other ring terms (RingTerms.GradientsMatchFiniteDifferences):
  // h = 1e-6 um against links of ~0.3 um gives a truncation error ~ (h/l)^2 ~ 1e-11 and a
  // rounding error ~ 1e-16 E / h, both far below 1e-6 of the largest gradient component.
  const int n = 64;
  const double d0 = 0.02;
  for (unsigned seed : {1u, 2u, 3u}) {
    const Membrane m = lobed_ring(n, 3.0, 0.05, seed);
    const std::vector<Section> secs = test_sections(n);
    std::vector<double> ref = random_values(static_cast<int>(secs.size()), 0.6, 1.4, seed + 5);
    for (std::size_t s = 0; s < secs.size(); ++s) ref[s] *= 4 * secs[s].links * d0 * std::tan(M_PI / n);  // circle value
    const RingLeafletDifference t(n, secs, d0, 3.0, ref, 0.3);
    const auto r = check_gradient(as_fn(t), m.positions, 1e-6);
    EXPECT_LT(r.relative(), 1e-6) << "seed " << seed << " abs err " << r.max_abs_error;
    EXPECT_GT(r.max_abs_grad, 0.0);
    std::printf("[ measured ] RingLeafletDifference FD seed %u: relative error %.3g\n", seed, r.relative());
  }
}

TEST(RingLeafletDifference, RigidMotionsGiveZeroNetForceAndTorque) {
  const int n = 48;
  const double d0 = 0.02;
  const Membrane m = lobed_ring(n, 3.0, 0.05, 7);
  const std::vector<Section> secs = test_sections(n);
  std::vector<double> ref(secs.size());
  for (std::size_t s = 0; s < secs.size(); ++s) ref[s] = 0.7 * 4 * secs[s].links * d0 * std::tan(M_PI / n);
  const RingLeafletDifference t(n, secs, d0, 3.0, ref, 0.3);
  Eigen::VectorXd g = Eigen::VectorXd::Zero(2 * n);
  const double e0 = t.evaluate(cs(m.positions), ms(g));
  EXPECT_GT(e0, 0.0);
  const auto bal = rigid_balance(2, m.positions, g);
  EXPECT_LT(bal.net_force_rel, 1e-12);
  EXPECT_LT(bal.net_torque_rel, 1e-12);
  Eigen::VectorXd y(2 * n);
  const double c = std::cos(0.7), sn = std::sin(0.7);
  for (int i = 0; i < n; ++i) {
    y[2 * i] = c * m.positions[2 * i] - sn * m.positions[2 * i + 1] + 1.3;
    y[2 * i + 1] = sn * m.positions[2 * i] + c * m.positions[2 * i + 1] - 0.4;
  }
  EXPECT_NEAR(t.evaluate(cs(y), {}), e0, 1e-10 * std::max(1.0, e0));
}

TEST(RingLeafletDifference, IsAGlobalStiffPenalty) {
  const RingLeafletDifference t(10, {{0, 10}}, 0.02, 1.0, {0.25}, 0.3);
  EXPECT_EQ(t.name(), "leaflet_difference");
  EXPECT_EQ(t.symbol(), "E_d");
  EXPECT_TRUE(t.is_global());
  EXPECT_EQ(t.characteristic_force(), 0.0);
}

TEST(RingLeafletDifference, EvenlySpacedSectionsStartAtRoundedMultiples) {
  // round(k 64 / 5) = round(0, 12.8, 25.6, 38.4, 51.2) = 0, 13, 26, 38, 51.
  const auto s = evenly_spaced_sections(64, 5, 12);
  ASSERT_EQ(s.size(), 5u);
  const int expected[] = {0, 13, 26, 38, 51};
  for (int k = 0; k < 5; ++k) {
    EXPECT_EQ(s[static_cast<std::size_t>(k)].first_link, expected[k]);
    EXPECT_EQ(s[static_cast<std::size_t>(k)].links, 12);
  }
  // The largest allowed sections never share a link, for any N and count.
  for (int n = 3; n <= 40; ++n)
    for (int count = 1; count <= n; ++count) {
      const int links = n / count;
      std::vector<int> cover(static_cast<std::size_t>(n), 0);
      for (const Section& sec : evenly_spaced_sections(n, count, links))
        for (int j = 0; j < sec.links; ++j) cover[static_cast<std::size_t>((sec.first_link + j) % n)]++;
      for (int c : cover) ASSERT_LE(c, 1) << "n " << n << " count " << count;
    }
}

TEST(RingLeafletDifference, BadInputIsRefusedNamingTheField) {
  const std::vector<Section> one{{0, 10}};
  auto make = [](int n, std::vector<Section> s, double d0, double k, std::vector<double> ref) {
    return [=] { RingLeafletDifference(n, s, d0, k, ref, 0.3); };
  };
  EXPECT_EQ(erythro::test::input_error_field(make(10, one, 0.0, 1.0, {0.2})), "d0");
  EXPECT_EQ(erythro::test::input_error_field(make(10, one, -0.1, 1.0, {0.2})), "d0");
  EXPECT_EQ(erythro::test::input_error_field(make(10, one, NAN, 1.0, {0.2})), "d0");
  EXPECT_EQ(erythro::test::input_error_field(make(10, one, 0.02, -1.0, {0.2})), "k_d");
  EXPECT_EQ(erythro::test::input_error_field(make(10, one, 0.02, 1.0, {0.0})), "dp_ref[0]");
  EXPECT_EQ(erythro::test::input_error_field(make(10, {{0, 3}, {5, 2}}, 0.02, 1.0, {0.2, -0.1})), "dp_ref[1]");
  EXPECT_EQ(erythro::test::input_error_field(make(10, one, 0.02, 1.0, {0.2, 0.3})), "dp_ref");
  EXPECT_EQ(erythro::test::input_error_field(make(10, {}, 0.02, 1.0, {})), "sections");
  EXPECT_EQ(erythro::test::input_error_field(make(10, {{0, 0}}, 0.02, 1.0, {0.2})), "section 0 links");
  EXPECT_EQ(erythro::test::input_error_field(make(10, {{0, 3}, {2, 11}}, 0.02, 1.0, {0.2, 0.2})), "section 1 links");
  EXPECT_EQ(erythro::test::input_error_field(make(2, {{0, 1}}, 0.02, 1.0, {0.2})), "n");
  EXPECT_EQ(erythro::test::input_error_field(make(10, one, 0.02, 0.0, {0.2})), "(no InputError thrown)");  // k_d = 0 switches it off
  EXPECT_EQ(erythro::test::input_error_field([] { evenly_spaced_sections(20, 0, 3); }), "section count");
  EXPECT_EQ(erythro::test::input_error_field([] { evenly_spaced_sections(20, 4, 0); }), "section links");
  EXPECT_EQ(erythro::test::input_error_field([] { evenly_spaced_sections(20, 4, 6); }), "section links");  // 24 > 20: overlap
  EXPECT_EQ(erythro::test::input_error_field([] { evenly_spaced_sections(20, 4, 5); }), "(no InputError thrown)");          // 20 = 20: touching
  EXPECT_EQ(erythro::test::input_error_field([] { evenly_spaced_sections(2, 1, 1); }), "n");
}

}  // namespace
}  // namespace erythro
