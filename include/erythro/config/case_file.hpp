#pragma once
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>

#include "erythro/config/model_parameters.hpp"
#include "erythro/config/rest_start.hpp"

namespace erythro {

// Values a case file or the command line may override on top of a preset. Internal units.
struct ModelOverrides {
  std::optional<int> n;
  std::optional<double> radius_um;
  std::optional<double> reduction;   // R_A / R_V
  // Coefficients given, by coefficient-table key (e.g. "k_L"; config/coefficient_table.hpp), each
  // in its row's internal unit. A key of a row of the other dimension is refused by apply_overrides.
  std::map<std::string, double, std::less<>> coefficients;
  // Physical moduli given, by moduli-table key (e.g. "mu"; config/moduli_table.hpp), internal
  // units. A modulus and the coefficient of its term (mu and k_L) in one set are refused by
  // apply_overrides.
  std::map<std::string, double, std::less<>> moduli;
  std::optional<double> alpha0_deg;
  std::optional<CoefficientScaling> scaling;
  std::optional<CoefficientMode> mode;  // [model] coefficients = "moduli" | "literal" | "thesis_transfer"
  // The membrane model and its family's parameters (config/model_family.hpp): `model = NAME`, the
  // numeric keys of field_model_rows() by key (internal units; theta0 in degrees), and the two
  // named choices. A family's key given to another family, or to the CGPM, is refused by
  // apply_overrides.
  std::optional<ModelFamily> family;
  std::map<std::string, double, std::less<>> field;
  std::optional<SpringLaw> spring;
  std::optional<ReferenceShape> reference_shape;
};

// Run settings a case file may give (all optional; defaults live with the scenario).
struct RunSettings {
  std::optional<int> refine;                 // number of adaptive refinements (>= 0)
  std::optional<std::string> minimizer;      // "fire", "lbfgs", "damped", "newton" or "lbfgs-newton" (unset: default_rest_minimizer)
  std::optional<double> force_tolerance;     // relative to the force scale, > 0
  std::optional<long> max_iterations;        // > 0
  std::optional<std::uint64_t> seed;         // perturbation seed
  std::optional<double> perturbation_um;     // amplitude of the symmetry-breaking perturbation, >= 0
  std::optional<int> snapshot_every;         // iterations between VTK snapshots, >= 0 (0 = none)
  std::optional<StartSpec> start;            // "sphere", "preset:NAME" or a mesh file (parse_start); overrides the preset's
  std::optional<std::string> coarse_start;   // "auto", "off" or the smallest coarse level's particle count (--coarse-start)
  std::optional<std::string> multilevel;     // "auto", "off" or the smallest level solved by multilevel cycles (--multilevel)
};

// Morphology settings (thesis Ch. 7, App. C) a case file's [morphology] table or the command
// line may give: a named stage (find_stage) and/or explicit values overriding it. Internal units.
//   stage = "echinocyte-II"                       (a stage of stage_names())
//   N_spic = 17, r_spic = "0.25 um", L_spic = "0.87 um", N_web = 2      (spicule regions)
//   N_sec = 8, d0 = "50 nm", k_d = "100 J", dP_ref = "0.43 um", L_i = "1.2 um"   (2D leaflet term)
//   k_r = "1e-19 J", da0 = 1.2                    (3D area-difference elasticity)
struct MorphologySettings {
  std::optional<std::string> stage;
  std::optional<int> n_spic, n_web, n_sec;
  std::optional<double> r_spic_um, l_spic_um, d0_um, k_d, dp_ref_um, l_i_um, k_r, da0;
  bool empty() const;
};
// The keys of [morphology], in documentation order: as a list, and joined ("stage, N_spic, ...").
std::vector<std::string_view> morphology_key_names();
std::string morphology_keys();
// One "KEY=VALUE" morphology setting (the [morphology] keys and units), stored into out. Throws
// InputError naming "--morphology KEY" for an unknown key or a bad value.
void parse_morphology_setting(std::string_view assignment, MorphologySettings& out);
// params with the settings applied: the stage's morphology first, then the
// explicit values; then validate()d (check_count as in ModelParameters::validate).
ModelParameters apply_morphology(ModelParameters params, const MorphologySettings& settings, bool check_count = true);

// A TOML case file:
//   [case]   scenario = "rest", preset = "T3.3"            (both required; scenario: a registry
//            scenario with case_file, config/scenario_registry.hpp: rest or shape)
//   [model]  n = 482, radius = "3.3 um", R_V = 0.6, k_L = "2.1e-4 N/m", k_B = "5.3e-15 J/rad",
//            k_A = "1.4e11 J/m^4", k_V = "7e-10 J", alpha0 = "180 deg", scaling = "none",
//            coefficients = "moduli" (or "literal", "thesis_transfer"), and physical moduli in place
//            of a term's coefficient: mu = "6 uN/m", K_A = "0.3 N/m" (or K, or nu = 0.99),
//            kappa = "2e-19 J", beta_V = "1e5 Pa"
//            (2D: R_A, k_l, k_b, k_a, K_l = "5.7 uN", B = "1.9e-22 J*m", beta_A = "17 N/m" instead;
//            names of the other dimension are refused)
//   [morphology] (optional; scenario "shape" or "rest") the MorphologySettings keys above
//   [run]    refine = 1, minimizer = "fire", force_tolerance = 1e-6, max_iterations = 200000,
//            seed = 1, perturbation = "1 nm", snapshot_every = 500
// Unknown tables or keys, wrong types, wrong or missing units and out-of-range values throw
// InputError naming "<file>: <table>.<key>", the value and what is allowed.
struct CaseFile {
  std::string scenario;
  std::string preset;
  ModelOverrides model;
  MorphologySettings morphology;
  RunSettings run;
};
CaseFile parse_case_toml(std::string_view text, std::string_view source_name);
CaseFile load_case_file(const std::filesystem::path& path);

// One command-line model setting "KEY=VALUE" with the case file's [model] keys and units, e.g.
// "k_B=5.3e-15 J/rad", "n=1922", "R_V=0.6", stored into out. Throws InputError naming
// "--set KEY" for an unknown key, a key of the other dimension, or a bad value.
void parse_model_setting(std::string_view assignment, int dim, ModelOverrides& out);

// The stiffness keys that --scale takes: the coefficient table's keys (2D k_l, k_b, k_a; 3D k_L,
// k_B, k_A, k_V), then the moduli that scale one term (2D K_l, B, beta_A; 3D mu, K_A, kappa, beta_V).
std::vector<std::string_view> stiffness_keys(int dim);

// Multiplies one term's stiffness by a factor: "KEY=FACTOR" with KEY one of the stiffness keys of
// params' dimension, FACTOR a finite number > 0. A term given by its modulus has the modulus
// scaled (k_L or mu scales mu; k_A or K_A scales K_A; a term given by K or nu is refused: scale
// needs the local-area share). Used by the parametric studies (thesis Fig. 4.9, 4.10: each
// coefficient 0.1x-10x).
void scale_coefficient(ModelParameters& params, std::string_view assignment);

// base with the overrides applied, then validate()d. A coefficient key that is not one of
// base.dim's rows throws InputError naming it; so does a modulus given with its term's coefficient
// (mu with k_L, kappa with k_B, K / K_A / nu with k_A, beta_V with k_V; 2D K_l with k_l, B with
// k_b, beta_A with k_a). A coefficient given replaces a modulus base had for its term.
ModelParameters apply_overrides(ModelParameters base, const ModelOverrides& overrides);

}  // namespace erythro
