#pragma once
// JSON records the loading scenarios' summaries (indent, stretch) share.
#include <nlohmann/json.hpp>

#include "erythro/config/model_parameters.hpp"
#include "erythro/io/run_json.hpp"
#include "erythro/minimize/minimizer.hpp"
#include "erythro/scenario/rest.hpp"

namespace erythro {

// The resting shape the loading started from: converged, diameter_um, thickness_max_um,
// thickness_min_um, branch, concavity, wall_s and start_preset (given, else the branch control's kept
// start when it is a continuation; null when none).
nlohmann::ordered_json rest_record_json(const RestResult& rest, const std::string& start_preset = "");

// Adds model (the coefficients, SI), minimizer and force_tolerance_relative of the loading steps,
// and physical_moduli (of params on the resting cell's mesh) to j.
void add_loading_model_json(nlohmann::ordered_json& j, const ModelParameters& params, const Membrane& rest_membrane,
                            MinimizerKind kind, const MinimizerOptions& options);

// The "steps" array of a loading's summary: per step the fields `fields(step, record)` writes,
// then its minimisation's summary (minimizer_summary_json). Step: a type with a `summary`.
template <class Step, class Fields>
nlohmann::ordered_json loading_steps_json(const std::vector<Step>& steps, Fields fields) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const Step& s : steps) {
    nlohmann::ordered_json sj;
    fields(s, sj);
    sj.update(minimizer_summary_json(s.summary));
    out.push_back(sj);
  }
  return out;
}

}  // namespace erythro
