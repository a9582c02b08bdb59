#include "erythro/analysis/physical_moduli_json.hpp"

#include <cmath>

#include "erythro/core/units.hpp"

namespace erythro {

nlohmann::ordered_json physical_moduli_json(const PhysicalModuli& m) {
  using nlohmann::ordered_json;
  constexpr double kPerUm = units::N / units::m;  // pN/um per N/m
  ordered_json j;
  j["dim"] = m.dim;
  j["n"] = m.n;
  j["local_factor"] = m.local_factor;
  ordered_json k;
  ordered_json ref;
  ref["radius_um"] = m.radius_um;
  ref["mean_link_length_um"] = m.mean_link_length_um;
  if (m.dim == 3) {
    k["k_L_N_per_m"] = m.k_stretch / kPerUm;
    k["k_B_J"] = m.k_bend / units::J;
    k["k_A_J_per_m4"] = m.k_area / (units::J / std::pow(units::m, 4));
    k["k_V_J"] = m.k_volume / units::J;
    ref["weighted_triangle_area_um2"] = m.weighted_triangle_area_um2;
    ref["area_um2"] = m.reference_area_um2;
    ref["V_ref_um3"] = m.reference_volume_um3;
  } else {
    k["k_l_N_per_m"] = m.k_stretch / kPerUm;
    k["k_b_J"] = m.k_bend / units::J;
    k["k_a_J"] = m.k_area / units::J;
    ref["weighted_link_length_um"] = m.weighted_link_length_um;
    ref["A_ref_um2"] = m.reference_area_um2;
  }
  j["per_interaction"] = k;
  j["reference"] = ref;
  for (const ModulusEntry& e : m.entries) {
    ordered_json ej;
    ej["symbol"] = e.symbol;
    ej["value"] = std::isfinite(e.value) ? ordered_json(e.value) : ordered_json(nullptr);
    ej["relation"] = e.relation;
    ej["source"] = e.source;
    j[e.key] = ej;
  }
  j["notes"] = m.notes;
  return j;
}

}  // namespace erythro
