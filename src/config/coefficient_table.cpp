#include "erythro/config/coefficient_table.hpp"

#include <cmath>

#include <fmt/format.h>

#include "erythro/core/error.hpp"
#include "erythro/core/units.hpp"

namespace erythro {
namespace {

constexpr double kNPerM = units::N / units::m;                                 // pN/um in 1 N/m (1e6)
constexpr double kJPerM4 = units::J / (units::m * units::m * units::m * units::m);  // pN/um^3 in 1 J/m^4 (1e-6)

// k_a (2D) is a global area penalty, an energy; k_A (3D) is a local area stiffness, J/m^4.
// The bending coefficients are per radian (tan^2 form); `erythro moduli` writes them as J.
constexpr CoefficientRow kTable[] = {
    // key   dim kind                            SI       internal     internal/SI local  member                         summary.json     moduli
    {"k_l", 2, QuantityKind::StretchStiffness, "N/m", "pN/um", kNPerM, true, &ModelParameters::k_stretch, "k_l_N_per_m", "k_l_N_per_m"},
    {"k_L", 3, QuantityKind::StretchStiffness, "N/m", "pN/um", kNPerM, true, &ModelParameters::k_stretch, "k_L_N_per_m", "k_L_N_per_m"},
    {"k_b", 2, QuantityKind::BendingStiffness, "J/rad", "pN*um/rad", units::J, true, &ModelParameters::k_bend, "k_b_J_per_rad", "k_b_J"},
    {"k_B", 3, QuantityKind::BendingStiffness, "J/rad", "pN*um/rad", units::J, true, &ModelParameters::k_bend, "k_B_J_per_rad", "k_B_J"},
    {"k_a", 2, QuantityKind::Energy, "J", "pN*um", units::J, false, &ModelParameters::k_area, "k_a_J", "k_a_J"},
    {"k_A", 3, QuantityKind::AreaStiffness, "J/m^4", "pN/um^3", kJPerM4, true, &ModelParameters::k_area, "k_A_J_per_m4", "k_A_J_per_m4"},
    {"k_V", 3, QuantityKind::Energy, "J", "pN*um", units::J, false, &ModelParameters::k_volume, "k_V_J", "k_V_J"},
};

}  // namespace

std::span<const CoefficientRow> coefficient_table() { return kTable; }

std::vector<const CoefficientRow*> coefficient_rows(int dim) {
  std::vector<const CoefficientRow*> out;
  for (const CoefficientRow& row : kTable)
    if (row.dim == dim) out.push_back(&row);
  return out;
}

std::vector<std::string_view> coefficient_keys(int dim) {
  std::vector<std::string_view> out;
  for (const CoefficientRow* row : coefficient_rows(dim)) out.push_back(row->key);
  return out;
}

const CoefficientRow* find_coefficient(std::string_view key) {
  for (const CoefficientRow& row : kTable)
    if (row.key == key) return &row;
  return nullptr;
}

const CoefficientRow* find_coefficient(std::string_view key, int dim) {
  const CoefficientRow* row = find_coefficient(key);
  return row != nullptr && row->dim == dim ? row : nullptr;
}

double coefficient_si(const CoefficientRow& row, const ModelParameters& params) {
  return params.*row.member / row.internal_per_si;
}

ModelParameters per_interaction_coefficients(const ModelParameters& params) {
  ModelParameters out = params;
  const double f = params.local_factor();
  for (const CoefficientRow* row : coefficient_rows(params.dim))
    if (row->local) out.*row->member = f * params.*row->member;
  out.scaling = CoefficientScaling::None;
  return out;
}

void check_coefficient(const CoefficientRow& row, const ModelParameters& params) {
  const double internal = params.*row.member;
  if (std::isfinite(internal) && internal >= 0.0) return;
  // 1 / internal_per_si is the SI unit's size in internal units' terms (1e-6, 1e-18, 1e6: each
  // exactly the double of the decimal literal).
  throw InputError(std::string(row.key),
                   fmt::format("{:g} {} ({:g} {})", internal * (1.0 / row.internal_per_si), row.si_unit, internal,
                               row.internal_unit),
                   fmt::format("a finite coefficient >= 0 (in {} or {})", row.si_unit, row.internal_unit));
}

}  // namespace erythro
