#include "erythro/report/report_shapes.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "erythro/config/presets.hpp"
#include "erythro/core/units.hpp"
#include "erythro/energy/build_energy_model.hpp"
#include "erythro/mesh/generators.hpp"

namespace erythro {
namespace {

const ReportField& field(const ReportShapes& s, const std::string& name) {
  for (const ReportField& f : s.fields)
    if (f.name == name) return f;
  throw std::runtime_error("no field " + name);
}

// Uniform dilation by s about the centre: every particle's area share grows by s^2, each link by s,
// the displacement is (s - 1) |x|, and the mean curvature (vertex_mean_curvature, tested on its own)
// divides by s.
TEST(ReportShapes, FieldsOfAUniformlyDilatedSphere) {
  const Membrane m = make_sphere_with_count(482, 3.0);
  const double s = 1.1;
  const Eigen::VectorXd big = s * m.positions;
  const ReportShapes r = report_shapes(3, {{"rest", m.surface, m.positions, {}}, {"dilated", m.surface, big, {}}}, &m.positions);
  ASSERT_EQ(r.frames.size(), 2u);
  EXPECT_EQ(r.triangles.size(), 3 * m.surface->triangles().size());
  EXPECT_TRUE(r.frames[1].triangles.empty());  // one shared mesh
  const ReportField& strain = field(r, "area strain");
  const ReportField& disp = field(r, "displacement");
  const ReportField& h = field(r, "mean curvature");
  for (int i = 0; i < m.num_particles(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    EXPECT_NEAR(strain.values[0][k], 0.0, 1e-12);
    EXPECT_NEAR(strain.values[1][k], s * s - 1, 1e-12);
    EXPECT_NEAR(disp.values[1][k], (s - 1) * m.positions.segment<3>(3 * i).norm(), 1e-12);
    EXPECT_NEAR(h.values[1][k] * s, h.values[0][k], 1e-12);  // curvature scales as 1 / length
    EXPECT_NEAR(h.values[0][k], 1 / 3.0, 0.2 / 3.0);          // a sphere's, to the estimator's accuracy
    EXPECT_DOUBLE_EQ(field(r, "height z").values[1][k], big[3 * i + 2]);
  }
}

TEST(ReportShapes, RingLinkStrainAndZeroZ) {
  const Membrane m = make_ring(60, 3.0);
  const Eigen::VectorXd big = 1.2 * m.positions;
  const ReportShapes r = report_shapes(2, {{"rest", nullptr, m.positions, {}}, {"dilated", nullptr, big, {}}}, &m.positions);
  const ReportField& strain = field(r, "link strain");
  for (double v : strain.values[1]) EXPECT_NEAR(v, 0.2, 1e-12);
  for (std::size_t i = 0; i < 60; ++i) EXPECT_EQ(r.frames[1].positions[3 * i + 2], 0.0);
  EXPECT_EQ(r.frames[1].positions[3], big[2]);  // particle 1's x
}

// Frames of different meshes (a refined rest): each frame carries its own triangles, and only the
// fields that need no common reference are given.
TEST(ReportShapes, FramesOfDifferentMeshesCarryTheirOwnTriangles) {
  const Membrane a = make_sphere_with_count(122, 3.0), b = make_sphere_with_count(482, 3.0);
  const ReportShapes r = report_shapes(3, {{"stage 0", a.surface, a.positions, {}}, {"stage 1", b.surface, b.positions, {}}}, &b.positions);
  EXPECT_TRUE(r.triangles.empty());
  EXPECT_EQ(r.frames[0].triangles.size(), 3 * a.surface->triangles().size());
  EXPECT_EQ(r.frames[1].triangles.size(), 3 * b.surface->triangles().size());
  for (const ReportField& f : r.fields) EXPECT_TRUE(f.name == "mean curvature" || f.name == "height z") << f.name;
}

}  // namespace
}  // namespace erythro

namespace erythro {
namespace {

// With the model, each attributing term's per-particle energies (J) sum to the term's energy; a
// frame of another particle count has none (NaN).
TEST(ReportShapes, EnergyFieldsFromTheModel) {
  ModelParameters p = find_preset("T3.3").params;
  const Membrane m = make_sphere_with_count(p.n, p.radius_um), other = make_sphere_with_count(122, p.radius_um);
  const EnergyModel model = build_energy_model(m, p);
  const ReportShapes r = report_shapes(3, {{"other mesh", other.surface, other.positions, {}}, {"sphere", m.surface, m.positions, {}}},
                                       nullptr, "", &model, m.num_particles());
  const ReportField& bending = field(r, "bending energy");
  EXPECT_EQ(bending.unit, "J");
  for (double v : bending.values[0]) EXPECT_TRUE(std::isnan(v));
  double total = 0;
  for (double v : bending.values[1]) total += v;
  for (std::size_t t = 0; t < model.num_terms(); ++t)
    if (model.term(t).name() == "bending") {
      const double e = units::to_joule(model.term(t).evaluate({m.positions.data(), static_cast<std::size_t>(m.positions.size())}, {}));
      EXPECT_NEAR(total, e, 1e-12 * e);
    }
  EXPECT_NO_THROW(field(r, "stretch energy"));
  for (const ReportField& f : r.fields) EXPECT_NE(f.name, "volume energy");  // a global penalty: not attributed
}

}  // namespace
}  // namespace erythro
