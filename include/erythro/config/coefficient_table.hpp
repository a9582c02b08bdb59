#pragma once
// The one table of the model's energy coefficients (thesis Tables 3.1-3.3): one row per
// coefficient and dimension. Everything that names, reads, scales, checks or writes a
// coefficient is derived from it: the [model] keys of presets and case files and `--set`
// (config/model_keys), `--scale` and the stiffness key lists (case_file), ModelOverrides,
// ModelParameters::validate, the "model" block of summary.json (io/run_json), the
// per-interaction coefficients of build_energy_model and physical_moduli, and the
// "per_interaction" block of `erythro moduli`. Adding a coefficient is one row here plus its
// ModelParameters field and its energy term.
//
// The non-coefficient model keys (n, radius, R_A/R_V, alpha0, scaling) are not rows: each has its
// own type and range (config/model_keys.cpp lists them around the table's rows).
#include <span>
#include <string_view>
#include <vector>

#include "erythro/config/model_parameters.hpp"
#include "erythro/config/quantity.hpp"

namespace erythro {

struct CoefficientRow {
  std::string_view key;            // the thesis symbol, the [model]/--set/--scale key and the InputError field, e.g. "k_L"
  int dim;                         // the models that have it: 2 (ring) or 3 (surface)
  QuantityKind kind;               // the units parse_quantity accepts for it (config/quantity.hpp)
  std::string_view si_unit;        // SI unit of outputs and messages, e.g. "N/m"
  std::string_view internal_unit;  // internal unit (core/units.hpp), e.g. "pN/um"; = internal_unit(kind)
  double internal_per_si;          // internal units in one si_unit, e.g. 1e6 (pN/um per N/m): SI = internal / this
  bool local;                      // true: one coefficient per interaction (edge, hinge, triangle, particle),
                                   // multiplied by ModelParameters::local_factor() (--scaling); false: a global
                                   // penalty, never scaled
  double ModelParameters::*member; // where the value is stored, in internal_unit
  std::string_view json_key;       // key in summary.json's "model" block (value in si_unit), e.g. "k_L_N_per_m"
  std::string_view moduli_json_key;  // key in `erythro moduli`'s "per_interaction" block, e.g. "k_B_J"
};

// Every row, in documentation order with the two dimensions interleaved:
// k_l (2D), k_L (3D), k_b (2D), k_B (3D), k_a (2D), k_A (3D), k_V (3D).
std::span<const CoefficientRow> coefficient_table();

// The rows of a dim-dimensional model, in documentation order: 2D k_l, k_b, k_a; 3D k_L, k_B,
// k_A, k_V (none for another dim).
std::vector<const CoefficientRow*> coefficient_rows(int dim);
// Their keys (the same order).
std::vector<std::string_view> coefficient_keys(int dim);

// The row whose key is `key`, of either dimension; nullptr if there is none.
const CoefficientRow* find_coefficient(std::string_view key);
// The row whose key is `key` in a dim-dimensional model; nullptr if there is none.
const CoefficientRow* find_coefficient(std::string_view key, int dim);

// params.*row.member in the row's SI unit (internal / internal_per_si).
double coefficient_si(const CoefficientRow& row, const ModelParameters& params);

// params with each local coefficient of its dimension multiplied by params.local_factor() and
// scaling set to None: the per-interaction coefficients the energy terms use (global rows and
// all other fields as given). Idempotent.
ModelParameters per_interaction_coefficients(const ModelParameters& params);

// Throws InputError(row.key, "<SI value> <SI unit> (<internal value> <internal unit>)", "a finite
// coefficient >= 0 (in <SI unit> or <internal unit>)") if params.*row.member is negative or not
// finite, e.g. "invalid k_L = -0.001 N/m (-1000 pN/um): ...".
void check_coefficient(const CoefficientRow& row, const ModelParameters& params);

}  // namespace erythro
