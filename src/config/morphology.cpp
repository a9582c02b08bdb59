#include "erythro/config/morphology.hpp"

#include <cmath>

#include <fmt/format.h>

#include "erythro/core/error.hpp"

namespace erythro {
namespace {

void require_positive(double v, const char* field, const char* unit, const char* what) {
  if (!(std::isfinite(v) && v > 0)) throw InputError(field, fmt::format("{:g} {}", v, unit), what);
}

}  // namespace

void Morphology::validate(int dim) const {
  const SpiculeSpec& s = spicules;
  if (s.count < 0) throw InputError("N_spic", std::to_string(s.count), "a spicule count >= 0 (0 = none)");
  if (s.web_rings < 0) throw InputError("N_web", std::to_string(s.web_rings), "a ring count >= 0 (0 = from L_spic by Eq. 7.6)");
  if (s.count > 0) {
    if (!(std::isfinite(s.tip_radius_um) && s.tip_radius_um != 0))
      throw InputError("r_spic", fmt::format("{:g} um", s.tip_radius_um),
                       "a finite, non-zero spicule tip radius (negative: a concave region, an invagination)");
    if (dim == 2 || s.web_rings == 0)
      require_positive(s.perimeter_um, "L_spic", "um",
                       dim == 2 ? "a positive, finite spicule perimeter (the region's length along the ring)"
                                : "a positive, finite spicule perimeter (or N_web > 0)");
    if (dim == 2 && s.web_rings > 0)
      throw InputError("N_web", std::to_string(s.web_rings), "3D only (2D regions are sized by L_spic)");
  }
  const LeafletSpec& l = leaflet;
  if (l.sections < 0) throw InputError("N_sec", std::to_string(l.sections), "a section count >= 0 (0 = term off)");
  if (l.sections > 0) {
    if (dim != 2)
      throw InputError("N_sec", std::to_string(l.sections),
                       "2D only (the leaflet-perimeter term of App. C); in 3D use the area-difference term (k_r, da0)");
    require_positive(l.offset_um, "d0", "um", "a positive, finite leaflet offset");
    require_positive(l.target_um, "dP_ref", "um", "a positive, finite reference perimeter difference");
    require_positive(l.section_length_um, "L_i", "um", "a positive, finite section length");
    if (!(std::isfinite(l.stiffness) && l.stiffness >= 0))
      throw InputError("k_d", fmt::format("{:g} J", l.stiffness * 1e-18), "a finite coefficient >= 0 (J)");
  }
  const AreaDifferenceSpec& a = area_difference;
  if (!(std::isfinite(a.stiffness) && a.stiffness >= 0))
    throw InputError("k_r", fmt::format("{:g} J", a.stiffness * 1e-18), "a finite coefficient >= 0 (J; 0 = term off)");
  if (a.stiffness > 0) {
    if (dim != 3)
      throw InputError("k_r", fmt::format("{:g} J", a.stiffness * 1e-18),
                       "3D only (area-difference elasticity); in 2D use the leaflet term (N_sec, d0, k_d, dP_ref, L_i)");
    if (!std::isfinite(a.reduced_target) || !(a.reduced_target > 0))
      throw InputError("da0", fmt::format("{:g}", a.reduced_target),
                       "a positive, finite reduced area difference (1 = a sphere's)");
  }
}

std::vector<std::string> stage_names() {
  return {"stomatocyte-III", "stomatocyte-II", "stomatocyte-I", "discocyte", "echinocyte-I", "echinocyte-II", "echinocyte-III"};
}

MorphologyStage find_stage(std::string_view name, int dim) {
  MorphologyStage s;
  s.name = std::string(name);
  s.morphology.stage = s.name;
  SpiculeSpec& sp = s.morphology.spicules;
  const char* table72 = "thesis Table 7.2 (spicule number 2D/3D, radius r_spic, perimeter L_spic from SEM images)";
  // Table 7.2, thesis p. 129: N_spic (2D), N_spic (3D), r_spic (um), L_spic (um).
  if (name == "discocyte") {
    s.description = "normal biconcave disc";
    s.provenance = "thesis Table 7.2 (no spicules)";
  } else if (name == "echinocyte-I") {
    s.description = "irregularly contoured discocyte";
    s.provenance = table72;
    sp = {dim == 2 ? 8 : 12, 0.55, 1.42, 0};
  } else if (name == "echinocyte-II") {
    s.description = "flat cell with spicules distributed evenly over its surface";
    s.provenance = table72;
    sp = {dim == 2 ? 12 : 17, 0.25, 0.87, 0};
  } else if (name == "echinocyte-III") {
    s.description = "sphere with 30 to 50 regularly spaced sharper spicules";
    s.provenance = table72;
    sp = {dim == 2 ? 8 : 30, 0.16, 0.75, 0};
  } else if (name == "stomatocyte-I" || name == "stomatocyte-II" || name == "stomatocyte-III") {
    // One concave region (r_spic < 0: the membrane prefers to curve inward there), centred on a
    // pole: the invagination. Its size and radius were chosen from a sweep on the T7.1
    // coefficients (docs/studies/morphology.md); uniform alpha0 > 180 deg barely moves T7.1's
    // discocyte (3D) and cannot act at all on a ring (2D).
    const bool one = name == "stomatocyte-I", two = name == "stomatocyte-II";
    s.description = one ? "cup-shape with a shallow invagination"
                        : two ? "cup-shape with a deep invagination" : "sphere with a minimal central depression";
    s.provenance = "erythro: one concave region, size and radius from a sweep on the T7.1 coefficients (docs/studies/morphology.md)";
    // (r_spic, L_spic) in um: 2D (-1.5, 2), (-1, 3), (-0.6, 3); 3D (-1.5, 4), (-0.6, 6), (-0.35, 6).
    if (dim == 2) sp = one ? SpiculeSpec{1, -1.5, 2.0, 0} : two ? SpiculeSpec{1, -1.0, 3.0, 0} : SpiculeSpec{1, -0.6, 3.0, 0};
    else sp = one ? SpiculeSpec{1, -1.5, 4.0, 0} : two ? SpiculeSpec{1, -0.6, 6.0, 0} : SpiculeSpec{1, -0.35, 6.0, 0};
  } else {
    std::string names;
    for (const std::string& n : stage_names()) names += (names.empty() ? "" : ", ") + n;
    throw InputError("stage", std::string(name), "one of: " + names);
  }
  return s;
}

}  // namespace erythro
