#pragma once
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "erythro/config/model_parameters.hpp"
#include "erythro/mesh/membrane.hpp"
#include "erythro/minimize/minimizer.hpp"
#include "erythro/scenario/loading.hpp"
#include "erythro/scenario/rest_with_beads.hpp"

namespace erythro {

// Dao et al. 2003's mean trends (thesis Eqs. 6.1, 6.2): diameters (um) at a force per bead F (pN),
// fitted to their measurements up to ~400 pN (4.12 um silica beads, contact diameter 1-2 um).
inline constexpr double kDaoMaxForce_pN = 400;
double dao_axial_diameter(double force_pN);       // 0.016 F + 7.6165
double dao_transverse_diameter(double force_pN);  // -0.0059 F + 6.7801
double dao_force_at_axial(double axial_um);       // the inverse of Eq. 6.1

// Throws InputError ("dimension") unless dim is 3: stretching is 3D only.
void require_stretch_dimension(int dim);

// The loading defaults (loading.hpp) with Newton's per-step displacement cap raised from 0.02 to
// 0.5 um: stretching moves the cell microns, and the cap cut Newton's steps short (T6.1, N = 1922:
// rest with beads 67 -> 33 s, 15 stretch steps 12 -> 7.9 s, the same force at 7 um, 247.3 pN).
MinimizerOptions stretch_minimizer_defaults();

struct StretchProgress {
  std::string phase;               // "rest with beads" or "stretch"
  int step = 0, steps = 0;         // stretch steps (rest search: evaluations so far, steps = 0)
  double separation_um = 0;        // bead centre distance
  double force_pN = 0;             // axial force per bead (> 0 pulling)
  const MinimizerSummary* summary = nullptr;
};

struct StretchOptions {
  double bead_diameter_um = 4.12;          // Dao et al.'s silica beads
  // Contact patch (thesis Sec. 6.2.2): rings of neighbours around each contact centre until the
  // average contact diameter (see BeadPatch) lies in [min, max]: the fewest rings reaching min,
  // refused when that ring passes max. min == max asks for the ring count nearest that diameter.
  double contact_diameter_min_um = 1.0;    // Dao et al.: 1-2 um
  double contact_diameter_max_um = 2.0;
  // Stretch distances (increase of the bead separation over the rest-with-beads state), um,
  // strictly increasing; empty = 0, 0.5, ..., 7 um (default_stretches()).
  std::vector<double> stretches_um;
  double contact_stiffness = 0;            // k_con, pN/um; 0 = default_contact_stiffness(..., contact_factor)
  double contact_factor = 0;               // factor of that rule; 0 = kDefaultStretchContactFactor
  MinimizerKind minimizer = loading_minimizer_default(3);
  MinimizerOptions minimizer_options = stretch_minimizer_defaults();
  // Rest with beads: the separation at which the axial load vanishes (the minimum of stored
  // energy against separation, thesis Fig. 6.3): from the beads touching the free cell and one
  // step of rest.scan_step_um (0.1 um), secant steps on the load (a bracket, once found, kept:
  // Illinois) until |load| <= rest.load_tolerance_pN (0.01 pN); rest.curve_points (1) extra
  // separations each side of the minimum for the energy curve (rest_with_beads.hpp).
  RestSearchOptions rest;
  bool keep_shapes = true;                 // store positions per step (for VTK)
  std::function<void(const StretchProgress&)> progress;
  // Throws InputError naming the field: bead diameter, contact diameters, stretches (non-finite
  // or not strictly increasing), stiffness, scan settings, minimiser options.
  void validate() const;
};

// Default contact-stiffness factor of the stretching scenario (see docs/studies/stretching.md:
// the force at 7 um stops depending on k_con from about this value).
inline constexpr double kDefaultStretchContactFactor = 1000;

std::vector<double> default_stretches(double max_um = 7.0, double step_um = 0.5);

// One bead's contact patch: the centre particle and the rings of neighbours (graph distance along
// mesh edges) attached to it. The average contact diameter is 2 x the mean distance of the
// outermost ring's particles from the pulling axis through the centre particle (the x direction),
// measured in the free resting shape: the diameter of the contact circle as the bead sees it.
struct BeadPatch {
  int centre = -1;
  int rings = 0;
  std::vector<int> particles;                // centre first
  double contact_diameter_um = 0;            // average, as above
  double contact_diameter_min_um = 0, contact_diameter_max_um = 0;  // over the outermost ring
  std::vector<double> ring_diameters_um;     // average diameter of rings 1, 2, ... considered
};

struct StretchStep {
  double stretch_um = 0;      // separation - rest separation
  double separation_um = 0;   // bead centre distance
  // Force each bead applies to the cell along its pulling direction (pN, > 0 pulling outwards):
  // bead + (at +x) and bead - (at -x); force_pN is their mean.
  double force_plus_pN = 0, force_minus_pN = 0, force_pN = 0;
  double net_force_pN = 0;    // |F+ + F-|: the imbalance of the two beads' forces (vector)
  double axial_um = 0;        // extent of the membrane along x (the pulling axis)
  double transverse_um = 0;   // extent along y (in the plane of the cell, across the pull)
  double thickness_um = 0;    // extent along z
  // Largest and smallest width across the pull: the extent of the membrane's projection on the
  // y-z plane, over directions in that plane (a stretched cell may twist about the pulling axis,
  // which exchanges transverse and thickness without changing the force).
  double width_max_um = 0, width_min_um = 0;
  std::vector<double> term_energy;  // pN*um, per StretchResult::term_names
  double max_offset_um = 0, mean_offset_um = 0;  // attachment offsets of the patch particles
  double max_bead_penetration_um = 0;            // of particles not attached to that bead
  MinimizerSummary summary;
  Eigen::VectorXd positions;  // if keep_shapes
};

struct StretchResult {
  Membrane cell;              // free resting shape in the stretch frame: x the pulling axis
                              // (through both contact centres), z the cell's symmetry axis
  double free_axial_um = 0, free_transverse_um = 0, free_thickness_um = 0;
  std::vector<std::string> term_names, term_symbols;
  double contact_stiffness = 0;  // pN/um
  double bead_radius_um = 0;
  BeadPatch plus, minus;         // bead + (at +x), bead - (at -x)
  std::vector<int> bead_of;      // per particle: 0 (bead +), 1 (bead -), -1
  // Rest with beads.
  std::vector<RestWithBeadsPoint> rest_curve;  // every separation minimised, in order of separation
  double rest_separation_um = 0;
  bool rest_found = true;        // false: no unloaded separation was found (rest_method says why)
  RestWithBeadsPoint rest;
  MinimizerSummary rest_summary;               // of the final rest-with-beads minimisation
  std::string rest_method;
  Eigen::VectorXd rest_positions;
  std::vector<StretchStep> steps;
  bool converged = false;        // every minimisation converged (rest search and steps) and the
                                 // unloaded state was found
  bool diverged = false;
  long evaluations = 0;
  double rest_wall_s = 0, stretch_wall_s = 0;
};

// Optical-tweezer stretching of a resting 3D cell with explicit beads (thesis Ch. 6): lays the cell
// flat (principal frame), takes the particles furthest along +-x as contact centres and rotates
// slightly so both lie on the x axis, grows the patches, finds the rest with beads (Surface-mode
// attachment), takes the offsets, then moves the beads apart through the stretches and
// re-minimises (warm start, predictor) at each. Throws InputError for what the setup cannot take:
// a 2D cell; a contact diameter below one edge or beyond what the cell's near half allows; a bead
// separation that would put a bead through the cell's far side (a particle beyond the mid-plane
// inside it).
StretchResult run_stretch(const Membrane& rest, const ModelParameters& params, const StretchOptions& options);

}  // namespace erythro
