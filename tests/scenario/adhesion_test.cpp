#include "erythro/scenario/adhesion.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "erythro/config/presets.hpp"
#include "erythro/core/error.hpp"
#include "erythro/scenario/rest.hpp"

namespace erythro {
namespace {

// Resting shapes shared by the tests (computed once).
const RestResult& rest_2d() {
  static const RestResult r = [] {
    RestOptions o;
    o.params = find_preset("T4.1-2D").params;
    o.params.n = 400;  // the thesis's 2D N (at 120 the adhesion stagnates at 0.005 pN against a 0.001 pN tolerance)
    o.snapshot_every = 0;
    return run_rest(o);
  }();
  return r;
}
const RestResult& rest_3d() {
  static const RestResult r = [] {
    RestOptions o;
    o.params = find_preset("T4.1-3D").params;
    o.params.n = 482;
    o.snapshot_every = 0;
    return run_rest(o);
  }();
  return r;
}

AdhesionOptions mode(AdhesionMode m, double v, int dim = 3) {
  AdhesionOptions o;
  o.minimizer = loading_minimizer_default(dim);
  o.minimizer_options = loading_minimizer_defaults(dim);
  o.mode = m;
  o.value = v;
  return o;
}

TEST(Adhesion, HalfTheParticlesHeldOnTheSubstrate3D) {
  const RestResult& rest = rest_3d();
  ASSERT_TRUE(rest.converged);
  const AdheredState s = adhere(rest.membrane, find_preset("T4.1-3D").params, mode(AdhesionMode::Fraction, 0.5));
  EXPECT_TRUE(s.summary.converged()) << s.summary.message;
  EXPECT_EQ(s.num_adhered, 241);
  const int n = s.membrane.num_particles();
  double cx = 0, cy = 0;
  for (int i = 0; i < n; ++i) {
    const double z = s.membrane.positions[3 * i + 2];
    if (s.adhered[static_cast<std::size_t>(i)]) {
      EXPECT_EQ(z, 0.0);
      cx += s.membrane.positions[3 * i];
      cy += s.membrane.positions[3 * i + 1];
    } else {
      EXPECT_GT(z, -1e-3) << "free particle " << i << " below the substrate";
    }
  }
  EXPECT_NEAR(cx / s.num_adhered, 0.0, 1e-9);  // patch centred on the axis
  EXPECT_NEAR(cy / s.num_adhered, 0.0, 1e-9);
  // A dome: higher than the resting cell's rim, no dimple; contact area below the disc of its diameter.
  EXPECT_EQ(s.upper_surface, "dome");
  EXPECT_GT(s.height_um, rest.metrics.thickness_max_um);
  EXPECT_GT(s.contact_area_um2, 0.0);
  EXPECT_LE(s.contact_area_um2, M_PI * std::pow(0.5 * s.contact_diameter_um, 2) * 1.0001);
  EXPECT_LE(s.contact_diameter_um, 1.02 * rest.metrics.diameter_um);
}

// Thesis Sec. 4.3.3: small contact -> biconcave upper surface; large contact -> dome.
TEST(Adhesion, AdhesionLevelDecidesDomeOrBiconcave2D) {
  const RestResult& rest = rest_2d();
  ASSERT_TRUE(rest.converged);
  const ModelParameters p = find_preset("T4.1-2D").params;
  const AdheredState small = adhere(rest.membrane, p, mode(AdhesionMode::ContactDiameter, 4.0, 2));
  const AdheredState large = adhere(rest.membrane, p, mode(AdhesionMode::ContactDiameter, 8.0, 2));
  EXPECT_TRUE(small.summary.converged()) << small.summary.message;
  EXPECT_TRUE(large.summary.converged()) << large.summary.message;
  EXPECT_EQ(small.upper_surface, "biconcave") << small.dimple_depth_um;
  EXPECT_EQ(large.upper_surface, "dome") << large.dimple_depth_um;
  EXPECT_GT(small.dimple_depth_um, 0.1);
  EXPECT_NEAR(large.centre_height_um, large.height_um, 0.01 * large.height_um);  // a dome peaks on the axis
  // The held patch is 4 um wide; free membrane beside it settles onto the substrate too.
  EXPECT_GE(small.contact_diameter_um, 4.0 - 0.2);
  EXPECT_LT(small.contact_diameter_um, 5.0);
  const AdheredState arc = adhere(rest.membrane, p, mode(AdhesionMode::ContactLength, 8.5, 2));
  EXPECT_LE(arc.contact_length_um, 8.5 + 1e-9);  // moved straight down, the arc can only shorten
  EXPECT_GT(arc.contact_length_um, 7.0);
}

TEST(Adhesion, RefusesWhatTheCellCannotTake) {
  const ModelParameters p3 = find_preset("T4.1-3D").params;
  const Membrane& m3 = rest_3d().membrane;
  EXPECT_THROW(adhere(m3, p3, mode(AdhesionMode::ContactDiameter, 12.0)), InputError);  // larger than the cell
  EXPECT_THROW(adhere(m3, p3, mode(AdhesionMode::ContactDiameter, 0.05)), InputError);  // smaller than an edge
  EXPECT_THROW(adhere(m3, p3, mode(AdhesionMode::Fraction, 1.2)), InputError);
  EXPECT_THROW(adhere(m3, p3, mode(AdhesionMode::ContactLength, 8.5, 2)), InputError);     // 2D only
  try {
    adhere(m3, p3, mode(AdhesionMode::ContactDiameter, 12.0));
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "contact diameter");
    EXPECT_NE(e.allowed().find("diameter"), std::string::npos);
  }
  EXPECT_THROW(adhere(rest_2d().membrane, find_preset("T4.1-2D").params, mode(AdhesionMode::ContactLength, 40.0)), InputError);
}

}  // namespace
}  // namespace erythro
