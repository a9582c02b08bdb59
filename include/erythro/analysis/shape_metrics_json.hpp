#pragma once
#include <nlohmann/json.hpp>

#include "erythro/analysis/shape_metrics.hpp"

namespace erythro {

// Adds the shape metrics to a JSON object under their documented keys (diameter_um,
// thickness_max_um, thickness_min_um, area_um2 + volume_um3 (3D) or perimeter_um +
// section_area_um2 (2D), reduced_volume, branch, concavity, gyration_eigenvalues_um2,
// evans_fung and ponder {rms_um, max_um}), so every command reports them the same way.
void add_shape_metrics_json(nlohmann::ordered_json& j, const ShapeMetrics& metrics, const ProfileDeviation& evans_fung,
                            const ProfileDeviation& ponder);

}  // namespace erythro
