#pragma once
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "erythro/analysis/hertz.hpp"
#include "erythro/config/model_parameters.hpp"
#include "erythro/contact/probe.hpp"
#include "erythro/minimize/minimizer.hpp"
#include "erythro/scenario/adhesion.hpp"
#include "erythro/scenario/loading.hpp"

namespace erythro {

struct IndentProgress {
  int step = 0, steps = 0;
  double depth_um = 0;
  double vertical_force_pN = 0;
  const MinimizerSummary* summary = nullptr;
};

struct IndentOptions {
  ProbeGeometry probe;
  double position_um = 0;            // horizontal offset of the probe axis from the contact centre, along +x
  std::vector<double> depths_um;     // strictly increasing, >= 0; empty = 0, 10, ..., 200 nm
  double contact_stiffness = 0;      // k_con, pN/um; 0 = default_contact_stiffness(..., contact_factor)
  double contact_factor = 0;         // factor of the default rule; 0 = kDefaultContactFactor
  MinimizerKind minimizer = loading_minimizer_default(3);             // see loading.hpp
  MinimizerOptions minimizer_options = loading_minimizer_defaults(3);
  bool secant_predictor = true;      // warm start x0 = x_n + (x_n - x_{n-1}) * step ratio when it is lower in energy
  bool keep_shapes = true;           // store positions per depth (for VTK)
  std::function<void(const IndentProgress&)> progress;
  // Throws InputError naming the field: depths not increasing / negative / non-finite, bad probe.
  void validate() const;
};

std::vector<double> default_indent_depths();  // 0..0.2 um in 0.01 um steps

struct IndentStep {
  double depth_um = 0;
  double tip_height_um = 0;            // above the substrate
  // Force the probe applies to the cell, pN: x (along the probe's offset; on a dome at +x it is
  // negative, towards the centre), y (3D), and vertical positive downwards (into the cell).
  double force_x_pN = 0, force_y_pN = 0, vertical_pN = 0;
  double horizontal_pN = 0;            // 2D: force_x; 3D: force_x (the component along the offset)
  double resultant_pN = 0;             // |F| (thesis Eq. 5.1)
  std::vector<double> term_energy;     // pN*um, per IndentResult::term_names
  int contact_particles = 0;
  double contact_area_um2 = 0;         // 3D: sum of the contacting particles' barycentric areas
  double contact_length_um = 0;        // 2D: sum of half the links at each contacting particle
  double max_penetration_um = 0, mean_penetration_um = 0;  // over contacting particles
  double substrate_penetration_um = 0;
  double tip_inside_um = 0;            // how far the probe's tip point lies inside the membrane's
                                       // surface (0 when outside): the probe crossing between particles
  MinimizerSummary summary;
  Eigen::VectorXd positions;           // if keep_shapes
};

// One Hertz-family fit of the curve, e.g. key "dimitriadis_effective_contact_height".
struct IndentFit {
  std::string key;
  std::string radius_source;  // "probe", "effective" (Eq. 2.5 with the cell's local curvature) or ""
  std::string height_source;  // "cell" (adhered height), "contact" (surface height under the probe) or ""
  HertzFit fit;
};

struct IndentResult {
  std::vector<std::string> term_names, term_symbols;
  double contact_stiffness = 0;          // pN/um
  double first_contact_tip_height_um = 0;
  int first_contact_particle = -1;
  double contact_height_um = 0;          // surface height under the probe axis at first contact
  double surface_radius_um = 0;          // local radius of the cell in the x-z section (circle through
                                         // the 3 nearest section points): > 0 convex, < 0 concave
  double effective_radius_um = 0;        // Eq. 2.5 with the probe (tip) radius; +inf if undefined
  std::vector<IndentStep> steps;
  bool slip_detected = false;            // the cell slipped out from under the probe
  double slip_depth_um = 0;
  std::string slip_reason;
  bool tip_through_membrane = false;     // the probe passed between particles: its tip lies inside the
                                         // membrane's surface by more than kTipThroughFraction x mean edge
  double tip_through_depth_um = 0;
  int fit_points_end = 0;                // steps [0, fit_points_end) are used by the fits
  std::vector<IndentFit> fits;
  bool converged = false;                // every depth converged
  bool diverged = false;
  long evaluations = 0;
  double wall_s = 0;
};

// Quasi-static indentation of an adhered cell (thesis Sec. 4.2.2, 5.2): zero depth at first
// contact (found from the probe's lower surface and the particle positions), then at each depth
// the probe is placed and the energy re-minimised from the previous depth's shape (warm start),
// adhered particles fixed (which removes every rigid-body mode, so nothing can drift).
// Threshold of the tip-through test, as a fraction of the membrane's mean edge length. A smooth
// probe resting on the particles dips between them by only ~l^2 / (8 R) (0.1% of l for a 2.5 um
// sphere on 0.15 um edges); a sharp tip slipping between particles goes on past this.
inline constexpr double kTipThroughFraction = 0.1;

IndentResult run_indent(const AdheredState& cell, const ModelParameters& params, const IndentOptions& options);

}  // namespace erythro
