#pragma once
#include "erythro/mesh/membrane.hpp"

namespace erythro {

// Winding number of the membrane's closed surface (3D, sum of signed solid angles / 4 pi, Van
// Oosterom & Strackee 1983) or closed ring (2D, sum of signed angles / 2 pi) about point p
// (size dim, um): ~1 inside, ~0 outside, for an outward/counter-clockwise membrane.
double winding_number(const Membrane& membrane, const double* p);
inline bool point_inside(const Membrane& membrane, const double* p) { return winding_number(membrane, p) > 0.5; }

// Distance (um) from p to the membrane's surface: its triangles (3D) or its links (2D).
double distance_to_membrane(const Membrane& membrane, const double* p);

// How far p lies inside the membrane: distance_to_membrane when point_inside, else 0 (um).
double depth_inside(const Membrane& membrane, const double* p);

}  // namespace erythro
