// Each continuum relation of analysis/physical_moduli.hpp checked against the energy terms the
// model actually builds (build_energy_model), never against the relation's own output: a known
// deformation of a reference mesh, the terms' discrete energy, and the continuum energy of the
// same deformation with the reported modulus. Where each expected value comes from is said at each
// test; the ratios printed are those quoted in docs/studies/moduli.md.
#include "erythro/analysis/physical_moduli.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <numbers>
#include <span>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "erythro/analysis/physical_moduli_json.hpp"
#include "erythro/config/presets.hpp"
#include "erythro/core/error.hpp"
#include "erythro/core/units.hpp"
#include "erythro/energy/build_energy_model.hpp"
#include "erythro/energy/ring_terms.hpp"
#include "erythro/energy/surface_terms.hpp"
#include "erythro/mesh/generators.hpp"

namespace erythro {
namespace {

constexpr double kPi = std::numbers::pi;
using Eigen::Matrix3d;
using Eigen::Vector3d;

std::span<const double> cs(const Eigen::VectorXd& x) { return {x.data(), static_cast<std::size_t>(x.size())}; }

// Energy (pN*um) of the term called `name` of the model at positions x.
double term_energy(const EnergyModel& model, std::string_view name, const Eigen::VectorXd& x) {
  for (std::size_t i = 0; i < model.num_terms(); ++i)
    if (model.term(i).name() == name) return model.term(i).evaluate(cs(x), {});
  ADD_FAILURE() << "no term " << name;
  return 0.0;
}

ModelParameters surface_params(int n) {
  ModelParameters p;
  p.dim = 3;
  p.n = n;
  p.radius_um = 3.3;
  p.reduction = 1.0;
  p.k_stretch = 210.0;  // 2.1e-4 N/m (T4.1-3D)
  p.k_area = 0.14;      // 1.4e11 J/m^4
  p.k_bend = 5300.0;    // 5.3e-15 J
  p.k_volume = 7.0e8;   // 7e-10 J
  return p;
}

ModelParameters ring_params(int n) {
  ModelParameters p;
  p.dim = 2;
  p.n = n;
  p.radius_um = 3.0;
  p.reduction = 1.0;
  p.k_stretch = 1.2e8;  // 1.2e2 N/m (T4.1-2D)
  p.k_bend = 1.6e4;     // 1.6e-14 J
  p.k_area = 2.3e8;     // 2.3e-10 J
  return p;
}

Membrane moved(Membrane m, const std::function<Vector3d(const Vector3d&)>& f) {
  for (int i = 0; i < m.num_particles(); ++i) m.positions.segment<3>(3 * i) = f(m.reference.segment<3>(3 * i));
  return m;
}

double triangle_area(const Eigen::VectorXd& x, const std::array<int, 3>& t) {
  const Vector3d p0 = x.segment<3>(3 * t[0]);
  return 0.5 * (x.segment<3>(3 * t[1]) - p0).cross(x.segment<3>(3 * t[2]) - p0).norm();
}

// ---- 3D: area modulus (uniform dilation) ----
// A uniform dilation x -> (1 + eps) x of the reference sphere scales every edge by (1 + eps) and
// every triangle's area by (1 + eps)^2 = 1 + eps_a. Continuum: E = K/2 eps_a^2 A (A the reference
// area), with K = K_L + K_A. The local-area share is exact (K_A = k_A <A0^2>/<A0>, to round-off);
// the springs' share has the ratio sum(l0^2) / (2 sqrt(3) A) >= 1 (Weitzenboeck: l1^2 + l2^2 + l3^2
// >= 4 sqrt(3) A for every triangle, equality only when equilateral). The geodesic family's
// triangles stay slightly distorted as N grows, so the ratio tends to a constant ~1.0025, not 1:
// measured 1.0058 (122), 1.0026 (482), 1.0024 (1922), 1.0025 (7682).
TEST(PhysicalModuli, AreaModulusMatchesUniformDilationOfSphere) {
  const double eps = 1e-5, eps_a = (1 + eps) * (1 + eps) - 1;
  for (int n : {122, 482, 1922, 7682}) {
    const ModelParameters p = surface_params(n);
    const Membrane sphere = make_sphere_with_count(n, p.radius_um);
    const PhysicalModuli mod = physical_moduli(p, sphere);
    const EnergyModel model = build_energy_model(sphere, p);
    const Membrane d = moved(sphere, [&](const Vector3d& r) { return (1 + eps) * r; });
    const double a = mod.reference_area_um2;
    const double springs = term_energy(model, "stretch", d.positions) / (0.5 * mod.area_modulus_stretch * eps_a * eps_a * a);
    const double local = term_energy(model, "local_area", d.positions) / (0.5 * mod.area_modulus_local * eps_a * eps_a * a);
    const double mean_area = static_cast<double>(sphere.surface->num_triangles()) / a;  // 1 / mean A0
    std::printf("  [moduli] dilation N=%d: springs discrete/continuum %.5f, local area %.7f (with k_A * mean A0: %.5f)\n", n,
                springs, local, local * mod.weighted_triangle_area_um2 * mean_area);
    EXPECT_GT(springs, 1.0 - 1e-4) << n;
    EXPECT_LT(springs, n == 122 ? 1.008 : 1.004) << n;
    EXPECT_NEAR(local, 1.0, 1e-6) << n;
  }
}

// ---- 3D: shear modulus (area-preserving stretch) ----
// F = diag(1 + e, 1/(1 + e), 1) keeps the volume; on the sphere its surface strain e_s = P E P
// (E = diag(e, -e, 0) + O(e^2), P = I - n n^T) is a shear plus a dilation that varies over the
// surface. Continuum 2D energy: W = K/2 (tr e_s)^2 + mu (e_s:e_s - (tr e_s)^2/2), integrated
// triangle by triangle (reference normal, reference area). The springs' energy tests
// K_L/2 I_tr + mu I_dev with mu = K_L/2; taking K_L from the dilation test (the network's measured
// one) isolates mu: mu_measured = (E_L - K_L,measured/2 I_tr) / I_dev. Measured mu_measured/mu:
// 1.0058 (122), 1.0026 (482), 1.0024 (1922): the same excess as K_L, i.e. the network is isotropic
// with lambda = mu = sum(k_L l0^2) / (8 A), which sqrt(3)/4 k_L underestimates by ~0.25%.
TEST(PhysicalModuli, ShearModulusMatchesAreaPreservingStretchOfSphere) {
  const double e = 1e-5, eps = 1e-5, eps_a = (1 + eps) * (1 + eps) - 1;
  for (int n : {122, 482, 1922}) {
    const ModelParameters p = surface_params(n);
    const Membrane sphere = make_sphere_with_count(n, p.radius_um);
    const PhysicalModuli mod = physical_moduli(p, sphere);
    const EnergyModel model = build_energy_model(sphere, p);
    const Membrane d = moved(sphere, [&](const Vector3d& r) { return Vector3d(r.x() * (1 + e), r.y() / (1 + e), r.z()); });
    Matrix3d strain = Matrix3d::Zero();
    strain(0, 0) = e;
    strain(1, 1) = -e;
    double i_tr = 0.0, i_dev = 0.0;
    for (const auto& t : sphere.surface->triangles()) {
      const Vector3d p0 = sphere.reference.segment<3>(3 * t[0]);
      const Vector3d nrm = (sphere.reference.segment<3>(3 * t[1]) - p0).cross(sphere.reference.segment<3>(3 * t[2]) - p0).normalized();
      const Matrix3d proj = Matrix3d::Identity() - nrm * nrm.transpose();
      const Matrix3d es = proj * strain * proj;
      const double tr = es.trace(), dd = (es.array() * es.array()).sum();
      const double area = triangle_area(sphere.reference, t);
      i_tr += area * tr * tr;
      i_dev += area * (dd - 0.5 * tr * tr);
    }
    const double e_l = term_energy(model, "stretch", d.positions);
    const double e_a = term_energy(model, "local_area", d.positions);
    EXPECT_NEAR(term_energy(model, "volume", d.positions), 0.0, 1e-12 * e_l) << "det F = 1 keeps the volume";
    // K_L measured by dilation, as in the test above.
    const Membrane dil = moved(sphere, [&](const Vector3d& r) { return (1 + eps) * r; });
    const double k_l_measured = term_energy(model, "stretch", dil.positions) / (0.5 * eps_a * eps_a * mod.reference_area_um2);
    const double mu_measured = (e_l - 0.5 * k_l_measured * i_tr) / i_dev;
    const double springs = e_l / (0.5 * mod.area_modulus_stretch * i_tr + mod.shear_modulus * i_dev);
    const double local = e_a / (0.5 * mod.area_modulus_local * i_tr);
    std::printf("  [moduli] shear N=%d: springs discrete/continuum %.5f, mu_measured/mu %.5f, local area %.5f "
                "(I_dev/I_tr = %.3f)\n",
                n, springs, mu_measured / mod.shear_modulus, local, i_dev / i_tr);
    EXPECT_NEAR(mu_measured / mod.shear_modulus, 1.0, n == 122 ? 0.008 : 0.004) << n;
    EXPECT_NEAR(springs, 1.0, n == 122 ? 0.008 : 0.004) << n;
    // The local-area term sees only tr e_s; its per-triangle weights differ from <A0^2>/<A0> by
    // the triangles' spread of area, which the shear's tr e_s pattern samples: 1e-4 measured.
    EXPECT_NEAR(local, 1.0, 1e-3) << n;
    // mu and K enter with different weights (I_dev/I_tr ~ 2.5 on the sphere), so a wrong mu
    // (e.g. sqrt(3)/2 k_L) would miss by tens of per cent.
    EXPECT_GT(i_dev / i_tr, 2.0);
  }
}

// ---- 3D: bending modulus (cylinder) ----
// A capsule: a tube of `rings` rings of m vertices on a cylinder of radius r, near-equilateral
// triangles, closed by a fan to a pole at each end (genus 0, as SurfaceTopology requires). Adding
// rings adds only bulk tube hinges (the caps and the hinges near them are identical), so the energy
// difference of two lengths is exactly the tube's. axial = false: ring edges run round the tube,
// the half-step offset per ring; axial = true: edges along the axis, columns offset half an edge.
struct Capsule {
  Membrane membrane;
  double length_um;  // axial extent of the tube part
};

Capsule capsule(int m, int rings, double r, bool axial) {
  const double c = 2 * r * std::sin(kPi / m);  // chord between neighbouring azimuths
  const int nv = m * rings + 2;
  Eigen::VectorXd x(3 * nv);
  auto v = [&](int ring, int i) { return ring * m + ((i % m) + m) % m; };
  std::vector<std::array<int, 3>> tri;
  double dz, top;
  if (!axial) {
    const double half = 2 * r * std::sin(kPi / (2 * m));
    dz = std::sqrt(c * c - half * half);  // diagonal edges as long as the ring edges
    for (int j = 0; j < rings; ++j)
      for (int i = 0; i < m; ++i) {
        const double phi = 2 * kPi * (i + 0.5 * (j % 2)) / m;
        x.segment<3>(3 * v(j, i)) = Vector3d(r * std::cos(phi), r * std::sin(phi), j * dz);
      }
    for (int j = 0; j + 1 < rings; ++j)
      for (int i = 0; i < m; ++i) {
        if (j % 2 == 0) {
          tri.push_back({v(j, i), v(j, i + 1), v(j + 1, i)});
          tri.push_back({v(j, i + 1), v(j + 1, i + 1), v(j + 1, i)});
        } else {
          tri.push_back({v(j, i), v(j + 1, i + 1), v(j + 1, i)});
          tri.push_back({v(j, i), v(j, i + 1), v(j + 1, i + 1)});
        }
      }
    top = (rings - 1) * dz;
  } else {
    dz = 2 * c / std::sqrt(3.0);  // the axial edge: c^2 + (dz/2)^2 = dz^2
    for (int j = 0; j < rings; ++j)
      for (int i = 0; i < m; ++i) {
        const double phi = 2 * kPi * i / m;
        x.segment<3>(3 * v(j, i)) = Vector3d(r * std::cos(phi), r * std::sin(phi), j * dz + (i % 2) * dz / 2);
      }
    for (int j = 0; j + 1 < rings; ++j)
      for (int i = 0; i < m; ++i) {
        if (i % 2 == 0) {
          tri.push_back({v(j, i), v(j, i + 1), v(j + 1, i)});
          tri.push_back({v(j, i + 1), v(j + 1, i + 1), v(j + 1, i)});
        } else {
          tri.push_back({v(j, i), v(j + 1, i + 1), v(j + 1, i)});
          tri.push_back({v(j, i), v(j, i + 1), v(j + 1, i + 1)});
        }
      }
    top = (rings - 1) * dz + dz / 2;
  }
  const int south = m * rings, north = south + 1;
  x.segment<3>(3 * south) = Vector3d(0, 0, -r);
  x.segment<3>(3 * north) = Vector3d(0, 0, top + r);
  for (int i = 0; i < m; ++i) {
    tri.push_back({south, v(0, i + 1), v(0, i)});
    tri.push_back({north, v(rings - 1, i), v(rings - 1, i + 1)});
  }
  Capsule out;
  out.membrane.dim = 3;
  out.membrane.surface = std::make_shared<const SurfaceTopology>(nv, std::move(tri));
  out.membrane.positions = x;
  out.membrane.reference = x;
  out.membrane.reference_radius = r;
  out.length_um = (rings - 1) * dz;
  return out;
}

double capsule_bending(const Capsule& c, const ModelParameters& p) {
  return term_energy(build_energy_model(c.membrane, p), "bending", c.membrane.positions);
}

// Continuum (Helfrich, c0 = 0): a cylinder of radius r has 2H = 1/r and K = 0, so
// E/L = kappa/2 (1/r)^2 2 pi r = pi kappa / r. Measured discrete/continuum with kappa = sqrt(3)/8 k_B
// (l0/r = 2 sin(pi/m)):
//   ring edges round the tube: 1.0321 (m 12), 1.0079 (24), 1.0020 (48), 1.0005 (96);
//   edges along the axis:      1.0596 (12), 1.0144 (24), 1.0036 (48), 1.0009 (96);
// second order in l0/r in both orientations. The naive estimate kappa = k_eq/sqrt(3) (normal
// rotation |d| |S d| between triangle centroids; k_eq = k_B/4) gives 1.5 and fails: the normals of
// triangles inscribed in a curved surface deviate from the surface normal at first order.
TEST(PhysicalModuli, BendingModulusMatchesCylinder) {
  ModelParameters p = surface_params(482);
  const double r = 1.5;
  for (bool axial : {false, true}) {
    double previous = 1.0;
    for (int m : {12, 24, 48, 96}) {
      const Capsule a = capsule(m, 10, r, axial), b = capsule(m, 30, r, axial);
      const PhysicalModuli mod = physical_moduli(p, b.membrane);
      const double per_length = (capsule_bending(b, p) - capsule_bending(a, p)) / (b.length_um - a.length_um);
      const double ratio = per_length / (kPi * mod.bending_modulus / r);
      const double h = 2 * std::sin(kPi / m);  // l0 / r
      std::printf("  [moduli] cylinder %s m=%d (l0/r %.4f): discrete/continuum %.5f\n", axial ? "axial" : "ring ", m, h,
                  ratio);
      EXPECT_GT(ratio, 1.0) << m;
      EXPECT_LT(ratio - 1.0, 0.25 * h * h) << m << (axial ? " axial" : " ring");
      if (m > 12) {
        EXPECT_LT(ratio - 1.0, 0.3 * (previous - 1.0)) << "second-order convergence, m = " << m;
      }
      previous = ratio;
    }
    EXPECT_LT(previous - 1.0, 1e-3);
  }
}

// ---- 3D: the sphere's bending energy ----
// Helfrich: a sphere (c0 = 0) has E = 8 pi kappa + 4 pi kappa_G (Gauss-Bonnet). The discrete
// tan^2 energy of the reference sphere is (8 pi / 3) kappa, i.e. kappa_G = -(4/3) kappa; measured
// E_B / (8 pi kappa + 4 pi kappa_G): 1.0294 (122), 1.0081 (482), 1.0062 (1922), 1.0068 (7682): a
// constant excess of ~0.7% for the geodesic family (12 five-fold vertices and distorted triangles,
// which do not shrink away), plus tan^2's quartic term at coarse N. Against 8 pi kappa alone it is
// one third: the textbook sphere check does not hold for this (or any Seung-Nelson) discretisation.
TEST(PhysicalModuli, SphereBendingEnergyIsOneThirdOfHelfrichs) {
  for (int n : {122, 482, 1922, 7682}) {
    const ModelParameters p = surface_params(n);
    const Membrane sphere = make_sphere_with_count(n, p.radius_um);
    const PhysicalModuli mod = physical_moduli(p, sphere);
    const double e = term_energy(build_energy_model(sphere, p), "bending", sphere.positions);
    const double with_gauss = e / (8 * kPi * mod.bending_modulus + 4 * kPi * mod.gaussian_modulus);
    const double helfrich = e / (8 * kPi * mod.bending_modulus);
    std::printf("  [moduli] sphere N=%d: E_B/(8 pi kappa + 4 pi kappa_G) %.5f, E_B/(8 pi kappa) %.5f\n", n, with_gauss, helfrich);
    EXPECT_GT(with_gauss, 1.0) << n;
    EXPECT_LT(with_gauss, n == 122 ? 1.035 : 1.01) << n;
    EXPECT_NEAR(helfrich, 1.0 / 3.0, 0.012) << n;
  }
}

// ---- 3D: volume penalty ----
// E_V = k_V/2 ((V - V_ref)/V_ref)^2: at V = (1 + delta) V_ref the pressure -dE_V/dV (central
// difference of the term's energy over radial scalings of the sphere) is -beta_V delta.
TEST(PhysicalModuli, VolumeStiffnessIsThePressurePerRelativeVolumeChange) {
  ModelParameters p = surface_params(482);
  p.reduction = 0.6;
  const Membrane sphere = make_sphere_with_count(p.n, p.radius_um);
  const PhysicalModuli mod = physical_moduli(p, sphere);
  const EnergyModel model = build_energy_model(sphere, p);
  const double v_sphere = SurfaceVolume::enclosed_volume(cs(sphere.reference), *sphere.surface);
  const double delta = 0.01, h = 1e-4;
  auto at = [&](double rel) {  // (E_V, V) at V = rel * V_ref
    const double s = std::cbrt(rel * p.reduction);
    const Membrane m = moved(sphere, [&](const Vector3d& q) { return s * q; });
    return std::array<double, 2>{term_energy(model, "volume", m.positions), s * s * s * v_sphere};
  };
  const auto hi = at(1 + delta + h), lo = at(1 + delta - h);
  const double pressure = -(hi[0] - lo[0]) / (hi[1] - lo[1]);
  EXPECT_NEAR(pressure / (-mod.volume_stiffness * delta), 1.0, 1e-6);
  EXPECT_NEAR(mod.reference_volume_um3, 0.6 * v_sphere, 1e-12 * v_sphere);
}

// ---- 3D: scaling convention, refined meshes ----
// The moduli follow the coefficients the energy uses: multiply_by_n counts the membrane's own
// particles (a refined shape's, as build_energy_model does), and the dilation energy of that model
// matches K_L computed with that count.
TEST(PhysicalModuli, FollowTheEnergyModelsCoefficientScaling) {
  ModelParameters p = surface_params(122);
  p.scaling = CoefficientScaling::MultiplyByN;
  const Membrane refined = refine(make_sphere_with_count(122, p.radius_um));
  ASSERT_EQ(refined.num_particles(), 482);
  const PhysicalModuli mod = physical_moduli(p, refined);
  EXPECT_EQ(mod.n, 482);
  EXPECT_DOUBLE_EQ(mod.local_factor, 482.0);
  EXPECT_DOUBLE_EQ(mod.shear_modulus, std::sqrt(3.0) / 4 * 482 * p.k_stretch);
  // (Summed element by element, sum k_A A0^2 / sum A0: equal to round-off.)
  EXPECT_NEAR(mod.area_modulus_local, 482 * p.k_area * mod.weighted_triangle_area_um2, 1e-12 * mod.area_modulus_local);
  EXPECT_DOUBLE_EQ(mod.volume_stiffness, p.k_volume / mod.reference_volume_um3);  // global: unscaled
  const double eps = 1e-5, eps_a = (1 + eps) * (1 + eps) - 1;
  const EnergyModel model = build_energy_model(refined, p);
  const Membrane d = moved(refined, [&](const Vector3d& r) { return (1 + eps) * r; });
  const double k_total = (term_energy(model, "stretch", d.positions) + term_energy(model, "local_area", d.positions)) /
                         (0.5 * eps_a * eps_a * mod.reference_area_um2);
  // The refined mesh (midpoints of the 122 sphere projected out) is not the 482 geodesic sphere:
  // its triangles are a little more distorted, network/continuum 1.0059 (1.0026 for the geodesic 482).
  EXPECT_NEAR(k_total / mod.area_modulus, 1.0, 0.008);
  // divide_by_n
  p.scaling = CoefficientScaling::DivideByN;
  EXPECT_NEAR(physical_moduli(p, refined).bending_modulus, std::sqrt(3.0) / 8 * p.k_bend / 482,
              1e-12 * std::sqrt(3.0) / 8 * p.k_bend / 482);  // the mean of 2880 equal per-hinge values
  // Dimension mismatch is refused.
  ModelParameters q = ring_params(50);
  EXPECT_THROW(physical_moduli(q, refined), InputError);
}

// ---- 3D: Young's modulus and Poisson ratio ----
// With the springs alone (k_A = 0): nu = 1/3 and Y = 2 k_L / sqrt(3) (Seung & Nelson 1988);
// an incompressible limit (K >> mu): nu -> 1, Y -> 4 mu.
TEST(PhysicalModuli, YoungAndPoissonFollowFromKAndMu) {
  ModelParameters p = surface_params(482);
  p.k_area = 0.0;
  PhysicalModuli m = physical_moduli(p);
  EXPECT_NEAR(m.poisson_ratio, 1.0 / 3.0, 1e-14);
  EXPECT_NEAR(m.young_modulus_2d, 2 * p.k_stretch / std::sqrt(3.0), 1e-12 * p.k_stretch);
  p.k_area = 1e8;  // K/mu ~ 1.6e5
  m = physical_moduli(p);
  EXPECT_GT(m.poisson_ratio, 0.999);
  EXPECT_NEAR(m.young_modulus_2d / (4 * m.shear_modulus), 1.0, 1e-3);
  p.k_stretch = p.k_area = 0.0;
  m = physical_moduli(p);
  EXPECT_TRUE(std::isnan(m.poisson_ratio));
  EXPECT_EQ(m.young_modulus_2d, 0.0);
}

// ---- 2D: ring stretch ----
// Uniform dilation of the reference ring: E_l = K_l/2 eps^2 L, L the reference perimeter (exact).
TEST(PhysicalModuli, RingStretchModulusMatchesDilation) {
  for (int n : {50, 400}) {
    const ModelParameters p = ring_params(n);
    Membrane ringm = make_ring(n, p.radius_um);
    const PhysicalModuli mod = physical_moduli(p, ringm);
    const EnergyModel model = build_energy_model(ringm, p);
    const double eps = 1e-5;
    Eigen::VectorXd x = (1 + eps) * ringm.reference;
    const double perimeter = n * mod.mean_link_length_um;
    EXPECT_NEAR(term_energy(model, "stretch", x) / (0.5 * mod.line_stretch_modulus * eps * eps * perimeter), 1.0, 1e-9);
  }
}

// Points at equal arc length on the ellipse (a cos t, b sin t), n of them, counter-clockwise.
Eigen::VectorXd ellipse_ring(double a, double b, int n, double* perimeter, double* bending_integral) {
  const int fine = 100000;
  std::vector<double> s(fine + 1, 0.0);
  double curv2 = 0.0;
  for (int k = 0; k < fine; ++k) {
    // midpoint rule on t; speed |x'(t)| = sqrt(a^2 sin^2 + b^2 cos^2), curvature ab / speed^3
    const double t = 2 * kPi * (k + 0.5) / fine, dt = 2 * kPi / fine;
    const double speed = std::hypot(a * std::sin(t), b * std::cos(t));
    s[k + 1] = s[k] + speed * dt;
    const double c = a * b / (speed * speed * speed);
    curv2 += c * c * speed * dt;
  }
  *perimeter = s[fine];
  *bending_integral = curv2;
  Eigen::VectorXd x(2 * n);
  int k = 0;
  for (int i = 0; i < n; ++i) {
    const double target = s[fine] * i / n;
    while (s[k + 1] < target) ++k;
    const double t = 2 * kPi * (k + (target - s[k]) / (s[k + 1] - s[k])) / fine;
    x[2 * i] = a * std::cos(t);
    x[2 * i + 1] = b * std::sin(t);
  }
  return x;
}

// ---- 2D: ring bending ----
// Elastica, c0 = 0: E = B/2 int c^2 ds. The reference circle (N particles, alpha0 = 180 deg):
// E = pi B / r; discrete/continuum = N tan^2(pi/N) / (pi sin(pi/N)) = 1 + (5/6)(pi/N)^2 + ...
// An ellipse of axes ratio 1.5 with the circle's perimeter (links at their rest length), particles
// at equal arc length, against B/2 int c^2 ds by quadrature. Measured circle / ellipse:
// 1.003298 / 1.003738 (N 50), 1.000823 / 1.000935 (100), 1.000051 / 1.000058 (400),
// 1.000003 / 1.000004 (1600): converging as 1/N^2 (0.83 and 0.95 (pi/N)^2).
TEST(PhysicalModuli, RingBendingModulusMatchesCircleAndEllipse) {
  // Ellipse of the circle's perimeter (r = 3 um), semi-axes 1.5 b and b: b by bisection.
  double lo = 1.0, hi = 3.0, per = 0, bend = 0;
  for (int it = 0; it < 50; ++it) {
    const double b = 0.5 * (lo + hi);
    ellipse_ring(1.5 * b, b, 8, &per, &bend);
    (per > 2 * kPi * 3.0 ? hi : lo) = b;
  }
  double previous = 1.0;
  for (int n : {50, 100, 400, 1600}) {
    const ModelParameters p = ring_params(n);
    Membrane circle = make_ring(n, p.radius_um);
    const PhysicalModuli mod = physical_moduli(p, circle);
    const EnergyModel model = build_energy_model(circle, p);
    const double x2 = (kPi / n) * (kPi / n);
    const double circle_ratio = term_energy(model, "bending", circle.reference) / (kPi * mod.line_bending_modulus / p.radius_um);
    EXPECT_NEAR(circle_ratio, 1.0, x2) << n;
    const Eigen::VectorXd x = ellipse_ring(1.5 * lo, lo, n, &per, &bend);
    const double ellipse_ratio = term_energy(model, "bending", x) / (0.5 * mod.line_bending_modulus * bend);
    std::printf("  [moduli] ring N=%d: circle discrete/continuum %.6f, ellipse (1.5:1) %.6f\n", n, circle_ratio, ellipse_ratio);
    EXPECT_NEAR(ellipse_ratio, 1.0, 1.5 * x2) << n;  // measured 0.95 (pi/N)^2
    if (n > 50) {
      EXPECT_LT(std::abs(ellipse_ratio - 1.0), 0.3 * std::abs(previous - 1.0)) << "1/N^2 convergence, N = " << n;
    }
    previous = ellipse_ratio;
  }
}

// ---- 2D: section area penalty ----
// E_a = k_a/2 ((A - A_ref)/A_ref)^2: at A = (1 + delta) A_ref the 2D pressure -dE_a/dA is -beta_A delta.
TEST(PhysicalModuli, SectionAreaStiffnessIsThePressurePerRelativeAreaChange) {
  ModelParameters p = ring_params(100);
  p.reduction = 0.48;
  const Membrane circle = make_ring(p.n, p.radius_um);
  const PhysicalModuli mod = physical_moduli(p, circle);
  const EnergyModel model = build_energy_model(circle, p);
  const double a_circle = RingArea::signed_area(cs(circle.reference));
  const double delta = 0.02, h = 1e-4;
  auto at = [&](double rel) {
    const double s = std::sqrt(rel * p.reduction);
    const Eigen::VectorXd x = s * circle.reference;
    return std::array<double, 2>{term_energy(model, "area", x), s * s * a_circle};
  };
  const auto hi = at(1 + delta + h), lo = at(1 + delta - h);
  EXPECT_NEAR(-(hi[0] - lo[0]) / (hi[1] - lo[1]) / (-mod.section_area_stiffness * delta), 1.0, 1e-6);
}

// ---- JSON ----
TEST(PhysicalModuli, JsonGivesSiValuesWithRelationAndSource) {
  const Preset& t33 = find_preset("T3.3");
  ModelParameters literal = t33.params;
  literal.mode = CoefficientMode::Literal;
  const PhysicalModuli m = physical_moduli(literal);
  const auto j = physical_moduli_json(m);
  EXPECT_EQ(j["coefficient_mode"], "literal");
  // The preset's own reading (moduli mode) has the same moduli at its table's N; its k_A is per
  // triangle (K_A / A0), so the per-interaction mean differs from the table's single k_A.
  const auto jm = physical_moduli_json(physical_moduli(t33.params));
  EXPECT_EQ(jm["coefficient_mode"], "moduli");
  EXPECT_EQ(jm["table_n"], 482);
  for (const char* key : {"shear_modulus_uN_per_m", "area_modulus_local_area_N_per_m", "bending_modulus_J", "volume_stiffness_Pa"})
    EXPECT_NEAR(jm[key]["value"].get<double>(), j[key]["value"].get<double>(), 1e-12 * j[key]["value"].get<double>()) << key;
  EXPECT_NE(jm["coefficient_rules"]["k_A"].get<std::string>().find("k_A = K_A / A0 per triangle"), std::string::npos);
  EXPECT_EQ(j["dim"], 3);
  EXPECT_EQ(j["n"], 482);
  // 1.8e-3 N/m -> mu = sqrt(3)/4 * 1.8e-3 N/m = 779.4 uN/m; kappa = sqrt(3)/8 * 1.8e-14 J.
  EXPECT_NEAR(j["shear_modulus_uN_per_m"]["value"].get<double>(), std::sqrt(3.0) / 4 * 1.8e-3 * 1e6, 1e-9);
  EXPECT_NEAR(j["bending_modulus_J"]["value"].get<double>() / (std::sqrt(3.0) / 8 * 1.8e-14), 1.0, 1e-12);
  EXPECT_NEAR(j["per_interaction"]["k_A_J_per_m4"].get<double>() / 1.8e12, 1.0, 1e-12);
  for (const char* key : {"shear_modulus_uN_per_m", "area_modulus_N_per_m", "area_modulus_springs_N_per_m",
                          "area_modulus_local_area_N_per_m", "young_modulus_2d_uN_per_m", "poisson_ratio", "bending_modulus_J",
                          "gaussian_modulus_J", "volume_stiffness_Pa", "fvk_number"}) {
    ASSERT_TRUE(j.contains(key)) << key;
    EXPECT_FALSE(j[key]["relation"].get<std::string>().empty()) << key;
    EXPECT_FALSE(j[key]["source"].get<std::string>().empty()) << key;
  }
  const auto r = physical_moduli_json(physical_moduli(find_preset("T4.1-2D").params));
  for (const char* key : {"line_stretch_modulus_N", "line_bending_modulus_J_m", "section_area_stiffness_N_per_m"})
    EXPECT_TRUE(r.contains(key)) << key;
  EXPECT_FALSE(r.contains("shear_modulus_uN_per_m"));
  // Undefined values are null, not NaN text.
  ModelParameters zero = t33.params;
  zero.k_stretch = zero.k_area = 0.0;
  EXPECT_TRUE(physical_moduli_json(physical_moduli(zero))["poisson_ratio"]["value"].is_null());
}

}  // namespace
}  // namespace erythro
