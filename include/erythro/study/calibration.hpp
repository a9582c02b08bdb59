#pragma once
// Calibration of stiffness coefficients against experimental targets (the thesis tuned them by
// hand, Sec. 8.2): weighted least squares in log space with bounds (Ceres Solver's
// Levenberg-Marquardt), each model evaluation a study case run through the sweep machinery, so a
// calibration resumes from its database and uses every core (or rank): a Jacobian is one batch
// of 1 + P cases (forward differences in log space).
//
// A calibration file (TOML):
//   [calibration]
//   name = "joint"                  # optional; default: the file's stem
//   fd_step = 0.05                  # log-space finite-difference step (default 0.05 = 5%)
//   function_tolerance = 1e-8       # stop when a step changes the cost by less than this
//                                   # fraction of it (default 1e-8; allowed 1e-12 to 1e-2)
//   max_iterations = 25             # optimiser iterations (default 25)
//   timeout = "1800 s"              # per case (optional)
//   [coefficients]                  # the fitted model coefficients, absolute, with units
//   k_L = { start = "1e-5 N/m", lower = "1e-7 N/m", upper = "1e-3 N/m" }
//   k_B = { start = "5e-15 J/rad", lower = "1e-17 J/rad", upper = "1e-12 J/rad" }
//   [loading.indent]                # a scenario run at every evaluation (a study's [fixed])
//   scenario = "indent"
//   preset = "T4.1-3D"
//   no-shapes = true
//   [[target]]                      # a summary number
//   name = "adhered height"; loading = "indent"; key = "height_um"; value = 2.1; sigma = 0.21
//   [[target]]                      # a curve: y against the reference column (or points) at each x
//   name = "Eq. 4.1"; loading = "indent"; file = "curve.csv"; x = "depth_nm"; y = "resultant_force_nN"
//   reference = "reference_eq4_1_nN"     # or points = [[x, y], ...] (interpolated linearly)
//   relative_sigma = 0.43                # or sigma = <absolute, in y's unit>
//   x_min = 10; x_max = 200              # optional: the x range used
//   [[target]]                      # a measured curve the user supplies: the model's curve at each
//                                   # measured point (linear interpolation along the case's curve)
//   name = "measured AFM"; loading = "indent"; file = "curve.csv"; x = "depth_nm"; y = "resultant_force_nN"
//   data = "measured.csv"                # relative to the calibration file; a header row, numbers
//   data_x = "depth_nm"; data_y = "force_pN"   # its columns (default: the first two); each name
//                                        # ends in its unit (config/quantity.hpp column_unit) and
//                                        # is converted to the case column's
//   data_sigma = "sigma_pN"              # per-point error column; or sigma (in data_y's unit) or
//                                        # relative_sigma (of each measured value)
//   A measured point outside the case curve's x range counts as far off (the model did not reach
//   it), except within 1e-4 of the curve's x span of an end, where it takes that end's value (a
//   point at 0 pN against an unloaded state with a residual force of 3e-4 pN); x_min / x_max
//   select the measured points used.
//   held_back = true                     # any target: computed at the fitted set and reported
//                                        # beside the fit (summary.json held_back), but not fitted:
//                                        # data the set was not fitted to (e.g. the same curve at
//                                        # larger forces). At least one target must be fitted.
// Every coefficient is given to every loading as --set KEY=VALUE: one set for all loadings.
// Residual of a target point: (model - target) / sigma.
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "erythro/study/study_spec.hpp"
#include "erythro/study/sweep.hpp"

namespace erythro {

struct CalibrationCoefficient {
  std::string key;   // a model key of the loadings' dimension, e.g. "k_L"
  std::string unit;  // the unit the values are written in, e.g. "N/m"
  double start = 0, lower = 0, upper = 0;  // in unit; 0 < lower <= start <= upper
};

struct CalibrationTarget {
  std::string name, loading;
  // a summary number (key != "") or a curve (file != "")
  std::string key;
  double value = 0;
  std::string file, x, y, reference;
  std::vector<std::pair<double, double>> points;  // (x, y), x increasing
  // A measured curve (data != ""): its points in the case columns' units, x increasing, each with
  // its error (data_sigma, or from sigma / relative_sigma).
  std::string data;
  struct DataPoint { double x = 0, y = 0, sigma = 0; };
  std::vector<DataPoint> data_points;
  double sigma = 0, relative_sigma = 0;            // one of them > 0
  double x_min = -1e300, x_max = 1e300;
  bool held_back = false;  // reported at the fitted set, not fitted
};

struct CalibrationSpec {
  std::string name;
  std::filesystem::path directory, database;
  double fd_step = 0.05;
  double function_tolerance = 1e-8;  // relative cost change that ends the fit
  int max_iterations = 25;
  double timeout_s = 0;
  std::vector<CalibrationCoefficient> coefficients;
  std::vector<StudySpec> loadings;  // name = "<calibration>-<loading>", its [fixed] parameters
  std::vector<std::string> loading_names;
  std::vector<CalibrationTarget> targets;
  std::string source_text;
  std::filesystem::path database_path() const;
};

// Refuses with InputError naming "<source>: <table>.<key>": unknown keys, bounds not ordered or
// not positive, units that differ between start and bounds, a coefficient or loading parameter
// the scenario does not take, a target naming an unknown loading, no sigma, no targets.
CalibrationSpec parse_calibration_toml(std::string_view text, std::string_view source_name,
                                       const std::filesystem::path& directory, const OptionValidator& validator);
CalibrationSpec load_calibration_file(const std::filesystem::path& path, const OptionValidator& validator);

// The case one loading runs at a coefficient point (values in the coefficients' units, in the
// order of spec.coefficients): the loading's parameters plus set.KEY = value for each coefficient.
// Its hash keys the case in the calibration's database.
StudyCase calibration_case(const CalibrationSpec& spec, std::size_t loading, const std::vector<double>& values);
// "k_L = 2.1e-04 N/m, k_B = ..." for a coefficient point (values in the coefficients' units).
std::string coefficient_list(const CalibrationSpec& spec, const std::vector<double>& values);

struct TargetResidual {
  std::string target;
  double x = 0;           // curve point's x (NaN for a summary number)
  double model = 0, reference = 0, sigma = 0;
  double residual = 0;    // (model - reference) / sigma
  bool held_back = false; // of a held-back target: not in the cost
};

struct CalibrationResult {
  std::vector<double> start, fitted;              // per coefficient, in its unit
  std::vector<bool> at_bound;
  double cost_start = 0, cost = 0;                // 1/2 sum r^2 over the fitted targets
  int residuals = 0;                              // of the fitted targets
  double chi2_per_dof = 0;                        // sum r^2 / max(1, m - P)
  std::vector<TargetResidual> points;             // at the fitted set
  // per target: RMS and max |r| at the fitted set, and whether it is within the error (RMS <= 1)
  struct TargetFit { std::string name; double rms = 0, max_abs = 0; int points = 0; bool within_error = false; bool held_back = false; };
  std::vector<TargetFit> targets;
  bool all_within_error = false;        // every fitted target
  bool held_back_within_error = true;   // every held-back target (true when there is none)
  double held_back_chi2_per_point = 0;  // sum r^2 / points over the held-back targets (0 when none)
  // d ln(target) / d ln(coefficient) at the fitted set: a summary number's own value, a curve's
  // mean model value; [target][coefficient]
  std::vector<std::vector<double>> sensitivity;
  // d residual / d ln(coefficient), in sigma per unit of ln(coefficient), averaged over a target's
  // points; [target][coefficient]. Unlike `sensitivity` it counts a reference that moves with the
  // model (Dao et al.'s diameters are read at the model's own force), so it says how strongly
  // the target pulls on the coefficient.
  std::vector<std::vector<double>> residual_sensitivity;
  // Standard error of ln(coefficient) at the fitted set, from the Gauss-Newton covariance
  // (J^T J)^-1 of the sigma-weighted residuals (finite-difference J): the fitted value is known
  // to a factor exp(+-log_sd). Infinite when the targets do not determine the coefficient.
  std::vector<double> log_sd;
  // Correlation of the log coefficients from the same covariance, [i][j] (1 on the diagonal);
  // empty when the covariance is not available.
  std::vector<std::vector<double>> log_correlation;
  std::string termination;    // Ceres's message
  bool converged = false;
  int iterations = 0;
  long cases_run = 0, cases_reused = 0;           // model evaluations computed / found in the database
  double wall_s = 0;
};

struct CalibrationOptions {
  SweepOptions sweep;          // executable, jobs (per rank)
  std::function<void(const std::string&)> log;  // a line per optimiser step
};

// Runs the calibration; nullopt on an MPI rank other than 0 (it has served cases).
std::optional<CalibrationResult> run_calibration(const CalibrationSpec& spec, const CalibrationOptions& options);

// The result as JSON text (the fitted set with units, the residual table, the sensitivities,
// the verdict) — summary.json of `erythro calibrate`.
std::string calibration_json(const CalibrationSpec& spec, const CalibrationResult& r);

}  // namespace erythro
