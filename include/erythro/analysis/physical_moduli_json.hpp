#pragma once
#include <nlohmann/json.hpp>

#include "erythro/analysis/physical_moduli.hpp"

namespace erythro {

// The moduli as the `physical_moduli` block of a summary: dim, n, local_factor,
// per_interaction (the coefficients the energy uses, SI: k_L_N_per_m, k_B_J, k_A_J_per_m4, k_V_J
// or k_l_N_per_m, k_b_J, k_a_J), reference (the network the moduli are taken about), then one
// object per modulus under its SI key ({symbol, value, relation, source}; value null where
// undefined), and notes.
nlohmann::ordered_json physical_moduli_json(const PhysicalModuli& moduli);

}  // namespace erythro
