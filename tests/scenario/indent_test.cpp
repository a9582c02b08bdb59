#include "erythro/scenario/indent.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "erythro/config/presets.hpp"
#include "erythro/core/error.hpp"
#include "erythro/scenario/rest.hpp"

namespace erythro {
namespace {

struct Cell {
  ModelParameters params;
  RestResult rest;
  AdheredState adhered;
};

Cell make_cell(const char* preset, int n, AdhesionMode mode, double value) {
  Cell c;
  c.params = find_preset(preset).params;
  c.params.n = n;
  RestOptions o;
  o.params = c.params;
  o.snapshot_every = 0;
  c.rest = run_rest(o);
  AdhesionOptions a;
  a.minimizer = loading_minimizer_default(c.params.dim);
  a.minimizer_options = loading_minimizer_defaults(c.params.dim);
  a.mode = mode;
  a.value = value;
  c.adhered = adhere(c.rest.membrane, c.params, a);
  return c;
}

const Cell& dome_2d() {
  static const Cell c = make_cell("T4.1-2D", 400, AdhesionMode::ContactLength, 8.5);
  return c;
}

IndentOptions sphere(double position = 0) {
  IndentOptions o;
  o.minimizer = loading_minimizer_default(2);
  o.minimizer_options = loading_minimizer_defaults(2);
  o.probe = ProbeGeometry{ProbeShape::Sphere, 2.5, 0};
  o.position_um = position;
  o.depths_um = {0, 0.025, 0.05, 0.075, 0.1};
  return o;
}

// Zero force at first contact, force growing with depth, adhered particles never move, and the
// work done by the probe equals the energy stored (quasi-static and conservative).
TEST(Indent, CentralSphereIndentation2D) {
  const Cell& c = dome_2d();
  const IndentResult r = run_indent(c.adhered, c.params, sphere());
  ASSERT_TRUE(r.converged);
  ASSERT_EQ(r.steps.size(), 5u);
  EXPECT_EQ(r.steps[0].resultant_pN, 0.0);
  for (std::size_t k = 1; k < r.steps.size(); ++k) {
    EXPECT_GT(r.steps[k].vertical_pN, r.steps[k - 1].vertical_pN);
    EXPECT_LT(std::abs(r.steps[k].horizontal_pN), 0.01 * r.steps[k].vertical_pN);  // symmetric
    EXPECT_LT(r.steps[k].max_penetration_um, 0.01 * r.steps[k].depth_um);
    EXPECT_GT(r.steps[k].contact_length_um, 0.0);
  }
  const int n = c.adhered.membrane.num_particles();
  for (int i = 0; i < n; ++i)
    if (c.adhered.adhered[static_cast<std::size_t>(i)]) {
      for (int d = 0; d < 2; ++d) EXPECT_EQ(r.steps.back().positions[2 * i + d], c.adhered.membrane.positions[2 * i + d]);
    }
  double work = 0;
  for (std::size_t k = 1; k < r.steps.size(); ++k)
    work += 0.5 * (r.steps[k].vertical_pN + r.steps[k - 1].vertical_pN) * (r.steps[k].depth_um - r.steps[k - 1].depth_um);
  auto total = [](const IndentStep& s) {
    double e = 0;
    for (double v : s.term_energy) e += v;
    return e;
  };
  const double stored = total(r.steps.back()) - total(r.steps.front());
  EXPECT_NEAR(work, stored, 0.03 * stored);  // trapezoid error on a curving force
  EXPECT_FALSE(r.slip_detected);
  EXPECT_FALSE(r.tip_through_membrane);
  ASSERT_FALSE(r.fits.empty());
  for (const IndentFit& f : r.fits) EXPECT_GT(f.fit.youngs_modulus, 0.0) << f.key;
}

// Off-centre on a dome the contact is tilted: the probe pushes along the inward surface normal,
// so a horizontal force towards the centre (-x for a +x offset) appears, and the vertical force
// is smaller than at the centre (thesis Fig. 5.8a).
TEST(Indent, OffCentreGivesHorizontalForce2D) {
  const Cell& c = dome_2d();
  IndentOptions o = sphere(2.5);
  const IndentResult off = run_indent(c.adhered, c.params, o);
  const IndentResult mid = run_indent(c.adhered, c.params, sphere());
  ASSERT_TRUE(off.converged);
  EXPECT_LT(off.steps.back().horizontal_pN, -0.05 * off.steps.back().vertical_pN);
  EXPECT_LT(off.steps.back().vertical_pN, mid.steps.back().vertical_pN);
  EXPECT_NEAR(off.steps.back().resultant_pN, std::hypot(off.steps.back().vertical_pN, off.steps.back().horizontal_pN), 1e-9);
}

// A sharp tip on a coarse mesh (edges ~1 um) passes between particles: detected and reported,
// and the fits stop before it; a sphere on the same mesh does not.
TEST(Indent, SharpTipBetweenParticlesIsDetected) {
  static const Cell coarse = make_cell("T4.1-3D", 122, AdhesionMode::Fraction, 0.5);
  IndentOptions cone;
  cone.probe = ProbeGeometry{ProbeShape::Cone, 0.01, 20};
  cone.depths_um = {0, 0.1, 0.2, 0.3, 0.4};
  cone.position_um = 0.37;  // not on a particle
  const IndentResult r = run_indent(coarse.adhered, coarse.params, cone);
  EXPECT_TRUE(r.tip_through_membrane);
  EXPECT_LT(r.fit_points_end, static_cast<int>(r.steps.size()));
  IndentOptions ball = sphere(0.37);
  const IndentResult s = run_indent(coarse.adhered, coarse.params, ball);
  EXPECT_FALSE(s.tip_through_membrane);
}

TEST(Indent, RefusesBadSettings) {
  const Cell& c = dome_2d();
  IndentOptions o = sphere();
  o.depths_um = {0, 0.1, 0.05};
  EXPECT_THROW(run_indent(c.adhered, c.params, o), InputError);
  o.depths_um = {0, -0.1};
  EXPECT_THROW(run_indent(c.adhered, c.params, o), InputError);
  o.depths_um = {0, 0.1, 5.0};  // deeper than the cell: the probe would go below the substrate
  try {
    run_indent(c.adhered, c.params, o);
    ADD_FAILURE() << "probe below the substrate accepted";
  } catch (const InputError& e) {
    EXPECT_NE(e.allowed().find("substrate"), std::string::npos) << e.what();
  }
  o = sphere(30.0);  // beside the cell
  EXPECT_THROW(run_indent(c.adhered, c.params, o), InputError);
}

}  // namespace
}  // namespace erythro
