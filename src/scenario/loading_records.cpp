#include "erythro/scenario/loading_records.hpp"

#include "erythro/analysis/physical_moduli.hpp"
#include "erythro/analysis/physical_moduli_json.hpp"
#include "erythro/io/run_json.hpp"

namespace erythro {

nlohmann::ordered_json rest_record_json(const RestResult& rest, const std::string& start_preset) {
  nlohmann::ordered_json rs;
  rs["converged"] = rest.converged;
  rs["diameter_um"] = rest.metrics.diameter_um;
  rs["thickness_max_um"] = rest.metrics.thickness_max_um;
  rs["thickness_min_um"] = rest.metrics.thickness_min_um;
  rs["branch"] = rest.metrics.branch;
  rs["concavity"] = rest.metrics.concavity;
  // The continuation's preset: given, or the branch control's kept start.
  std::string preset = start_preset;
  if (preset.empty() && rest.start && rest.start->used.kind == StartSpec::Kind::Preset) preset = rest.start->used.value;
  rs["start_preset"] = preset.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(preset);
  rs["wall_s"] = rest.wall_s;
  return rs;
}

void add_loading_model_json(nlohmann::ordered_json& j, const ModelParameters& params, const Membrane& rest_membrane,
                            MinimizerKind kind, const MinimizerOptions& options) {
  j["model"] = model_parameters_json(params);
  j["minimizer"] = to_string(kind);
  j["force_tolerance_relative"] = options.force_tolerance;
  j["physical_moduli"] = physical_moduli_json(physical_moduli(params, rest_membrane));
}

}  // namespace erythro
