#pragma once
// JSON records the loading scenarios' summaries (indent, stretch) share.
#include <nlohmann/json.hpp>

#include "erythro/config/model_parameters.hpp"
#include "erythro/minimize/minimizer.hpp"
#include "erythro/scenario/rest.hpp"

namespace erythro {

// The resting shape the loading started from: converged, diameter_um, thickness_max_um,
// thickness_min_um, branch, concavity, wall_s (and start_preset when it was a continuation).
nlohmann::ordered_json rest_record_json(const RestResult& rest, const std::string& start_preset = "");

// Adds model (the coefficients, SI), minimizer and force_tolerance_relative of the loading steps to j.
void add_loading_model_json(nlohmann::ordered_json& j, const ModelParameters& params, MinimizerKind kind,
                            const MinimizerOptions& options);

}  // namespace erythro
