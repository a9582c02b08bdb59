#include "erythro/config/moduli_table.hpp"

#include "erythro/core/units.hpp"

namespace erythro {
namespace {

constexpr double kNPerM = units::N / units::m;  // pN/um in 1 N/m (1e6)

constexpr ModulusRow kTable[] = {
    // key      dim kind                          SI      internal   internal/SI member                   sets   summary.json         meaning
    {"mu", 3, QuantityKind::StretchStiffness, "N/m", "pN/um", kNPerM, &MembraneModuli::mu, "k_L", "mu_N_per_m", "shear modulus"},
    {"K", 3, QuantityKind::StretchStiffness, "N/m", "pN/um", kNPerM, &MembraneModuli::K, "k_A", "K_N_per_m",
     "area-compression modulus (springs' share plus the local-area term's)"},
    {"K_A", 3, QuantityKind::StretchStiffness, "N/m", "pN/um", kNPerM, &MembraneModuli::K_A, "k_A", "K_A_N_per_m",
     "local-area term's share of the area-compression modulus"},
    {"nu", 3, QuantityKind::Dimensionless, "", "", 1.0, &MembraneModuli::nu, "k_A", "nu", "2D Poisson ratio"},
    {"kappa", 3, QuantityKind::Energy, "J", "pN*um", units::J, &MembraneModuli::kappa, "k_B", "kappa_J", "bending modulus"},
    {"beta_V", 3, QuantityKind::Pressure, "Pa", "pN/um^2", units::Pa, &MembraneModuli::beta_V, "k_V", "beta_V_Pa",
     "volume stiffness (pressure per relative volume change)"},
    {"K_l", 2, QuantityKind::Force, "N", "pN", units::N, &MembraneModuli::K_l, "k_l", "K_l_N", "line-stretch modulus"},
    {"B", 2, QuantityKind::LineBending, "J*m", "pN*um^2", 1e24, &MembraneModuli::B, "k_b", "B_J_m", "line-bending modulus"},
    {"beta_A", 2, QuantityKind::StretchStiffness, "N/m", "pN/um", kNPerM, &MembraneModuli::beta_A, "k_a", "beta_A_N_per_m",
     "section-area stiffness (2D pressure per relative area change)"},
};

}  // namespace

std::span<const ModulusRow> moduli_table() { return kTable; }

std::vector<const ModulusRow*> modulus_rows(int dim) {
  std::vector<const ModulusRow*> out;
  for (const ModulusRow& row : kTable)
    if (row.dim == dim) out.push_back(&row);
  return out;
}

std::vector<std::string_view> modulus_keys(int dim) {
  std::vector<std::string_view> out;
  for (const ModulusRow* row : modulus_rows(dim)) out.push_back(row->key);
  return out;
}

const ModulusRow* find_modulus(std::string_view key) {
  for (const ModulusRow& row : kTable)
    if (row.key == key) return &row;
  return nullptr;
}

std::vector<const ModulusRow*> given_moduli_of(const ModelParameters& params, std::string_view coefficient_key) {
  std::vector<const ModulusRow*> out;
  for (const ModulusRow* row : modulus_rows(params.dim))
    if (row->coefficient == coefficient_key && (params.moduli.*row->member).has_value()) out.push_back(row);
  return out;
}

}  // namespace erythro
