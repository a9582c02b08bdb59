#include "erythro/morphology/spicule_regions.hpp"

#include <cmath>
#include <set>

#include <gtest/gtest.h>

#include "support/input_error.hpp"

#include "erythro/core/error.hpp"
#include "erythro/energy/build_energy_model.hpp"
#include "erythro/config/presets.hpp"
#include "erythro/mesh/generators.hpp"

namespace erythro {
namespace {

// Eq. 7.5 is exact for a regular polygon: the internal angle of a regular polygon of side l
// inscribed in a circle of radius r is 2 acos(l / (2 r)) = pi - 2 asin(l / (2 r)).
TEST(SpiculeRegions, Equation75IsTheRegularPolygonAngle) {
  for (int n : {6, 12, 40}) {
    const double r = 0.4, l = 2 * r * std::sin(M_PI / n);
    EXPECT_NEAR(spicule_alpha0_rad(2, l, r), M_PI - 2 * M_PI / n, 1e-12) << n;
  }
  // Eq. 7.7 as printed: 2 acos(sqrt(3) l / (4 r)); at l / r = 0.5 that is 2 acos(0.2165).
  EXPECT_NEAR(spicule_alpha0_rad(3, 0.5, 1.0), 2 * std::acos(std::sqrt(3.0) / 8), 1e-12);
}

TEST(SpiculeRegions, DirectionsAreEvenlySpread) {
  // 12 charges on a sphere settle on an icosahedron: nearest-neighbour angle acos(1/sqrt(5)) = 63.43 deg.
  const auto d = evenly_spread_directions(12);
  ASSERT_EQ(d.size(), 12u);
  double min_angle = 10, max_nn = 0;
  for (std::size_t i = 0; i < d.size(); ++i) {
    double nn = 10;
    EXPECT_NEAR(d[i].norm(), 1.0, 1e-12);
    for (std::size_t j = 0; j < d.size(); ++j)
      if (j != i) nn = std::min(nn, std::acos(std::clamp(d[i].dot(d[j]), -1.0, 1.0)));
    min_angle = std::min(min_angle, nn);
    max_nn = std::max(max_nn, nn);
  }
  EXPECT_NEAR(min_angle, std::acos(1 / std::sqrt(5.0)), 0.01);
  EXPECT_NEAR(max_nn, std::acos(1 / std::sqrt(5.0)), 0.01);
}

// Any count: the closest pair is not much closer than points on a hexagonal lattice of the same
// density would be, d_hex = sqrt(8 pi / (sqrt(3) N)) (the Thomson optimum is ~0.93-0.95 of it).
TEST(SpiculeRegions, ManyDirectionsKeepTheirDistance) {
  for (int count : {3, 7, 17, 30, 50, 100}) {
    const auto d = evenly_spread_directions(count);
    double min_angle = 10;
    for (std::size_t i = 0; i < d.size(); ++i)
      for (std::size_t j = i + 1; j < d.size(); ++j) min_angle = std::min(min_angle, std::acos(std::clamp(d[i].dot(d[j]), -1.0, 1.0)));
    EXPECT_GT(min_angle, 0.85 * std::sqrt(8 * M_PI / (std::sqrt(3.0) * count))) << count;
  }
  EXPECT_NEAR(evenly_spread_directions(3)[0].dot(evenly_spread_directions(3)[1]), -0.5, 1e-3);  // 120 deg apart
}

// Thesis Fig. 7.1: N_web = 1 selects the centre's spokes, N_web = 2 adds the edges of the first
// ring of neighbours.
TEST(SpiculeRegions, WebbingSelectsRingsOfEdges) {
  const Membrane m = make_sphere_with_count(1922, 3.3);
  SpiculeSpec s{1, 0.5, 0, 1};
  const SpiculeRegions one = build_spicule_regions(m, s);
  ASSERT_EQ(one.centres.size(), 1u);
  const int c = one.centres[0];
  const auto& off = m.surface->neighbor_offset();
  const int valence = off[c + 1] - off[c];
  EXPECT_EQ(static_cast<int>(one.interactions[0].size()), valence);
  for (int e : one.interactions[0]) {
    const auto [a, b] = m.surface->edges()[static_cast<std::size_t>(e)];
    EXPECT_TRUE(a == c || b == c);
  }
  s.web_rings = 2;
  const SpiculeRegions two = build_spicule_regions(m, s);
  // Spokes (v) + the ring between the neighbours (v) + the neighbours' other edges, 3 each for
  // valence-6 neighbours: 5 v (30 for a valence-6 centre, 25 for valence 5).
  EXPECT_EQ(static_cast<int>(two.interactions[0].size()), 5 * valence);
}

TEST(SpiculeRegions, Table72SizesFollowEquation76) {
  const Membrane m = make_sphere_with_count(1922, 3.3);
  // l0_avg of the 1922-vertex sphere of radius 3.3 um: N_web = round(L / ((1 + sqrt(3)/2) l0)).
  const SpiculeRegions e1 = build_spicule_regions(m, {12, 0.55, 1.42, 0});
  const double l0 = e1.l0_mean_um;
  EXPECT_GT(l0, 0.25);
  EXPECT_LT(l0, 0.32);
  EXPECT_EQ(e1.web_rings, static_cast<int>(std::lround(1.42 / ((1 + std::sqrt(3.0) / 2) * l0))));
  EXPECT_EQ(e1.centres.size(), 12u);
  EXPECT_NEAR(e1.alpha0_rad, 2 * std::acos(std::sqrt(3.0) * l0 / (4 * 0.55)), 1e-12);
  const SpiculeRegions e3 = build_spicule_regions(m, {30, 0.16, 0.75, 0});
  EXPECT_EQ(e3.web_rings, 1);
  std::set<int> centres(e3.centres.begin(), e3.centres.end());
  EXPECT_EQ(centres.size(), 30u);
}

TEST(SpiculeRegions, RingRegionsHaveTheirLength) {
  const Membrane m = make_ring(100, 3.0);
  const SpiculeRegions r = build_spicule_regions(m, {8, 0.55, 1.42, 0});
  const double l0 = 2 * 3.0 * std::sin(M_PI / 100);
  EXPECT_NEAR(r.l0_mean_um, l0, 1e-12);
  EXPECT_EQ(r.web_rings, static_cast<int>(std::lround(1.42 / l0)));
  ASSERT_EQ(r.interactions.size(), 8u);
  std::set<int> all;
  for (const auto& reg : r.interactions) {
    EXPECT_EQ(static_cast<int>(reg.size()), r.web_rings);
    all.insert(reg.begin(), reg.end());
  }
  EXPECT_EQ(static_cast<int>(all.size()), 8 * r.web_rings);  // disjoint
}

TEST(SpiculeRegions, ModelGetsAlpha0InTheRegionsOnly) {
  ModelParameters p = find_preset("T7.1-2D").params;
  p.morphology.spicules = {8, 0.55, 1.42, 0};
  const Membrane m = make_ring(p.n, p.radius_um);
  const EnergyModel plain = build_energy_model(m, find_preset("T7.1-2D").params);
  const EnergyModel spiky = build_energy_model(m, p);
  const std::span<const double> x{m.positions.data(), static_cast<std::size_t>(m.positions.size())};
  // On the circle each particle's internal angle is pi - 2 pi / N. Bending energy per particle
  // k/2 tan^2((alpha - alpha0)/2): the regions' particles deviate from Eq. 7.5's angle.
  const double alpha = M_PI - 2 * M_PI / p.n;
  const double a0 = spicule_alpha0_rad(2, 2 * p.radius_um * std::sin(M_PI / p.n), 0.55);
  const int per = static_cast<int>(std::lround(1.42 / (2 * p.radius_um * std::sin(M_PI / p.n))));
  const double expect = p.k_bend / 2 * (8 * per * std::pow(std::tan((alpha - a0) / 2), 2) +
                                        (p.n - 8 * per) * std::pow(std::tan((alpha - M_PI) / 2), 2));
  std::vector<double> e_plain(plain.num_terms()), e_spiky(spiky.num_terms());
  plain.evaluate(x, {}, e_plain);
  spiky.evaluate(x, {}, e_spiky);
  EXPECT_NEAR(e_spiky[1], expect, 1e-9 * expect);
  EXPECT_NEAR(e_plain[1], p.k_bend / 2 * p.n * std::pow(std::tan(M_PI / p.n), 2), 1e-9 * e_plain[1]);
}

TEST(SpiculeRegions, RefusesWhatTheMeshCannotHost) {
  const Membrane sphere = make_sphere_with_count(482, 3.3);
  const Membrane ring = make_ring(100, 3.0);
  // r_spic below half an edge (482: l0 ~ 0.58 um; Echinocyte III's 0.16 um).
  EXPECT_EQ(erythro::test::input_error_field([&] { build_spicule_regions(sphere, {30, 0.16, 0.75, 0}); }), "r_spic");
  EXPECT_EQ(erythro::test::input_error_field([&] { build_spicule_regions(ring, {8, 0.05, 0.75, 0}); }), "r_spic");
  // More spicules than particles can host.
  EXPECT_EQ(erythro::test::input_error_field([&] { build_spicule_regions(sphere, {200, 0.6, 1.5, 0}); }), "N_spic");
  EXPECT_EQ(erythro::test::input_error_field([&] { build_spicule_regions(ring, {60, 0.2, 0.3, 0}); }), "N_spic");
  // A region larger than (half) the surface.
  EXPECT_EQ(erythro::test::input_error_field([&] { build_spicule_regions(sphere, {1, 0.6, 0, 20}); }), "N_web");
  EXPECT_EQ(erythro::test::input_error_field([&] { build_spicule_regions(sphere, {1, 0.6, 40.0, 0}); }), "L_spic");
  EXPECT_EQ(erythro::test::input_error_field([&] { build_spicule_regions(ring, {1, 0.6, 25.0, 0}); }), "L_spic");
}

}  // namespace
}  // namespace erythro
