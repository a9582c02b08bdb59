#pragma once
// The continuum moduli equivalent to a CGPM coefficient set: what a membrane of the model's
// energy (thesis Eqs. 3.4-3.14) is, in the language of 2D elasticity and Helfrich bending, so
// that a preset can be set beside measured red-cell moduli. Each relation, its source and its
// numerical check (tests/analysis/physical_moduli_test.cpp) are listed with the value in
// PhysicalModuli::entries; docs/studies/moduli.md has the derivations and measured ratios.
//
// The moduli are those of the per-interaction coefficients the energy model uses
// (build_energy_model, energy/interaction_coefficients: the coefficient mode, the k/N switch
// counted for the membrane's particles, any moduli given), from the element-wise sums (3D K_A =
// sum k_A A0^2 / sum A0; 2D K_l = sum k_l l0^2 / sum l0, B = sum k_b lb^2 / (4 sum lb)). They
// are small-deformation moduli about the reference (stress-free) network: the springs at their
// rest lengths, the hinges at alpha0. Per-interaction fields (InteractionFields) are not included.
#include <string>
#include <vector>

#include "erythro/config/model_parameters.hpp"
#include "erythro/mesh/membrane.hpp"

namespace erythro {

// One reported quantity in SI, with how it follows from the coefficients and where that comes from.
struct ModulusEntry {
  std::string key;       // JSON key: the quantity and its SI unit, e.g. "shear_modulus_uN_per_m"
  std::string symbol;    // e.g. "mu"
  double value = 0.0;    // in the unit the key names (NaN where undefined, e.g. nu with K + mu = 0)
  std::string relation;  // the formula in the thesis's symbols, e.g. "mu = sqrt(3)/4 k_L"
  std::string source;    // literature, and what verifies it numerically
};

struct PhysicalModuli {
  int dim = 3;                        // 2 (ring) or 3 (surface)
  int n = 0;                          // particles the per-interaction coefficients were counted for
  double local_factor = 1.0;          // ModelParameters::local_factor() at n (1, n or 1/n)
  CoefficientMode mode = CoefficientMode::Literal;  // how the coefficients were read (ModelParameters::mode)
  int table_n = 0;                    // the N they were given for (ModelParameters::coefficient_n)
  std::vector<std::string> rules;     // per coefficient row: how its per-interaction values were obtained

  // The per-interaction coefficients, each the mean over its interactions (mean_coefficients,
  // energy/interaction_coefficients.hpp), internal units (core/units.hpp): k_L (3D) / k_l (2D) per
  // edge/link, pN/um; k_B / k_b per hinge/particle, pN*um (per rad, tan^2 form); 3D k_A per
  // triangle, pN/um^3; 2D k_a (global), pN*um; 3D k_V (global), pN*um. Its scaling is None.
  ModelParameters per_interaction;

  // The reference network the moduli are taken about.
  double radius_um = 0.0;             // radius of the reference sphere/circle, um
  double mean_link_length_um = 0.0;   // mean reference edge (3D) / link (2D) length, um
  double weighted_link_length_um = 0.0;  // 2D: <l0^2>/<l0>, um (= l0 for equal links); 3D: 0
  double weighted_triangle_area_um2 = 0.0;  // 3D: <A0^2>/<A0>, um^2 (= A0 for equal triangles); 2D: 0
  double reference_area_um2 = 0.0;    // 3D: total reference surface area; 2D: A_ref = R_A * A(polygon); um^2
  double reference_volume_um3 = 0.0;  // 3D: V_ref = R_V * V(reference polyhedron), um^3; 2D: 0

  // 3D surface (zero in 2D). In-plane moduli pN/um (1 pN/um = 1 uN/m = 1e-6 N/m); bending pN*um
  // (1 pN*um = 1e-18 J).
  double shear_modulus = 0.0;         // mu = sqrt(3)/4 k_L, pN/um
  double area_modulus_stretch = 0.0;  // K_L = sqrt(3)/2 k_L (the springs' share of K), pN/um
  double area_modulus_local = 0.0;    // K_A = k_A <A0^2>/<A0> (the local-area term's share), pN/um
  double area_modulus = 0.0;          // K = K_L + K_A, pN/um
  double young_modulus_2d = 0.0;      // Y = 4 K mu / (K + mu), pN/um
  double poisson_ratio = 0.0;         // nu = (K - mu) / (K + mu), dimensionless (NaN if K + mu = 0)
  double bending_modulus = 0.0;       // kappa = sqrt(3)/8 k_B, pN*um
  double gaussian_modulus = 0.0;      // kappa_G = -(4/3) kappa, pN*um
  double volume_stiffness = 0.0;      // beta_V = k_V / V_ref, pN/um^2 (= Pa)
  double fvk_number = 0.0;            // Foeppl-von Karman number Y r^2 / kappa, dimensionless (inf if kappa = 0)

  // 2D ring (zero in 3D).
  double line_stretch_modulus = 0.0;  // K_l = k_l <l0^2>/<l0>, pN (a rod's EA)
  double line_bending_modulus = 0.0;  // B = k_b l0 / 4, pN*um^2 (1 pN*um^2 = 1e-24 J*m)
  double section_area_stiffness = 0.0;  // beta_A = k_a / A_ref, pN/um (= uN/m; a 2D pressure)

  std::vector<ModulusEntry> entries;  // the moduli above in SI, each with its relation and source
  std::vector<std::string> notes;     // what the moduli do not cover for this parameter set
};

// The moduli of `params` about membrane.reference (its rest lengths, triangle areas, volume or
// area; the local factor counted for membrane.num_particles(), as build_energy_model does).
// Throws InputError if params.dim != membrane.dim.
PhysicalModuli physical_moduli(const ModelParameters& params, const Membrane& membrane);

// The same about the initial circle/sphere of params (params.n particles, params.radius_um):
// make_ring / make_sphere_with_count (InputError for a count no geodesic sphere has).
PhysicalModuli physical_moduli(const ModelParameters& params);

}  // namespace erythro
