#pragma once
// The physical moduli a model may be given in place of its coefficients (issue: moduli in,
// coefficients out): one row per modulus and dimension, as the coefficient table
// (config/coefficient_table.hpp) has one per coefficient. Everything that names, reads, checks or
// writes a given modulus comes from here: the [model] keys of case files and `--set`, study and
// calibration files (set.KEY), ModelOverrides::moduli, MembraneModuli's validation and the
// "moduli_given" block of summary.json. How a modulus becomes the per-element coefficients of a
// mesh: energy/interaction_coefficients.hpp (the relations of `erythro moduli`,
// docs/studies/moduli.md).
#include <span>
#include <string_view>
#include <vector>

#include "erythro/config/model_parameters.hpp"
#include "erythro/config/quantity.hpp"

namespace erythro {

struct ModulusRow {
  std::string_view key;            // the [model] / --set key and InputError field, e.g. "mu"
  int dim;                         // 2 (ring) or 3 (surface)
  QuantityKind kind;               // the units parse_quantity accepts
  std::string_view si_unit;        // SI unit of outputs and messages, e.g. "N/m"
  std::string_view internal_unit;  // = internal_unit(kind), e.g. "pN/um"
  double internal_per_si;          // internal units in one si_unit: SI = internal / this
  std::optional<double> MembraneModuli::*member;  // where the value is stored, in internal_unit
  std::string_view coefficient;    // the coefficient-table key of the term it sets, e.g. "k_L"
  std::string_view json_key;       // key in summary.json's "moduli_given" block (value in si_unit)
  std::string_view meaning;        // e.g. "shear modulus"
};

// Every row: 3D mu, K, K_A, nu, kappa, beta_V; 2D K_l, B, beta_A.
std::span<const ModulusRow> moduli_table();
// The rows of a dim-dimensional model, in that order.
std::vector<const ModulusRow*> modulus_rows(int dim);
std::vector<std::string_view> modulus_keys(int dim);
// The row whose key is `key`, of either dimension; nullptr if there is none.
const ModulusRow* find_modulus(std::string_view key);

// The given moduli's rows of params' dimension that set the coefficient `coefficient_key`.
std::vector<const ModulusRow*> given_moduli_of(const ModelParameters& params, std::string_view coefficient_key);

}  // namespace erythro
