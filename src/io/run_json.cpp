#include "erythro/io/run_json.hpp"

#include <cmath>

#include "erythro/core/units.hpp"

namespace erythro {

nlohmann::ordered_json model_parameters_json(const ModelParameters& p) {
  nlohmann::ordered_json c;
  c["radius_um"] = p.radius_um;
  if (p.dim == 2) {
    c["R_A"] = p.reduction;
    c["k_l_N_per_m"] = p.k_stretch / (units::N / units::m);
    c["k_b_J_per_rad"] = p.k_bend / units::J;
    c["k_a_J"] = p.k_area / units::J;
  } else {
    c["R_V"] = p.reduction;
    c["k_L_N_per_m"] = p.k_stretch / (units::N / units::m);
    c["k_B_J_per_rad"] = p.k_bend / units::J;
    c["k_A_J_per_m4"] = p.k_area / (units::J / std::pow(units::m, 4));
    c["k_V_J"] = p.k_volume / units::J;
  }
  c["alpha0_deg"] = p.alpha0_deg;
  c["scaling"] = to_string(p.scaling);
  c["local_factor"] = p.local_factor();
  return c;
}

nlohmann::ordered_json minimizer_summary_json(const MinimizerSummary& s) {
  nlohmann::ordered_json j;
  j["termination"] = to_string(s.termination);
  j["message"] = s.message;
  j["iterations"] = s.iterations;
  j["evaluations"] = s.evaluations;
  j["energy_J"] = units::to_joule(s.energy);
  j["max_force_pN"] = s.max_force;
  j["force_tolerance_pN"] = s.force_tolerance_abs;
  j["wall_s"] = s.wall_s;
  return j;
}

}  // namespace erythro
