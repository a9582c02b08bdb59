#pragma once
#include <string>
#include <vector>

#include "erythro/config/model_parameters.hpp"
#include "erythro/mesh/membrane.hpp"
#include "erythro/minimize/minimizer.hpp"
#include "erythro/scenario/loading.hpp"

namespace erythro {

// How the adhered particles are chosen (thesis Sec. 4.2.2, 4.3.3). The resting shape is laid
// flat (its symmetry axis vertical, the substrate plane touching its lowest point); the chosen
// particles are moved straight down onto the substrate (the thesis "set to the substrate's
// height") and held there while the rest of the membrane re-minimises its energy; in loading
// scenarios they stay fixed.
enum class AdhesionMode {
  ContactDiameter,  // particles of the lower sheet (below the mid-plane) within a horizontal
                    // radius value/2 of the axis; value um (2D: within |x| <= value/2)
  Fraction,         // that fraction of all particles, lowest first (the thesis's 3D "50%")
  ContactLength,    // 2D: an arc of the ring of length value (um) centred on its lowest point
                    // on the axis (the thesis's 2D 8.5 um)
};
std::string to_string(AdhesionMode mode);

struct AdhesionOptions {
  AdhesionMode mode = AdhesionMode::Fraction;
  double value = 0.5;                 // um (diameter/length) or a fraction in (0, 1)
  double substrate_stiffness = 0;     // pN/um; 0 = default_contact_stiffness(..., contact_factor)
  double contact_factor = 0;          // factor of the default rule; 0 = kDefaultContactFactor
  // The re-minimisation with the particles held: the loading defaults (loading.hpp), whose
  // tolerance is relative to the bending force scale; started with L-BFGS (minimize_loading).
  MinimizerKind minimizer = loading_minimizer_default(3);             // see loading.hpp
  MinimizerOptions minimizer_options = loading_minimizer_defaults(3);
  // The checks that need no cell (a fraction in (0, 1), a contact length in 2D only, lengths
  // finite and > 0), so a command can refuse them before computing the rest shape; the rest
  // (a patch the resting cell can hold) is checked by adhere().
  void validate(int dim) const;
};

// The adhered cell, in the lab frame: substrate plane at height 0 (vertical axis = last
// coordinate), the adhered patch's centroid on the vertical axis (x = y = 0).
struct AdheredState {
  Membrane membrane;
  std::vector<unsigned char> adhered;   // size N, 1 = held on the substrate
  int num_adhered = 0;
  double substrate_stiffness = 0;       // pN/um
  MinimizerSummary summary;             // of the re-minimisation
  std::vector<std::string> term_names;  // of the adhered model (membrane terms + substrate_contact)
  // Measurements (see adhesion.cpp for the exact definitions):
  double height_um = 0;                 // highest point above the substrate
  double contact_diameter_um = 0;       // 3D: 2 x the largest horizontal radius of a particle on
                                        // the substrate; 2D: x extent of those particles
  double contact_area_um2 = 0;          // 3D: triangles with all three corners on the substrate
  double contact_length_um = 0;         // 2D: links with both ends on the substrate
  double centre_height_um = 0;          // top surface on the axis (x = 0)
  double top_max_height_um = 0;         // highest point of the top surface in the x-z section
  double dimple_depth_um = 0;           // top_max - centre
  std::string upper_surface;            // "dome" (dimple <= 1% of height) or "biconcave"
  std::vector<Eigen::Vector2d> section; // x-z section through the axis (3D cut y = 0; 2D the ring)
  double max_substrate_penetration_um = 0;
};

// Adheres a resting membrane (any orientation; e.g. RestResult::membrane) with the coefficients
// it rested with. Throws InputError for a mode/value the cell cannot take (contact diameter
// larger than the cell or smaller than one edge, fraction outside (0, 1), contact length on a
// 3D cell or longer than the ring).
AdheredState adhere(const Membrane& rest, const ModelParameters& params, const AdhesionOptions& options);

// The section of a membrane in the lab frame: 3D the cut by the plane y = 0, 2D the ring.
std::vector<Eigen::Vector2d> lab_section(const Membrane& membrane);

}  // namespace erythro
