#pragma once
// Regions of local spontaneous curvature (thesis Sec. 7.2.2, Fig. 7.1, Eqs. 7.5-7.7).
#include <vector>

#include <Eigen/Core>

#include "erythro/config/morphology.hpp"
#include "erythro/mesh/membrane.hpp"

namespace erythro {

struct SpiculeRegions {
  std::vector<int> centres;                      // centre particle of each region (size N_spic)
  std::vector<std::vector<int>> interactions;    // per region, its bending interactions (2D particles, 3D edges)
  int web_rings = 0;         // 3D: N_web used; 2D: particles per region
  double l0_mean_um = 0;     // mean reference link (2D) / edge (3D) length, um
  double alpha0_rad = 0;     // spontaneous internal angle inside the regions (Eq. 7.5 / 7.7), radians
};

// The regions of spec on membrane (its reference circle/sphere gives l0 and the centres'
// directions). Centres: 2D particles round(k N / N_spic); 3D the vertices nearest to N_spic
// directions spread evenly over the sphere (point charges relaxed on the sphere from a Fibonacci
// lattice: the Thomson problem, deterministic). Throws InputError naming the field when
//   - |r_spic| < l0/2 ("r_spic": the mesh cannot hold a tighter tip; refine it),
//   - a region would cover half of the surface or more ("L_spic" / "N_web"),
//   - the regions would overlap (share an edge, 3D; come closer than one particle, 2D): more
//     spicules than the mesh can host ("N_spic").
SpiculeRegions build_spicule_regions(const Membrane& membrane, const SpiculeSpec& spec);

// Per bending interaction (2D size N, 3D size N_edges): regions.alpha0_rad inside a region,
// alpha0_elsewhere_rad outside.
std::vector<double> spicule_alpha0_field(const Membrane& membrane, const SpiculeRegions& regions,
                                         double alpha0_elsewhere_rad);

// count unit vectors spread evenly over the sphere (deterministic): a Fibonacci lattice relaxed
// as repelling charges (1/r potential) for count <= 400; the lattice itself beyond.
std::vector<Eigen::Vector3d> evenly_spread_directions(int count);

// The spontaneous angles of Eqs. 7.5 (2D) and 7.7 (3D), radians: 2 acos(l0 / (2 r)) and
// 2 acos(sqrt(3) l0 / (4 r)). A negative radius is a concave region (an invagination): the
// mirror angle 2 pi - alpha0(|r|), above 180 deg.
double spicule_alpha0_rad(int dim, double l0_um, double tip_radius_um);

}  // namespace erythro
