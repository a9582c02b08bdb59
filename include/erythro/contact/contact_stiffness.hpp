#pragma once
#include "erythro/config/model_parameters.hpp"
#include "erythro/mesh/membrane.hpp"

namespace erythro {

// The default penalty stiffness of probe and substrate contact (thesis Eq. 4.2), pN/um:
// factor * k_b / (l * r), with k_b the mean per-interaction bending coefficient (pN*um; literal and
// thesis-transfer coefficients as this membrane gets them, a bending term given by its modulus
// (Moduli mode, kappa or B given) as the mesh of the table's N gets it), l the mean edge length of the membrane's current shape (um) and r
// the reference radius (um). Like the thesis's k_con = 1e20 m^-2 * k_b (Sec. 4.2.3) it follows the
// bending stiffness, so that it stays dominant when the coefficients are varied. It grows as 1/l
// under refinement, like the load each contacting particle no longer carries (the contact force
// spreads over ~1/l particles), so the penetration stays a similar fraction of the edge; a 1/l^2
// rule made the 2D ring at N = 1600 ~12000 N/m stiff and stalled its minimisation. The factor
// was chosen by the contact-stiffness sensitivity study (docs/studies/indentation.md).
inline constexpr double kDefaultContactFactor = 1000;
double default_contact_stiffness(const ModelParameters& params, const Membrane& membrane,
                                 double factor = kDefaultContactFactor);

// Mean edge (3D) or link (2D) length of the membrane's current positions, um.
double mean_edge_length(const Membrane& membrane);

}  // namespace erythro
