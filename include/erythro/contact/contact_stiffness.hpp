#pragma once
#include "erythro/config/model_parameters.hpp"
#include "erythro/mesh/membrane.hpp"

namespace erythro {

// The default penalty stiffness of probe and substrate contact (thesis Eq. 4.2), pN/um:
// factor * k_b / l^2, with k_b the per-interaction bending coefficient (params.k_bend times
// params.local_factor(), pN*um) and l the mean edge length of the membrane's current shape (um).
// Like the thesis's k_con = 1e20 m^-2 * k_b (Sec. 4.2.3) it follows the bending stiffness, so it
// stays dominant when the coefficients are varied; dividing by l^2 instead of a fixed 1 m^2 keeps
// it the same multiple of the membrane's stiffest (bending) mode on any mesh. The factor was chosen
// by the contact-stiffness sensitivity study (docs/studies/indentation-sensitivity.md).
inline constexpr double kDefaultContactFactor = 100;
double default_contact_stiffness(const ModelParameters& params, const Membrane& membrane,
                                 double factor = kDefaultContactFactor);

// Mean edge (3D) or link (2D) length of the membrane's current positions, um.
double mean_edge_length(const Membrane& membrane);

}  // namespace erythro
