#pragma once
// JSON records every scenario's summary.json shares, so each command reports them the same way.
#include <nlohmann/json.hpp>

#include "erythro/config/model_parameters.hpp"
#include "erythro/minimize/minimizer.hpp"

namespace erythro {

// The coefficients in the thesis's SI units with the unit in each key (k_L_N_per_m, ...).
nlohmann::ordered_json model_parameters_json(const ModelParameters& params);
// termination, message, iterations, evaluations, energy_J, max_force_pN, force_tolerance_pN, wall_s.
nlohmann::ordered_json minimizer_summary_json(const MinimizerSummary& summary);
// v, or null when v is not finite (JSON has no NaN or infinity).
nlohmann::ordered_json number_or_null(double v);

}  // namespace erythro
