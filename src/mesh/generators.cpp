#include "erythro/mesh/generators.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <tuple>
#include <unordered_map>
#include <vector>

#include <Eigen/Geometry>
#include <fmt/format.h>

#include "erythro/core/error.hpp"
#include "erythro/core/limits.hpp"

namespace erythro {
namespace {

using Tri = std::array<int, 3>;
using V3 = Eigen::Vector3d;

std::vector<V3> icosahedron_vertices() {
  const double p = (1.0 + std::sqrt(5.0)) / 2.0;
  return {{-1, p, 0}, {1, p, 0}, {-1, -p, 0}, {1, -p, 0}, {0, -1, p}, {0, 1, p},
          {0, -1, -p}, {0, 1, -p}, {p, 0, -1}, {p, 0, 1}, {-p, 0, -1}, {-p, 0, 1}};
}

std::vector<Tri> icosahedron_faces() {
  return {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
          {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
          {3, 8, 9},  {4, 9, 5},  {2, 4, 11},  {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
}

void orient_outward(const std::vector<V3>& v, std::vector<Tri>& tris) {
  for (auto& t : tris) {
    const V3 n = (v[t[1]] - v[t[0]]).cross(v[t[2]] - v[t[0]]);
    if (n.dot(v[t[0]] + v[t[1]] + v[t[2]]) < 0) std::swap(t[1], t[2]);
  }
}

Membrane assemble(std::vector<V3> v, std::vector<Tri> tris, double radius) {
  for (auto& p : v) p = radius * p.normalized();
  orient_outward(v, tris);
  Membrane m;
  m.dim = 3;
  m.reference_radius = radius;
  m.positions.resize(3 * static_cast<Eigen::Index>(v.size()));
  for (std::size_t i = 0; i < v.size(); ++i) m.positions.segment<3>(3 * static_cast<Eigen::Index>(i)) = v[i];
  m.reference = m.positions;
  m.surface = std::make_shared<SurfaceTopology>(static_cast<int>(v.size()), std::move(tris));
  return m;
}

// Class I (n,0): each icosahedron face split by a barycentric grid into n^2 triangles.
void class_one(int n, std::vector<V3>& verts, std::vector<Tri>& tris) {
  const auto base = icosahedron_vertices();
  const auto faces = icosahedron_faces();
  verts = base;
  // Shared edge vertices keyed by (min corner, max corner, step from min corner).
  std::map<std::tuple<int, int, int>, int> edge_vertex;
  auto grid_vertex = [&](const Tri& f, int i, int j) -> int {
    // point = f0 + i/n (f1 - f0) + j/n (f2 - f0); corners and edges are shared between faces.
    const int k = n - i - j;
    if (i == 0 && j == 0) return f[0];
    if (i == n) return f[1];
    if (j == n) return f[2];
    auto on_edge = [&](int a, int b, int steps_from_a) {
      const int lo = std::min(a, b), hi = std::max(a, b);
      const int s = (a == lo) ? steps_from_a : n - steps_from_a;
      auto [it, inserted] = edge_vertex.try_emplace({lo, hi, s}, static_cast<int>(verts.size()));
      if (inserted) {
        verts.push_back(base[lo] + (base[hi] - base[lo]) * (static_cast<double>(s) / n));
      }
      return it->second;
    };
    if (j == 0) return on_edge(f[0], f[1], i);
    if (i == 0) return on_edge(f[0], f[2], j);
    if (k == 0) return on_edge(f[1], f[2], j);
    verts.push_back(base[f[0]] + (base[f[1]] - base[f[0]]) * (static_cast<double>(i) / n) +
                    (base[f[2]] - base[f[0]]) * (static_cast<double>(j) / n));
    return static_cast<int>(verts.size()) - 1;
  };
  for (const auto& f : faces) {
    std::vector<std::vector<int>> idx(n + 1);
    for (int i = 0; i <= n; ++i) {
      idx[i].resize(n + 1 - i);
      for (int j = 0; j + i <= n; ++j) idx[i][j] = grid_vertex(f, i, j);
    }
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j + i < n; ++j) {
        tris.push_back({idx[i][j], idx[i + 1][j], idx[i][j + 1]});
        if (i + j + 1 < n) tris.push_back({idx[i + 1][j], idx[i + 1][j + 1], idx[i][j + 1]});
      }
    }
  }
}

// sqrt(3)-subdivision: a vertex at each face centroid, original edges flipped.
void sqrt3_subdivide(std::vector<V3>& verts, std::vector<Tri>& tris) {
  orient_outward(verts, tris);
  const int nv = static_cast<int>(verts.size());
  std::unordered_map<std::uint64_t, int> face_of_half_edge;
  for (int t = 0; t < static_cast<int>(tris.size()); ++t) {
    const auto& f = tris[t];
    verts.push_back((verts[f[0]] + verts[f[1]] + verts[f[2]]) / 3.0);
    for (int k = 0; k < 3; ++k) {
      face_of_half_edge[(static_cast<std::uint64_t>(f[k]) << 32) | static_cast<std::uint32_t>(f[(k + 1) % 3])] = t;
    }
  }
  std::vector<Tri> out;
  out.reserve(3 * tris.size());
  for (int t = 0; t < static_cast<int>(tris.size()); ++t) {
    const auto& f = tris[t];
    for (int k = 0; k < 3; ++k) {
      const int a = f[k], b = f[(k + 1) % 3];
      if (a > b) continue;  // each edge once
      const int t2 = face_of_half_edge.at((static_cast<std::uint64_t>(b) << 32) | static_cast<std::uint32_t>(a));
      const int c1 = nv + t, c2 = nv + t2;
      out.push_back({a, c2, c1});
      out.push_back({b, c1, c2});
    }
  }
  tris = std::move(out);
}

}  // namespace

Membrane make_ring(int n, double radius_um) {
  if (n < 3) throw InputError("n", std::to_string(n), "a 2D ring needs at least 3 particles");
  if (n > limits::kMaxParticles)
    throw InputError("n", std::to_string(n), fmt::format("at most {} particles", limits::kMaxParticles));
  if (!(radius_um > 0) || !std::isfinite(radius_um))
    throw InputError("radius", fmt::format("{} um", radius_um), "a positive, finite length");
  Membrane m;
  m.dim = 2;
  m.reference_radius = radius_um;
  m.positions.resize(2 * n);
  for (int i = 0; i < n; ++i) {
    const double phi = 2.0 * std::numbers::pi * i / n;
    m.positions[2 * i] = radius_um * std::cos(phi);
    m.positions[2 * i + 1] = radius_um * std::sin(phi);
  }
  m.reference = m.positions;
  return m;
}

Membrane make_icosphere(GeodesicClass cls, int n, double radius_um) {
  if (n < 1) throw InputError("geodesic frequency", std::to_string(n), "an integer >= 1");
  if (!(radius_um > 0) || !std::isfinite(radius_um))
    throw InputError("radius", fmt::format("{} um", radius_um), "a positive, finite length");
  std::vector<V3> verts;
  std::vector<Tri> tris;
  class_one(n, verts, tris);
  if (cls == GeodesicClass::II) {
    for (auto& p : verts) p.normalize();
    sqrt3_subdivide(verts, tris);
  }
  return assemble(std::move(verts), std::move(tris), radius_um);
}

namespace {
bool perfect_square_of(int value, int& root) {
  if (value <= 0) return false;
  root = static_cast<int>(std::lround(std::sqrt(static_cast<double>(value))));
  return root * root == value;
}
}  // namespace

bool is_geodesic_sphere_count(int num_vertices) {
  int r = 0;
  return num_vertices > 2 && (((num_vertices - 2) % 30 == 0 && perfect_square_of((num_vertices - 2) / 30, r)) ||
                              ((num_vertices - 2) % 10 == 0 && perfect_square_of((num_vertices - 2) / 10, r)));
}

std::string describe_sphere_count(int num_vertices) {
  int r = 0;
  if ((num_vertices - 2) % 30 == 0 && perfect_square_of((num_vertices - 2) / 30, r))
    return fmt::format("geodesic icosahedral sphere class II ({},{})", r, r);
  if ((num_vertices - 2) % 10 == 0 && perfect_square_of((num_vertices - 2) / 10, r))
    return fmt::format("geodesic icosahedral sphere class I ({},0)", r);
  return "not realised by a geodesic icosahedral sphere";
}

Membrane make_sphere_with_count(int num_vertices, double radius_um) {
  if (num_vertices > limits::kMaxParticles)
    throw InputError("n", std::to_string(num_vertices),
                     fmt::format("at most {} particles (the geodesic spheres up to it: ..., 122882, 491522, "
                                 "1966082)", limits::kMaxParticles));
  int r = 0;
  if (num_vertices > 2 && (num_vertices - 2) % 30 == 0 && perfect_square_of((num_vertices - 2) / 30, r))
    return make_icosphere(GeodesicClass::II, r, radius_um);
  if (num_vertices > 2 && (num_vertices - 2) % 10 == 0 && perfect_square_of((num_vertices - 2) / 10, r))
    return make_icosphere(GeodesicClass::I, r, radius_um);
  // Suggest the nearest counts that exist.
  std::vector<int> counts;
  for (int k = 1; k <= 64; ++k) {
    counts.push_back(10 * k * k + 2);
    counts.push_back(30 * k * k + 2);
  }
  std::sort(counts.begin(), counts.end());
  int below = 12, above = counts.back();
  for (int c : counts) {
    if (c < num_vertices) below = c;
    if (c > num_vertices) { above = c; break; }
  }
  throw InputError("n", std::to_string(num_vertices),
                   fmt::format("a 3D particle count realised by a geodesic sphere: 10k^2+2 (class I: 12, 42, "
                               "92, 162, 252, 362, 492, 642, ...) or 30k^2+2 (class II: 32, 122, 272, 482, "
                               "752, 1082, 1472, 1922, ..., 7682, 30722); nearest: {} and {}",
                               below, above));
}

Membrane refine(const Membrane& membrane) {
  const int n = membrane.num_particles();
  Membrane out;
  out.dim = membrane.dim;
  out.reference_radius = membrane.reference_radius;
  if (membrane.dim == 2) {
    out.positions.resize(4 * n);
    out.reference.resize(4 * n);
    for (int i = 0; i < n; ++i) {
      const int j = (i + 1) % n;
      out.positions.segment<2>(4 * i) = membrane.positions.segment<2>(2 * i);
      out.positions.segment<2>(4 * i + 2) =
          0.5 * (membrane.positions.segment<2>(2 * i) + membrane.positions.segment<2>(2 * j));
      out.reference.segment<2>(4 * i) = membrane.reference.segment<2>(2 * i);
      const Eigen::Vector2d mid = 0.5 * (membrane.reference.segment<2>(2 * i) + membrane.reference.segment<2>(2 * j));
      out.reference.segment<2>(4 * i + 2) = membrane.reference_radius * mid.normalized();
    }
    return out;
  }
  const SurfaceTopology& topo = *membrane.surface;
  const int ne = topo.num_edges();
  out.positions.resize(3 * (n + ne));
  out.reference.resize(3 * (n + ne));
  out.positions.head(3 * n) = membrane.positions;
  out.reference.head(3 * n) = membrane.reference;
  for (int e = 0; e < ne; ++e) {
    const auto [a, b] = topo.edges()[e];
    out.positions.segment<3>(3 * (n + e)) =
        0.5 * (membrane.positions.segment<3>(3 * a) + membrane.positions.segment<3>(3 * b));
    const V3 mid = 0.5 * (membrane.reference.segment<3>(3 * a) + membrane.reference.segment<3>(3 * b));
    out.reference.segment<3>(3 * (n + e)) = membrane.reference_radius * mid.normalized();
  }
  std::vector<Tri> tris;
  tris.reserve(4 * topo.triangles().size());
  for (const auto& t : topo.triangles()) {
    const int m01 = n + topo.find_edge(t[0], t[1]);
    const int m12 = n + topo.find_edge(t[1], t[2]);
    const int m20 = n + topo.find_edge(t[2], t[0]);
    tris.push_back({t[0], m01, m20});
    tris.push_back({t[1], m12, m01});
    tris.push_back({t[2], m20, m12});
    tris.push_back({m01, m12, m20});
  }
  out.surface = std::make_shared<SurfaceTopology>(n + ne, std::move(tris));
  return out;
}

}  // namespace erythro
