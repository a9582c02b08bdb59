#pragma once
#include <string>
#include <vector>

namespace erythro {

// Hertz-family force-indentation models (thesis Table 2.3, Eq. 2.2, 4.1; Ch. 5). Each is
// F = E * g(delta) with g depending on the probe and the sample, so the least-squares E has a
// closed form. Units: depth um, force pN, E pN/um^2 (= Pa). Constants and their sources are in
// src/analysis/hertz.cpp next to each formula.
enum class HertzModel {
  Hertz,                 // sphere/paraboloid, Hertz 1882: F = 4/3 E/(1-nu^2) R^0.5 d^1.5
  DimitriadisThesis,     // bonded finite thickness as printed in thesis Eq. 4.1 (nu = 0.5 only):
                         // 16/9 E R^0.5 d^1.5 [1 + 1.133 chi + 1.283 chi^2 + 0.769 chi^3 + 0.0975 chi^4]
  DimitriadisBonded,     // Dimitriadis et al. 2002, bonded, general nu (chi^4 term negative at nu = 0.5)
  DimitriadisNonBonded,  // Dimitriadis et al. 2002, non-bonded, general nu
  Briscoe,               // cone, Briscoe et al. 1994 (Sneddon): F = 2/pi tan(a) E/(1-nu^2) d^2
  Bilodeau,              // four-sided pyramid, Bilodeau 1992: F = 0.7453 tan(a) E/(1-nu^2) d^2
  Rico,                  // four-sided pyramid, Rico et al. 2005: F = tan(a)/sqrt(2) E/(1-nu^2) d^2
  RicoThesis,            // the thesis's Eq. 2.8 as printed: F = 3/4 tan(a) E/(1-nu^2) d^2
};
std::string to_string(HertzModel model);   // "hertz", "dimitriadis", ...
// Parses the names of to_string; throws InputError(field, text, allowed).
HertzModel parse_hertz_model(const std::string& text, const std::string& field = "model");
const std::vector<HertzModel>& all_hertz_models();
bool is_spherical(HertzModel model);  // Hertz and the Dimitriadis forms (need R; Dimitriadis also h)

struct HertzGeometry {
  double radius_um = 0;       // sphere models: the (effective) radius R, um
  double height_um = 0;       // Dimitriadis: sample thickness h, um
  double half_angle_deg = 0;  // cone/pyramid: angle between the axis and the side/face, deg
  double nu = 0.5;            // Poisson's ratio of the sample, in [0, 0.5]
  // Throws InputError naming the field the model needs when it is missing or out of range.
  void validate(HertzModel model) const;
};

// g(delta) = F / E (um^2) at depth delta >= 0 (um).
double hertz_shape_factor(HertzModel model, const HertzGeometry& geometry, double depth_um);
inline double hertz_force(HertzModel model, const HertzGeometry& g, double youngs_modulus, double depth_um) {
  return youngs_modulus * hertz_shape_factor(model, g, depth_um);
}

struct HertzFit {
  HertzModel model = HertzModel::Hertz;
  HertzGeometry geometry;
  double youngs_modulus = 0;  // pN/um^2 (= Pa); kPa = / 1e3
  double rms_pN = 0;          // RMS of (F_model - F) over the points used
  double rms_relative = 0;    // rms_pN / RMS of F
  int points = 0;
  double depth_min_um = 0, depth_max_um = 0;  // range of the points used
};

// Least-squares E over the points with depth_min <= delta <= depth_max (um). Depths must be
// finite, >= 0 and strictly increasing; forces finite. Throws InputError (naming "depth",
// "force" with the row) otherwise, or when fewer than 2 points with delta > 0 remain.
HertzFit fit_hertz(HertzModel model, const HertzGeometry& geometry, const std::vector<double>& depths_um,
                   const std::vector<double>& forces_pN, double depth_min_um = 0,
                   double depth_max_um = 1e300);

// Radius (um) of the circle through three points (x, z); +infinity when collinear.
double circumradius(double x0, double z0, double x1, double z1, double x2, double z2);
// Effective contact radius of two curved bodies, thesis Eq. 2.5: 1/R = 1/R1 + 1/R2, where a
// concave sample surface has a negative R2. Returns +infinity when 1/R <= 0 (no Hertz contact).
double effective_radius(double r1_um, double r2_um);

}  // namespace erythro
