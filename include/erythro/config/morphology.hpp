#pragma once
// What makes a resting shape other than a discocyte (thesis Ch. 7, App. C): regions of local
// spontaneous curvature (spicules), the 2D leaflet-perimeter difference term, and the 3D
// area-difference elasticity. Part of ModelParameters, so every scenario that builds the membrane's
// energy (rest, adhesion, indentation, stretching) keeps the cell's morphology.
#include <string>
#include <string_view>
#include <vector>

namespace erythro {

// Local spontaneous curvature (Sec. 7.2.2). count regions spread as evenly as possible over the
// surface (2D: along the ring); in a region the bending interactions' spontaneous angle is
// alpha0 = 2 acos(l0 / (2 r_spic)) (2D, Eq. 7.5) or 2 acos(sqrt(3) l0_avg / (4 r_spic)) (3D,
// Eq. 7.7); elsewhere the model's alpha0 (180 deg).
//   2D: a region is the run of round(L_spic / l0) particles (bending interactions) centred on its
//       centre particle.
//   3D: a region is grown from its centre particle by N_web rings of edges (Fig. 7.1): the edges
//       with an end fewer than N_web links from the centre. N_web = web_rings when given, else
//       round(L_spic / ((1 + sqrt(3)/2) l0_avg)) (Eq. 7.6), at least 1.
struct SpiculeSpec {
  int count = 0;               // N_spic; 0 = none
  double tip_radius_um = 0;    // r_spic, um (non-zero when count > 0; < 0: a concave region, alpha0 > 180 deg)
  double perimeter_um = 0;     // L_spic, um: the region's size (2D: its length; 3D: Eq. 7.6)
  int web_rings = 0;           // 3D N_web given directly (0 = from L_spic by Eq. 7.6)
  bool active() const { return count > 0; }
};

// 2D leaflet-perimeter difference (App. C, Eqs. C.1-C.2): `sections` sections of length L_i
// spread evenly along the ring; leaflets offset by +-d0; E_d = sum k_d/2 ((dP - dP_ref)/dP_ref)^2.
struct LeafletSpec {
  int sections = 0;            // N_sec; 0 = term off
  double offset_um = 0;        // d0, um
  double stiffness = 0;        // k_d, pN*um (1 J = 1e18 pN*um)
  double target_um = 0;        // dP_ref, um (each section)
  double section_length_um = 0;  // L_i, um (rounded to whole links of the reference ring)
  bool active() const { return sections > 0; }
};

// 3D area-difference elasticity (ADE; Svetina & Zeks, Lim et al. 2002): E = (2 pi k_r / A0)
// (M - M0)^2, M the integrated mean curvature, M0 = 4 pi R_A da0 (da0 = 1: a sphere's).
struct AreaDifferenceSpec {
  double stiffness = 0;        // k_r, pN*um; 0 = term off
  double reduced_target = 1;   // da0, dimensionless
  bool active() const { return stiffness > 0; }
};

struct Morphology {
  std::string stage;           // name of the stage it came from ("" = given explicitly / none)
  SpiculeSpec spicules;
  LeafletSpec leaflet;
  AreaDifferenceSpec area_difference;
  bool any() const { return spicules.active() || leaflet.active() || area_difference.active(); }
  // Throws InputError naming the field (N_spic, r_spic, L_spic, N_web, N_sec, d0, k_d, dP_ref,
  // L_i, k_r, da0), the value and what is allowed; the 2D-only and 3D-only parts of the other
  // dimension are refused. Mesh-dependent limits (too many spicules, r_spic below half an edge)
  // are checked where the regions are built (morphology/spicule_regions.hpp).
  void validate(int dim) const;
};

// A named stage of the stomatocyte-discocyte-echinocyte sequence, for a model of dimension dim.
// Echinocyte I-III: thesis Table 7.2 (N_spic 2D/3D, r_spic, L_spic); discocyte: no regions;
// stomatocyte I-III: erythro's own values (one concave region; docs/studies/morphology.md says
// how they were found).
struct MorphologyStage {
  std::string name;
  std::string description;   // Table 2.2's definition
  std::string provenance;
  Morphology morphology;
};
// Names in sequence order: stomatocyte-III .. stomatocyte-I, discocyte, echinocyte-I .. III.
std::vector<std::string> stage_names();
// Throws InputError("stage", name, the list) for an unknown name.
MorphologyStage find_stage(std::string_view name, int dim);

}  // namespace erythro
