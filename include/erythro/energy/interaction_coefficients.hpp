#pragma once
// Coefficients in, per-interaction coefficients out: what every energy term of a mesh gets from a
// ModelParameters, by its CoefficientMode (config/model_parameters.hpp) and any physical moduli
// given (config/moduli_table.hpp). The relations are those `erythro moduli` reports and
// docs/studies/moduli.md derives and verifies, applied per element of the actual mesh:
//   3D  k_L = 4 mu / sqrt(3) per edge; k_B = 8 kappa / sqrt(3) per hinge;
//       k_A = K_A / A0_t per triangle (each triangle contributes K_A/2 eps^2 A0_t: a homogeneous
//       local-area modulus); k_V = beta_V V_ref.
//   2D  k_l = K_l / l0_i per link; k_b = 4 B / lb_i per particle, lb_i = (l0_{i-1} + l0_i) / 2;
//       k_a = beta_A A_ref.
// In Moduli mode a term without a given modulus takes its modulus from its coefficient on the mesh
// of table_n particles (the preset's N; the initial circle/sphere of that count): mu = sqrt(3)/4
// k_L, K_A = k_A <A0^2>/<A0>, kappa = sqrt(3)/8 k_B, beta_V = k_V / V_ref; 2D K_l = k_l
// <l0^2>/<l0>, B = k_b <l0>/4, beta_A = k_a / A_ref, each at table_n. So a preset run at its own N
// gets its coefficients back (3D k_A then per triangle, with the same K_A) and at any other N the
// same moduli.
#include <string>
#include <vector>

#include "erythro/config/model_parameters.hpp"
#include "erythro/mesh/membrane.hpp"

namespace erythro {

// The stress-free reference network coefficients are resolved on (a membrane's reference).
struct ReferenceGeometry {
  int dim = 3;
  int n = 0;                          // particles
  std::vector<double> link_length;    // um: 2D per link i (i -> i+1); 3D per edge (SurfaceTopology::edges order)
  std::vector<double> bend_length;    // um: 2D per particle i, (l0_{i-1} + l0_i) / 2; 3D empty
  std::vector<double> triangle_area;  // um^2: 3D per triangle (SurfaceTopology::triangles order); 2D empty
  double enclosed = 0.0;              // 2D polygon area (um^2), 3D polyhedron volume (um^3), before R_A / R_V
};

// The geometry of membrane.reference.
ReferenceGeometry reference_geometry(const Membrane& membrane);
// The geometry of the initial circle (make_ring) or geodesic sphere (make_sphere_with_count) of n
// particles and radius radius_um; cached (thread-safe), as Moduli mode reads every table N's often.
const ReferenceGeometry& initial_reference_geometry(int dim, int n, double radius_um);

// The mesh the coefficients of params were given for: the initial circle/sphere of
// coefficient_n() particles and coefficient_radius_um() (a refined mesh of the same count is not
// it); nullptr when no initial mesh has that count (3D: not a geodesic count).
const ReferenceGeometry* table_reference_geometry(const ModelParameters& params);

// The per-interaction coefficients of one mesh, internal units (core/units.hpp), before any
// InteractionFields factors.
struct InteractionCoefficients {
  int dim = 3;
  int n = 0;                          // particles of the mesh
  CoefficientMode mode = CoefficientMode::Literal;
  int table_n = 0;                    // the N the coefficients were given for (ModelParameters::coefficient_n)
  std::vector<double> stretch;        // k_l per link / k_L per edge, pN/um
  std::vector<double> bend;           // k_b per particle / k_B per edge (hinge), pN*um/rad
  std::vector<double> area;           // 3D k_A per triangle, pN/um^3; 2D empty
  double global_area = 0.0;           // 2D k_a, pN*um (3D 0)
  double volume = 0.0;                // 3D k_V, pN*um (2D 0)
  double reference_enclosed = 0.0;    // 2D A_ref = R_A A(polygon), um^2; 3D V_ref = R_V V(polyhedron), um^3
  // The modulus each term was given by (given in ModelParameters::moduli, or in Moduli mode the
  // table's coefficient read as one), internal units; nullopt for a term following its coefficient
  // (Literal, ThesisTransfer). 3D: mu, K_A, kappa, beta_V; 2D: K_l, B, beta_A.
  MembraneModuli moduli;
  // Per coefficient row (coefficient_rows(dim) order): how its values were obtained, e.g.
  // "k_A = K_A / A0 per triangle; K_A = 0.005065 N/m from the table's k_A at N = 1922".
  std::vector<std::string> rules;
};

// Throws InputError: params.dim != geometry.dim; K (or nu) below the springs' share of the area
// modulus (K_A < 0).
InteractionCoefficients interaction_coefficients(const ModelParameters& params, const ReferenceGeometry& geometry);

// params with each coefficient replaced by the mean of its per-interaction values (scaling None,
// mode Literal, no moduli given): what reports and k_con (contact/contact_stiffness) use.
ModelParameters mean_coefficients(const ModelParameters& params, const InteractionCoefficients& c);

// The per-interaction coefficients' means of params on membrane (mean_coefficients of
// interaction_coefficients(params, reference_geometry(membrane))).
ModelParameters mean_coefficients(const ModelParameters& params, const Membrane& membrane);

}  // namespace erythro
