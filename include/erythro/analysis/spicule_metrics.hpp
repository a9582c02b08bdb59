#pragma once
#include <vector>

#include <Eigen/Core>

#include "erythro/mesh/membrane.hpp"

namespace erythro {

// Spicules of echinocytes: convex bumps with a small tip radius (0.16 - 0.55 um) on a cell of
// radius ~3 - 4 um. Detected as sharp local maxima of the discrete mean curvature and measured
// by their tip radius of curvature and height above their neck. Lengths um, curvatures 1/um.
// Implementation: src/analysis/spicule_metrics.cpp.
//
// Definitions.
// - Mean curvature, 3D (closed, outward-oriented triangle surface), per vertex v:
//     H_v = sum over the edges e at v of l_e beta_e / (4 A_v),
//   l_e the edge length, beta_e the signed exterior dihedral angle of the edge's hinge (the angle
//   between the two outward face normals, positive where the surface is convex, in (-pi, pi)),
//   A_v one third of the areas of the triangles at v. H = (k1 + k2) / 2: 1/r on a sphere of
//   radius r. (1/4) sum l_e beta_e is v's share of the integrated mean curvature (each edge is
//   shared by its two vertices; sum over all edges of l_e beta_e / 2 approximates the integral of H).
//   Pointwise, H_v r = A_Voronoi(v) / A_v (1 + O(h^2/r^2)) on a mesh inscribed in a sphere of radius
//   r (h the edge length): exact to second order at the six-valent vertices of a geodesic sphere,
//   but 1.5 cot 54 deg / sin 72 deg = 1.146 times too large at its 12 five-valent vertices, at any
//   resolution (the barycentric area under-counts their fan of 72-degree triangles). The
//   area-weighted mean over the surface is second-order accurate.
// - Curvature, 2D (closed ring, counter-clockwise), per particle i:
//     kappa_i = phi_i / ((l_{i-1} + l_i) / 2),
//   l_{i-1} = |x_i - x_{i-1}|, l_i = |x_{i+1} - x_i|, phi_i the signed turning angle from the link
//   (i-1, i) to the link (i, i+1), in (-pi, pi), positive for a left turn = convex for a CCW ring.
//   A regular N-gon of circumradius r gives kappa = (pi/N) / (r sin(pi/N)) = (1/r)(1 + O(N^-2)).
// - Distance on the membrane: the shortest path along mesh edges (sum of edge lengths; 2D: the
//   arc length along the ring, either way round). On a triangle mesh this exceeds the true
//   geodesic distance, by up to 2/sqrt(3) - 1 = 15% on a regular triangulation (a few % on average).
// - Hop distance: the number of edges of the shortest edge path (2D: steps along the ring).
// - Tip: a vertex t with
//     (a) curvature c_t > 0 (c = H in 3D, kappa in 2D),
//     (b) c_t the largest among all vertices within distance separation_um of t: c_t > c_u for
//         every other such u, ties (c_t == c_u) going to the smaller index,
//     (c) curvature radius 1 / c_t < max_tip_radius_um.
// - Tip position: the tip vertex's position (2D: z = 0).
// - Tip radius of curvature:
//     3D: 1 / H averaged over the tip and its one-ring: sum over those vertices of
//         (1/4) sum_e l_e beta_e, divided by the sum of their A_v, inverted.
//     2D: total turning phi over the tip and its two neighbours divided by their arc length
//         (the sum of their (l_{i-1} + l_i) / 2), inverted.
//     +infinity if that averaged curvature is not positive (a tip on a degenerate mesh).
// - Tip normal n_tip (3D): the area-weighted vertex normal, the normalised sum of the cross
//   products (b - a) x (c - a) of the tip's triangles (a, b, c counter-clockwise from outside).
// - Neck search range: 3D rings of the vertices at hop distance k from the tip, k = 1 .. K,
//   K the smallest k at which the ring's mean distance from the tip (as defined above) reaches
//   neck_search_um (K ends earlier if the rings run out, and is at least 1). 2D, on each side of
//   the tip separately: the particles 1 .. K_side steps away, K_side the first step whose arc
//   length from the tip reaches neck_search_um (at most N/2 - 1 steps).
// - Height, 3D: the neck is the ring in the search range with the smallest area-weighted mean
//   curvature (sum of H_v A_v / sum of A_v over the ring); height = (x_tip - mean position of the
//   neck ring's vertices) . n_tip.
//   Height, 2D: the neck points are the particles of smallest kappa within the search range on
//   each side (ties: the one nearer the tip); height = signed distance from the tip to the line
//   through the two neck points, positive when the tip lies to the right of the direction from
//   the preceding neck point to the following one (outward for a CCW ring): the distance for a bump.
//   (In 3D, ties between rings also go to the ring nearer the tip.)
//   A neck beyond neck_search_um is not found: the height is then measured at the edge of the
//   search range and underestimates a longer spicule; raise neck_search_um for long spicules.
//   Example (measured on a 7682-vertex mesh): a Gaussian bump 0.8 um tall, 0.6 um wide (sigma) on a 3.3 um sphere has its
//   neck (smallest mean curvature) 1.1 um of profile from the tip; with the default 1 um search
//   its height reads ~0.6 um instead of ~0.9 um.
// - Summary statistics over the spicules found: mean and population standard deviation
//   (divide by the count); all four are 0 when none is found.
// - Sphericity: 3D (36 pi)^(1/3) V^(2/3) / A (1 for a sphere, < 1 otherwise), V the enclosed
//   volume from the divergence theorem (sum of signed tetrahedra), A the total triangle area;
//   2D 4 pi A / P^2 (1 for a circle), A the polygon area (shoelace), P the ring length.
//
// Why the defaults separate spicule tips from a discocyte's rim: the rim is the sharpest convex
// feature of a resting discocyte, with principal radii ~1.2 um (across the rim) and ~3.9 um
// (around the cell), so its mean-curvature radius is 2 / (1/1.2 + 1/3.9) ~ 1.8 um. Spicule tips
// are near-umbilic caps whose mean-curvature radius is their tip radius, 0.16 - 0.55 um.
// max_tip_radius_um = 1.0 um lies between the two, with a factor ~1.8 of margin on each side
// (on a geodesic mesh a five-valent vertex on the rim reads 1.8 / 1.146 = 1.56 um, still above).
// separation_um = 0.5 um is about the largest tip radius, so the discretisation noise across one
// spicule's cap yields a single maximum, and well below the 1.5 - 3 um between neighbouring
// spicules' tips on an echinocyte (a few dozen spicules on ~140 um^2), so neighbours do not
// suppress each other.
struct SpiculeDetectionOptions {
  double max_tip_radius_um = 1.0;  // um, > 0: tips have curvature radius below this
  double separation_um = 0.5;      // um, > 0: a tip is the curvature maximum within this distance
  double neck_search_um = 1.0;     // um, > 0: how far from the tip the neck is sought

  // Throws InputError naming the field when a value is not finite or not positive.
  void validate() const;
};

struct Spicule {
  int tip = -1;                                  // vertex (particle) index of the tip
  Eigen::Vector3d tip_position_um{0, 0, 0};      // um (2D: z = 0)
  double tip_radius_um = 0;                      // um, the averaged tip radius of curvature
  double height_um = 0;                          // um, tip above its neck (3D along n_tip; 2D the neck line)
};

struct SpiculeMetrics {
  int dim = 3;
  std::vector<Spicule> spicules;  // ordered by tip index
  double tip_radius_mean_um = 0, tip_radius_sd_um = 0;  // um, over spicules (0 if none)
  double height_mean_um = 0, height_sd_um = 0;          // um, over spicules (0 if none)
  double sphericity = 0;          // dimensionless, 1 for a sphere (2D: a circle)

  int count() const { return static_cast<int>(spicules.size()); }
};

// Per-vertex mean curvature (3D H_v, 2D kappa_i as defined above), 1/um, size N.
// Throws InputError for a malformed membrane (dim not 2 or 3, fewer than 3 particles, positions
// not a multiple of dim or non-finite) and MeshError for a 3D membrane without a matching surface
// or with a non-positive enclosed volume (inward-facing triangles; 2D: a clockwise ring).
std::vector<double> vertex_mean_curvature(const Membrane& membrane);

// Detects and measures the spicules (definitions above). Throws as vertex_mean_curvature, and
// InputError (via options.validate()) for bad options.
SpiculeMetrics measure_spicules(const Membrane& membrane, const SpiculeDetectionOptions& options = {});

}  // namespace erythro
