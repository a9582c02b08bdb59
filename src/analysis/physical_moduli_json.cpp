#include "erythro/analysis/physical_moduli_json.hpp"

#include <cmath>

#include "erythro/config/coefficient_table.hpp"
#include "erythro/core/units.hpp"

namespace erythro {

nlohmann::ordered_json physical_moduli_json(const PhysicalModuli& m) {
  using nlohmann::ordered_json;
  ordered_json j;
  j["dim"] = m.dim;
  j["n"] = m.n;
  j["local_factor"] = m.local_factor;
  j["coefficient_mode"] = to_string(m.mode);
  j["table_n"] = m.table_n;
  ordered_json k;
  ordered_json ref;
  ref["radius_um"] = m.radius_um;
  ref["mean_link_length_um"] = m.mean_link_length_um;
  for (const CoefficientRow* row : coefficient_rows(m.dim))
    k[std::string(row->moduli_json_key)] = coefficient_si(*row, m.per_interaction);
  if (m.dim == 3) {
    ref["weighted_triangle_area_um2"] = m.weighted_triangle_area_um2;
    ref["area_um2"] = m.reference_area_um2;
    ref["V_ref_um3"] = m.reference_volume_um3;
  } else {
    ref["weighted_link_length_um"] = m.weighted_link_length_um;
    ref["A_ref_um2"] = m.reference_area_um2;
  }
  j["per_interaction"] = k;  // means over the interactions (3D k_A, 2D k_l and k_b per element in moduli mode)
  ordered_json rules;
  const auto rows = coefficient_rows(m.dim);
  for (std::size_t i = 0; i < rows.size() && i < m.rules.size(); ++i) rules[std::string(rows[i]->key)] = m.rules[i];
  j["coefficient_rules"] = rules;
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
