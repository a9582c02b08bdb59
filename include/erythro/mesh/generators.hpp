#pragma once
#include <string>

#include "erythro/mesh/membrane.hpp"

namespace erythro {

// A ring of n particles counter-clockwise on a circle of the given radius (um), particle 0 on +x.
// Reference = positions. Requires n >= 3.
Membrane make_ring(int n, double radius_um);

// Geodesic icosahedral sphere. Class I (n,0): 10 n^2 + 2 vertices (each icosahedron face
// split into n^2 triangles). Class II (n,n): 30 n^2 + 2 vertices (sqrt(3)-subdivision of class I).
// Vertices projected onto the sphere of the given radius (um); reference = positions.
enum class GeodesicClass { I, II };
Membrane make_icosphere(GeodesicClass cls, int n, double radius_um);

// The geodesic sphere with exactly `num_vertices` vertices (class II preferred when both exist,
// as the thesis's 122/482/1922 are class II). Throws InputError (field "n") when no class I or
// class II sphere has that vertex count, listing the nearest counts that exist.
Membrane make_sphere_with_count(int num_vertices, double radius_um);

// True when a class I or class II geodesic sphere has exactly num_vertices vertices.
bool is_geodesic_sphere_count(int num_vertices);

// Human-readable description of the mesh family realising num_vertices, e.g. "class II (4,4)".
std::string describe_sphere_count(int num_vertices);

// Adaptive refinement (thesis Sec. 3.2.4). 2D: a particle is inserted at the midpoint of every
// link (N -> 2N). 3D: every triangle is split in four through its edge midpoints
// (N -> N + N_edges). Current positions get plain midpoints; the reference configuration is
// refined the same way and its new vertices projected back onto the reference circle/sphere,
// so reference lengths and areas are those the refined mesh has on the initial circle/sphere.
Membrane refine(const Membrane& membrane);

}  // namespace erythro
