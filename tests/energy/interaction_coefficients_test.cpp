// Moduli mode, the thesis's transfer rule and moduli given in place of coefficients: what the
// energy model of a mesh gets (energy/interaction_coefficients.hpp). The physical checks measure
// energies of deformed reference meshes (not the conversion's own formulas): a uniform dilation
// of the sphere by eps gives E_L + E_A = K/2 eps_a^2 A exactly in the local-area part (each
// triangle's share k_A,t/2 (eps_a A0_t)^2), and a ring's uniform dilation E_l = K_l/2 eps^2 L.
#include "erythro/energy/interaction_coefficients.hpp"

#include <cmath>
#include <numeric>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "support/input_error.hpp"
#include "erythro/config/case_file.hpp"
#include "erythro/config/presets.hpp"
#include "erythro/core/units.hpp"
#include "erythro/energy/build_energy_model.hpp"
#include "erythro/mesh/generators.hpp"

namespace erythro {
namespace {

using test::input_error_message;
using ::testing::HasSubstr;

std::span<const double> cs(const Eigen::VectorXd& v) { return {v.data(), static_cast<std::size_t>(v.size())}; }

double term_energy(const EnergyModel& model, std::string_view name, const Eigen::VectorXd& x) {
  for (std::size_t i = 0; i < model.num_terms(); ++i)
    if (model.term(i).name() == name) return model.term(i).evaluate(cs(x), {});
  ADD_FAILURE() << "no term " << name;
  return 0.0;
}

double total_area(const ReferenceGeometry& g) { return std::accumulate(g.triangle_area.begin(), g.triangle_area.end(), 0.0); }

// The local-area modulus measured on a mesh: uniform dilation of the reference by (1 + eps).
double measured_local_area_modulus(const ModelParameters& p, const Membrane& m) {
  const double eps = 1e-5, eps_a = (1 + eps) * (1 + eps) - 1;
  Membrane d = m;
  d.positions = m.reference * (1 + eps);
  const EnergyModel model = build_energy_model(d, p);
  return term_energy(model, "local_area", d.positions) / (0.5 * eps_a * eps_a * total_area(reference_geometry(m)));
}

ModelParameters with(ModelParameters p, const std::vector<std::string>& sets) {
  ModelOverrides ov;
  for (const std::string& s : sets) parse_model_setting(s, p.dim, ov);
  return apply_overrides(p, ov);
}

// At its own table N a preset in moduli mode gets back its literal coefficients: k_L, k_B, k_V
// exactly; k_A per triangle with the same total local-area modulus k_A <A0^2>/<A0>.
TEST(InteractionCoefficients, ModuliModeAtTheTableNReproducesTheTable) {
  const ModelParameters p = find_preset("T4.1-3D").params;
  ASSERT_EQ(p.mode, CoefficientMode::Moduli);
  ASSERT_EQ(p.table_n, 1922);
  const Membrane m = make_sphere_with_count(1922, p.radius_um);
  const ReferenceGeometry g = reference_geometry(m);
  const InteractionCoefficients c = interaction_coefficients(p, g);
  for (double k : c.stretch) EXPECT_NEAR(k, 210.0, 1e-12 * 210.0);  // 2.1e-4 N/m, Table 4.1
  for (double k : c.bend) EXPECT_NEAR(k, 5300.0, 1e-12 * 5300.0);  // 5.3e-15 J/rad
  EXPECT_NEAR(c.volume, 7e8, 1e-12 * 7e8);                           // 7.0e-10 J
  double a = 0, a2 = 0, ka2 = 0;
  for (std::size_t t = 0; t < g.triangle_area.size(); ++t) {
    a += g.triangle_area[t];
    a2 += g.triangle_area[t] * g.triangle_area[t];
    ka2 += c.area[t] * g.triangle_area[t] * g.triangle_area[t];
  }
  const double k_A = 1.4e11 * 1e-6;  // J/m^4 -> pN/um^3
  EXPECT_NEAR(ka2 / a, k_A * a2 / a, 1e-12 * k_A * a2 / a);
  // Homogeneous: every triangle's k_A A0 is that modulus.
  for (std::size_t t = 0; t < g.triangle_area.size(); ++t) EXPECT_NEAR(c.area[t] * g.triangle_area[t], k_A * a2 / a, 1e-9 * k_A * a2 / a);
  // The literal reading at the same N: one k_A.
  ModelParameters lit = p;
  lit.mode = CoefficientMode::Literal;
  for (double k : interaction_coefficients(lit, g).area) EXPECT_EQ(k, k_A);
}

// The same preset at N = 482 and 7682: the measured local-area modulus is the table's (1922),
// while the literal reading's falls with the triangles' area (~1/N).
TEST(InteractionCoefficients, ModuliModeKeepsTheLocalAreaModulusAtAnyN) {
  const ModelParameters p = find_preset("T4.1-3D").params;
  ModelParameters lit = p;
  lit.mode = CoefficientMode::Literal;
  const double table = measured_local_area_modulus(p, make_sphere_with_count(1922, p.radius_um));
  EXPECT_NEAR(table, measured_local_area_modulus(lit, make_sphere_with_count(1922, p.radius_um)), 1e-6 * table);
  for (int n : {482, 7682}) {
    const Membrane m = make_sphere_with_count(n, p.radius_um);
    EXPECT_NEAR(measured_local_area_modulus(p, m), table, 1e-6 * table) << n;
    const double literal = measured_local_area_modulus(lit, m);
    EXPECT_NEAR(literal / table, 1922.0 / n, 0.03 * 1922.0 / n) << n;  // triangle areas ~ 1/N
  }
}

// A refined mesh (482 split once: 1922 particles, not the geodesic 1922) gets the same modulus.
TEST(InteractionCoefficients, ModuliModeOnARefinedMesh) {
  const ModelParameters p = find_preset("T4.1-3D").params;
  const Membrane m = refine(make_sphere_with_count(482, p.radius_um));
  ASSERT_EQ(m.num_particles(), 1922);
  const double table = measured_local_area_modulus(p, make_sphere_with_count(1922, p.radius_um));
  EXPECT_NEAR(measured_local_area_modulus(p, m), table, 1e-6 * table);
}

// The table is the preset's own mesh, radius included: a cell of another radius keeps the moduli
// (K_A = k_A <A0^2>/<A0> on the 3.3 um sphere of 482), where the literal k_A's modulus scales with r^2.
TEST(InteractionCoefficients, ModuliModeKeepsTheTablesRadius) {
  const ModelParameters p = find_preset("T3.3").params;
  const ModelParameters q = with(p, {"radius=3um"});
  ASSERT_DOUBLE_EQ(q.coefficient_radius_um(), 3.3);
  const double table = measured_local_area_modulus(p, make_sphere_with_count(482, 3.3));
  EXPECT_NEAR(measured_local_area_modulus(q, make_sphere_with_count(482, 3.0)), table, 1e-6 * table);
  ModelParameters lit = q;
  lit.mode = CoefficientMode::Literal;
  EXPECT_NEAR(measured_local_area_modulus(lit, make_sphere_with_count(482, 3.0)), table * 9.0 / 10.89, 1e-6 * table);
}

// 2D: the line-stretch modulus measured by dilating the ring stays the table's at any N in moduli
// mode; the literal one is k_l l0 (~1/N).
TEST(InteractionCoefficients, ModuliModeKeepsTheRingModuli) {
  const ModelParameters p = find_preset("T4.1-2D").params;
  ASSERT_EQ(p.table_n, 400);
  auto K_l = [&](const ModelParameters& q, int n) {
    const Membrane m = make_ring(n, q.radius_um);
    const double eps = 1e-5;
    Membrane d = m;
    d.positions = m.reference * (1 + eps);
    const double length = 2 * n * q.radius_um * std::sin(M_PI / n);
    return term_energy(build_energy_model(d, q), "stretch", d.positions) / (0.5 * eps * eps * length);
  };
  // The table: K_l = k_l l0 = 120 N/m x 2 r sin(pi/400) (Table 4.1), in pN.
  const double table = 120.0 * 1e6 * 2 * 3.0 * std::sin(M_PI / 400);
  EXPECT_NEAR(K_l(p, 400), table, 1e-6 * table);
  for (int n : {100, 1600, 3200}) EXPECT_NEAR(K_l(p, n), table, 1e-6 * table) << n;
  ModelParameters lit = p;
  lit.mode = CoefficientMode::Literal;
  EXPECT_NEAR(K_l(lit, 100), table * std::sin(M_PI / 100) / std::sin(M_PI / 400), 1e-6 * table);
  // Bending of the circle: E_b = N k_b/2 tan^2(pi/N) with k_b = 4 B / l0, B = k_b(table) l0(table) / 4.
  const double l400 = 2 * 3.0 * std::sin(M_PI / 400), B = 1.6e-14 * 1e18 * l400 / 4;
  for (int n : {100, 800}) {
    const Membrane m = make_ring(n, p.radius_um);
    const double l0 = 2 * 3.0 * std::sin(M_PI / n), kb = 4 * B / l0;
    const double expected = n * kb / 2 * std::pow(std::tan(M_PI / n), 2);
    EXPECT_NEAR(term_energy(build_energy_model(m, p), "bending", m.positions), expected, 1e-9 * expected) << n;
  }
}

// The thesis's own rule (T7.1-2D at N = 100 is T4.1-2D at N = 400 with k_l, k_b times 100/400;
// k_a unchanged): thesis Tables 4.1 and 7.1.
TEST(InteractionCoefficients, ThesisTransferReproducesTable71FromTable41) {
  ModelParameters p = with(find_preset("T4.1-2D").params, {"coefficients=thesis_transfer"});
  const InteractionCoefficients c = interaction_coefficients(p, reference_geometry(make_ring(100, p.radius_um)));
  const ModelParameters t71 = find_preset("T7.1-2D").params;
  for (double k : c.stretch) EXPECT_NEAR(k, t71.k_stretch, 1e-12 * t71.k_stretch);  // 30 N/m
  for (double k : c.bend) EXPECT_NEAR(k, t71.k_bend, 1e-12 * t71.k_bend);           // 4.0e-15 J/rad
  EXPECT_EQ(c.global_area, t71.k_area);                                             // 2.3e-10 J
  EXPECT_NEAR(t71.k_stretch, 30e6, 1);  // the table itself, independently
}

// Moduli given in place of coefficients, by the relations of docs/studies/moduli.md.
TEST(InteractionCoefficients, GivenModuliSetTheirTerms) {
  for (const char* mode : {"literal", "moduli"}) {
    const ModelParameters p = with(find_preset("T3.3").params,
                                   {std::string("coefficients=") + mode, "mu=6uN/m", "kappa=2e-19J", "K_A=0.4N/m", "beta_V=1e4Pa"});
    const Membrane m = make_sphere_with_count(482, p.radius_um);
    const ReferenceGeometry g = reference_geometry(m);
    const InteractionCoefficients c = interaction_coefficients(p, g);
    EXPECT_NEAR(c.stretch.front(), 4 * 6.0 / std::sqrt(3.0), 1e-12) << mode;  // pN/um
    EXPECT_NEAR(c.bend.front(), 8 * 0.2 / std::sqrt(3.0), 1e-12) << mode;     // pN*um
    EXPECT_NEAR(measured_local_area_modulus(p, m), 4e5, 1e-6 * 4e5) << mode;   // 0.4 N/m
    const double v_ref = 0.6 * g.enclosed;
    EXPECT_NEAR(c.volume, 1e4 * v_ref, 1e-9 * 1e4 * v_ref) << mode;
  }
  // nu = 0.5: K = 3 mu, so K_A = K - K_L = 3 mu - 2 mu = mu.
  const ModelParameters q = with(find_preset("T3.3").params, {"mu=6uN/m", "nu=0.5"});
  EXPECT_NEAR(measured_local_area_modulus(q, make_sphere_with_count(482, q.radius_um)), 6.0, 1e-6 * 6.0);
  // K: K_A = K - 2 mu.
  const ModelParameters r = with(find_preset("T3.3").params, {"mu=6uN/m", "K=20uN/m"});
  EXPECT_NEAR(measured_local_area_modulus(r, make_sphere_with_count(482, r.radius_um)), 8.0, 1e-6 * 8.0);
}

TEST(InteractionCoefficients, RefusesBadModuli) {
  const ModelParameters t33 = find_preset("T3.3").params;
  EXPECT_THAT(input_error_message([&] { with(t33, {"mu=-1uN/m"}); }), HasSubstr("invalid mu = -1e-06 N/m (-1 pN/um): a finite shear modulus >= 0"));
  EXPECT_THAT(input_error_message([&] { with(t33, {"kappa=nan J"}); }), HasSubstr("invalid --set kappa = nan J"));
  EXPECT_THAT(input_error_message([&] { with(t33, {"nu=nan"}); }), HasSubstr("invalid nu = nan: a Poisson ratio in (-1, 1)"));
  EXPECT_THAT(input_error_message([&] { with(t33, {"nu=1.2"}); }), HasSubstr("invalid nu = 1.2: a Poisson ratio in (-1, 1)"));
  EXPECT_THAT(input_error_message([&] { with(t33, {"nu=-1"}); }), HasSubstr("a Poisson ratio in (-1, 1)"));
  EXPECT_THAT(input_error_message([&] { with(t33, {"nu=0.2"}); }), HasSubstr("a Poisson ratio in [1/3, 1)"));
  EXPECT_THAT(input_error_message([&] { with(t33, {"mu=6uN/m", "k_L=1e-3N/m"}); }),
              HasSubstr("invalid mu = 6e-06 N/m: not together with k_L (both set the k_L term)"));
  EXPECT_THAT(input_error_message([&] { with(t33, {"K=1N/m", "K_A=0.5N/m"}); }), HasSubstr("one of K (total area modulus), K_A"));
  EXPECT_THAT(input_error_message([&] { with(t33, {"kappa=2e-19J", "k_B=1e-19J"}); }), HasSubstr("not together with k_B"));
  EXPECT_THAT(input_error_message([&] { with(t33, {"B=1e-22J*m"}); }), HasSubstr("invalid --set B"));
  EXPECT_THAT(input_error_message([&] { with(t33, {"coefficients=per_n"}); }), HasSubstr("invalid --set coefficients = per_n: one of: moduli"));
  // K below the springs' share (K_L = sqrt(3)/2 k_L = 2 mu).
  const ModelParameters low = with(t33, {"mu=6uN/m", "K=10uN/m"});
  EXPECT_THAT(input_error_message([&] { interaction_coefficients(low, reference_geometry(make_sphere_with_count(122, 3.3))); }),
              HasSubstr("invalid K = 1e-05 N/m: at least the springs' share K_L = sqrt(3)/2 k_L = 1.2e-05 N/m"));
  EXPECT_THAT(input_error_message([&] { with(find_preset("T4.1-2D").params, {"kappa=2e-19J"}); }), HasSubstr("invalid --set kappa"));
  // The units of the moduli's new kinds (config/quantity.hpp): pressure, line bending modulus.
  EXPECT_THAT(input_error_message([&] { with(t33, {"beta_V=1e4 N/m"}); }), HasSubstr("but a pressure is expected"));
  EXPECT_THAT(input_error_message([&] { with(t33, {"beta_V=1e4"}); }), HasSubstr("missing unit"));
  EXPECT_THAT(input_error_message([&] { with(find_preset("T4.1-2D").params, {"B=1e-22 J"}); }),
              HasSubstr("but a line bending modulus is expected"));
  EXPECT_DOUBLE_EQ(*with(find_preset("T4.1-2D").params, {"B=2e-22 J*m"}).moduli.B, 2e-22 * 1e24);  // pN*um^2
  EXPECT_DOUBLE_EQ(*with(t33, {"beta_V=2 kPa"}).moduli.beta_V, 2000.0);                            // pN/um^2
}

// --scale scales the modulus of a term given by one, and refuses one given by K or nu.
TEST(InteractionCoefficients, ScaleActsOnTheGivenModulus) {
  ModelParameters p = with(find_preset("T3.3").params, {"mu=6uN/m"});
  scale_coefficient(p, "k_L=2");
  ASSERT_TRUE(p.moduli.mu.has_value());
  EXPECT_DOUBLE_EQ(*p.moduli.mu, 12.0);
  scale_coefficient(p, "mu=0.5");
  EXPECT_DOUBLE_EQ(*p.moduli.mu, 6.0);
  ModelParameters q = with(find_preset("T3.3").params, {"nu=0.5"});
  EXPECT_THAT(input_error_message([&] { scale_coefficient(q, "k_A=2"); }), HasSubstr("a term given by nu cannot be scaled"));
}

}  // namespace
}  // namespace erythro
