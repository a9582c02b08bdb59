#pragma once
// Private to src/config. The model keys that presets and case files share ([model] table and
// preset tables), by dimension, and how each is read into ModelOverrides. The coefficients among
// them come from the coefficient table (erythro/config/coefficient_table.hpp).
#include <string>
#include <string_view>
#include <vector>

#include "erythro/config/case_file.hpp"
#include "toml_document.hpp"

namespace erythro::config_detail {

// Model keys of a dim-dimensional model, in documentation order:
//   2D: n, radius, R_A, k_l, k_b, k_a, K_l, B, beta_A, alpha0, scaling, coefficients;
//   3D: n, radius, R_V, k_L, k_B, k_A, k_V, mu, K, K_A, nu, kappa, beta_V, alpha0, scaling, coefficients.
std::vector<std::string_view> model_keys(int dim);
std::string join(const std::vector<std::string_view>& names);  // "a, b, c"

enum class ModelKeyStatus { Stored, OtherDimension, Unknown };
// Reads node (whose key names the model value) into out for a dim-dimensional model. Type and
// unit errors throw InputError(field, ...). Ranges are left to ModelParameters::validate().
// Returns OtherDimension for a key of the other dimension and Unknown for any other key; nothing
// is stored then.
ModelKeyStatus read_model_key(const TomlNode& node, int dim, const std::string& field, ModelOverrides& out);

}  // namespace erythro::config_detail
