#include "erythro/scenario/stretch.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "erythro/config/presets.hpp"
#include "erythro/contact/contact_stiffness.hpp"
#include "erythro/core/error.hpp"
#include "erythro/scenario/rest.hpp"

namespace erythro {
namespace {

// T6.1's biconcave branch (continued from T3.3's discocyte) on the coarse N = 122 mesh, whose
// first ring of neighbours spans ~2.3 um: small enough for the sanitizer builds.
struct Cell {
  ModelParameters params;
  RestResult rest;
};
const Cell& coarse_disc() {
  static const Cell c = [] {
    Cell k;
    // T6.1's (and T3.3's) coefficients read literally at N = 122: a cheap cell whose sizes the tests
    // below were chosen for (moduli mode would carry T6.1's N = 1922 moduli to 122 instead).
    k.params = find_preset("T6.1").params;
    k.params.n = 122;
    k.params.mode = CoefficientMode::Literal;
    RestOptions o;
    o.params = k.params;
    o.start_params = find_preset("T3.3").params;
    o.start_params->n = 122;
    o.start_params->mode = CoefficientMode::Literal;
    o.snapshot_every = 0;
    k.rest = run_rest(o);
    return k;
  }();
  return c;
}

StretchOptions coarse_options() {
  StretchOptions o;
  o.contact_diameter_min_um = o.contact_diameter_max_um = 2.5;
  o.stretches_um = {0, 0.25, 0.5, 0.75, 1.0, 1.25, 1.5};
  o.keep_shapes = false;
  return o;
}

const StretchResult& coarse_stretch() {
  static const StretchResult r = run_stretch(coarse_disc().rest.membrane, coarse_disc().params, coarse_options());
  return r;
}

TEST(Stretch, DaoTrendsAreThoseOfTheThesis) {
  // Eqs. 6.1, 6.2 at 0 and 400 pN, by hand.
  EXPECT_DOUBLE_EQ(dao_axial_diameter(0), 7.6165);
  EXPECT_NEAR(dao_axial_diameter(400), 14.0165, 1e-12);
  EXPECT_NEAR(dao_transverse_diameter(400), 4.4201, 1e-12);
  EXPECT_NEAR(dao_force_at_axial(14.0165), 400, 1e-9);
}

TEST(Stretch, DefaultStretchesReachSevenMicronsInFifteenSteps) {
  const auto s = default_stretches();
  ASSERT_EQ(s.size(), 15u);
  EXPECT_DOUBLE_EQ(s.front(), 0);
  EXPECT_DOUBLE_EQ(s.back(), 7);
  EXPECT_THROW(default_stretches(7, 0), InputError);
  EXPECT_THROW(default_stretches(7, 8), InputError);
}

TEST(Stretch, PatchesAreRingsAtTheExtremesOfTheFreeCell) {
  const StretchResult& r = coarse_stretch();
  ASSERT_TRUE(r.converged);
  EXPECT_EQ(r.plus.rings, r.minus.rings);
  EXPECT_EQ(r.plus.particles.size(), r.minus.particles.size());
  // The centres are the extreme particles along x, on the x axis after the alignment.
  const Eigen::VectorXd& x = r.cell.positions;
  const auto xs = x(Eigen::seqN(0, x.size() / 3, 3));
  EXPECT_DOUBLE_EQ(x[3 * r.plus.centre], xs.maxCoeff());
  EXPECT_DOUBLE_EQ(x[3 * r.minus.centre], xs.minCoeff());
  for (const int c : {r.plus.centre, r.minus.centre}) {
    EXPECT_NEAR(x[3 * c + 1], 0, 1e-12);
    EXPECT_NEAR(x[3 * c + 2], 0, 1e-12);
  }
  for (int i : r.plus.particles) EXPECT_GT(x[3 * i], 0);
  for (int i : r.minus.particles) EXPECT_LT(x[3 * i], 0);
  // The ring count nearest 2.5 um: no other ring is closer.
  for (double d : r.plus.ring_diameters_um) EXPECT_GE(std::abs(d - 2.5) + 1e-12, std::abs(r.plus.contact_diameter_um - 2.5));
}

// The rest with beads carries no axial load, and it is the minimum of stored energy against bead
// separation (thesis Fig. 6.3): the neighbouring separations of the curve store more.
TEST(Stretch, RestWithBeadsIsTheUnloadedMinimumOfEnergy) {
  const StretchResult& r = coarse_stretch();
  EXPECT_LE(std::abs(r.rest.load_pN), coarse_options().rest.load_tolerance_pN);
  int lower = 0, higher = 0;
  for (const RestWithBeadsPoint& p : r.rest_curve) {
    if (std::abs(p.separation_um - r.rest_separation_um) < 1e-9) continue;
    EXPECT_GT(p.energy, r.rest.energy) << p.separation_um;
    // dE/dS = load: below the rest the cell is compressed (load < 0), above it stretched.
    EXPECT_EQ(p.load_pN > 0, p.separation_um > r.rest_separation_um) << p.separation_um;
    (p.separation_um < r.rest_separation_um ? lower : higher)++;
  }
  EXPECT_GE(lower, 1);
  EXPECT_GE(higher, 1);
  // The first stretch step (no stretch) starts in equilibrium and stays unloaded.
  EXPECT_LT(std::abs(r.steps.front().force_pN), 0.05);
}

// Stretching: the force grows with the separation, the cell lengthens along the pull and narrows
// across it, the two beads pull equally, and the work the beads do is the energy stored.
TEST(Stretch, ForceGrowsCellLengthensNarrowsAndWorkIsStoredEnergy) {
  const StretchResult& r = coarse_stretch();
  ASSERT_EQ(r.steps.size(), coarse_options().stretches_um.size());
  double work = 0;
  for (std::size_t k = 1; k < r.steps.size(); ++k) {
    const StretchStep &a = r.steps[k - 1], &b = r.steps[k];
    EXPECT_GT(b.force_pN, a.force_pN) << b.stretch_um;
    EXPECT_GT(b.axial_um, a.axial_um) << b.stretch_um;
    EXPECT_LT(b.transverse_um, a.transverse_um) << b.stretch_um;
    EXPECT_LT(b.net_force_pN, 1e-3 * b.force_pN + 1e-6) << b.stretch_um;
    EXPECT_NEAR(b.force_plus_pN, b.force_minus_pN, 1e-3 * b.force_pN + 1e-6);
    work += 0.5 * (a.force_pN + b.force_pN) * (b.separation_um - a.separation_um);
  }
  auto total = [](const StretchStep& s) {
    double e = 0;
    for (double t : s.term_energy) e += t;
    return e;
  };
  const double stored = total(r.steps.back()) - total(r.steps.front());
  ASSERT_GT(stored, 0);
  EXPECT_NEAR(work, stored, 0.03 * stored);
  // The attached patches follow the beads: offsets small against an edge.
  EXPECT_LT(r.steps.back().max_offset_um, 0.05 * mean_edge_length(r.cell));
}

// With a stiffer bending (k_B x 3 on the coarse mesh) the cell pulls the beads in at every
// separation the search tries: no unloaded state exists. The run says so, starts the stretch where
// the beads touch the free cell, and does not count as converged.
TEST(Stretch, MissingUnloadedStateIsReportedNotHidden) {
  const Cell& c = coarse_disc();
  ModelParameters stiff = c.params;
  stiff.k_bend *= 3;
  StretchOptions o = coarse_options();
  o.stretches_um = {0, 0.5};
  const StretchResult r = run_stretch(c.rest.membrane, stiff, o);
  EXPECT_FALSE(r.rest_found);
  EXPECT_FALSE(r.converged);
  EXPECT_GT(std::abs(r.rest.load_pN), o.rest.load_tolerance_pN);
  EXPECT_NE(r.rest_method.find("no unloaded separation"), std::string::npos) << r.rest_method;
  // Every load the search saw had the same sign: there was no root to find.
  for (const RestWithBeadsPoint& p : r.rest_curve) EXPECT_GT(p.load_pN, 0) << p.separation_um;
  ASSERT_EQ(r.steps.size(), 2u);
}

// Every StretchOptions field is refused by name when bad (the CLI's own checks name its flags).
TEST(Stretch, OptionsRefuseEveryBadField) {
  auto refused = [](StretchOptions o, const std::string& field) {
    try {
      o.validate();
      ADD_FAILURE() << "accepted; expected a refusal of " << field;
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), field) << e.what();
    }
  };
  const StretchOptions good;
  EXPECT_NO_THROW(good.validate());
  StretchOptions o = good;
  o.bead_diameter_um = -1;
  refused(o, "bead diameter");
  o = good;
  o.contact_diameter_min_um = 0;
  refused(o, "contact diameter");
  o = good;
  o.contact_diameter_max_um = 0.5;  // below min (1 um)
  refused(o, "contact diameter");
  o = good;
  o.stretches_um = {0, std::nan("")};
  refused(o, "stretch 2");
  o = good;
  o.contact_stiffness = -1;
  refused(o, "contact stiffness");
  o = good;
  o.contact_factor = std::numeric_limits<double>::infinity();
  refused(o, "contact factor");
  o = good;
  o.rest.scan_step_um = 0;
  refused(o, "rest scan step");
  o = good;
  o.rest.load_tolerance_pN = 0;
  refused(o, "rest load tolerance");
  o = good;
  o.rest.curve_points = -1;
  refused(o, "rest curve points");
  EXPECT_THROW(require_stretch_dimension(2), InputError);
}

TEST(Stretch, RefusesWhatTheSetupCannotTake) {
  const Cell& c = coarse_disc();
  auto refused = [&](const StretchOptions& o, const std::string& field) {
    try {
      run_stretch(c.rest.membrane, c.params, o);
      ADD_FAILURE() << "accepted; expected a refusal of " << field;
    } catch (const InputError& e) {
      EXPECT_EQ(e.field().rfind(field, 0), 0u) << e.what();
    }
  };
  StretchOptions o = coarse_options();
  o.contact_diameter_min_um = o.contact_diameter_max_um = 0.2;  // below one edge (~1.1 um)
  refused(o, "contact diameter");
  o.contact_diameter_min_um = o.contact_diameter_max_um = 20;   // larger than the cell
  refused(o, "contact diameter");
  o = coarse_options();
  o.contact_diameter_min_um = 2.4;  // between rings 1 (2.3) and 2 (3.8): no ring inside [2.4, 2.6]
  o.contact_diameter_max_um = 2.6;
  refused(o, "contact diameter");
  o = coarse_options();
  o.stretches_um = {0, 1, 1};
  refused(o, "stretch 3");
  o.stretches_um = {-9, 0};  // the beads pushed through the cell's far side
  refused(o, "stretch 1");
  o = coarse_options();
  o.bead_diameter_um = 0;
  refused(o, "bead diameter");
  const RestResult ring = [] {
    RestOptions ro;
    ro.params = find_preset("T4.1-2D").params;
    ro.params.n = 50;
    ro.snapshot_every = 0;
    return run_rest(ro);
  }();
  try {
    run_stretch(ring.membrane, find_preset("T4.1-2D").params, coarse_options());
    ADD_FAILURE() << "a 2D ring was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "dimension");
  }
}

}  // namespace
}  // namespace erythro
