#include "erythro/mesh/prolongate.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

#include <fmt/format.h>

#include "erythro/core/error.hpp"

namespace erythro {
namespace {

using V3 = Eigen::Vector3d;

V3 centroid(const Eigen::VectorXd& x) {
  V3 c = V3::Zero();
  const Eigen::Index n = x.size() / 3;
  for (Eigen::Index i = 0; i < n; ++i) c += x.segment<3>(3 * i);
  return c / static_cast<double>(n);
}

// Radii of the reference points about c: their mean, and the largest relative deviation from it.
std::pair<double, double> sphere_fit(const Eigen::VectorXd& x, const V3& c) {
  const Eigen::Index n = x.size() / 3;
  double mean = 0;
  for (Eigen::Index i = 0; i < n; ++i) mean += (x.segment<3>(3 * i) - c).norm();
  mean /= static_cast<double>(n);
  double dev = 0;
  for (Eigen::Index i = 0; i < n; ++i) dev = std::max(dev, std::abs((x.segment<3>(3 * i) - c).norm() - mean));
  return {mean, dev / mean};
}

// Uniform grid of the coarse triangles' reference centroids, cell >= the largest distance from a
// centroid to its corners: a point inside a triangle's cap then lies in the centroid's cell or
// one of its 26 neighbours.
class TriangleGrid {
 public:
  TriangleGrid(const std::vector<V3>& centroids, double cell, double extent) : cell_(cell), extent_(extent) {
    cells_per_side_ = std::max(1, static_cast<int>(std::ceil(2 * extent_ / cell_)));
    for (std::size_t t = 0; t < centroids.size(); ++t) cells_[key(index(centroids[t]))].push_back(static_cast<int>(t));
  }
  template <class F>
  void for_near(const V3& p, F&& f) const {
    const std::array<int, 3> c = index(p);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const std::array<int, 3> q{c[0] + dx, c[1] + dy, c[2] + dz};
          if (std::any_of(q.begin(), q.end(), [&](int v) { return v < 0 || v >= cells_per_side_; })) continue;
          const auto it = cells_.find(key(q));
          if (it != cells_.end())
            for (int t : it->second) f(t);
        }
  }

 private:
  std::array<int, 3> index(const V3& p) const {
    std::array<int, 3> c{};
    for (int d = 0; d < 3; ++d)
      c[static_cast<std::size_t>(d)] = std::clamp(static_cast<int>(std::floor((p[d] + extent_) / cell_)), 0, cells_per_side_ - 1);
    return c;
  }
  long long key(const std::array<int, 3>& c) const {
    return (static_cast<long long>(c[0]) * cells_per_side_ + c[1]) * cells_per_side_ + c[2];
  }
  double cell_, extent_;
  int cells_per_side_ = 1;
  std::unordered_map<long long, std::vector<int>> cells_;
};

}  // namespace

Prolongation make_prolongation(const Membrane& coarse, const Membrane& fine) {
  if (coarse.dim != 3 || fine.dim != 3 || !coarse.surface || !fine.surface)
    throw Error("prolongate_shape: two 3D surface membranes");
  const V3 cc = centroid(coarse.reference), cf = centroid(fine.reference);
  const auto [rc, dc] = sphere_fit(coarse.reference, cc);
  const auto [rf, df] = sphere_fit(fine.reference, cf);
  constexpr double kTol = 1e-6;
  if (dc > kTol || df > kTol || std::abs(rc - rf) > kTol * rc || (cc - cf).norm() > kTol * rc)
    throw Error(fmt::format("prolongate_shape: the references must be spheres of one radius and centre (coarse: "
                            "radius {} um, deviation {:.2e}, centre ({}, {}, {}); fine: radius {} um, deviation {:.2e}, "
                            "centre ({}, {}, {}))",
                            rc, dc, cc[0], cc[1], cc[2], rf, df, cf[0], cf[1], cf[2]));
  const auto& tris = coarse.surface->triangles();
  auto ref = [&](int v) -> V3 { return coarse.reference.segment<3>(3 * v) - cc; };
  std::vector<V3> centroids(tris.size());
  double reach = 0;
  for (std::size_t t = 0; t < tris.size(); ++t) {
    const V3 a = ref(tris[t][0]), b = ref(tris[t][1]), c = ref(tris[t][2]);
    // The centroid pushed out onto the sphere, so that it lies near the fine points it covers.
    centroids[t] = rc * ((a + b + c) / 3.0).normalized();
    for (const V3& p : {a, b, c}) reach = std::max(reach, (p - centroids[t]).norm());
  }
  const TriangleGrid grid(centroids, 1.01 * reach, 1.01 * rc);
  const int nf = fine.num_particles();
  Prolongation out;
  out.coarse_n = coarse.num_particles();
  out.corner.resize(static_cast<std::size_t>(nf));
  out.weight.resize(static_cast<std::size_t>(nf));
  out.weight_sum.resize(static_cast<std::size_t>(nf));
  for (int i = 0; i < nf; ++i) {
    const V3 u = fine.reference.segment<3>(3 * i) - cf;
    const V3 p = rc * u.normalized();
    // Barycentric coordinates of the ray's crossing of triangle (a, b, c): proportional to the
    // volumes det(u, b, c), det(a, u, c), det(a, b, u), all positive inside an outward triangle.
    int best = -1;
    double best_min = -std::numeric_limits<double>::infinity();
    std::array<double, 3> best_w{};
    grid.for_near(p, [&](int t) {
      const V3 a = ref(tris[static_cast<std::size_t>(t)][0]), b = ref(tris[static_cast<std::size_t>(t)][1]),
               c = ref(tris[static_cast<std::size_t>(t)][2]);
      if (u.dot(a + b + c) <= 0) return;  // the far side of the sphere
      std::array<double, 3> w{u.dot(b.cross(c)), a.dot(u.cross(c)), a.dot(b.cross(u))};
      const double s = w[0] + w[1] + w[2];
      if (!(s > 0)) return;
      for (double& v : w) v /= s;
      const double lo = std::min({w[0], w[1], w[2]});
      if (lo > best_min) {
        best_min = lo;
        best = t;
        best_w = w;
      }
    });
    if (best < 0 || best_min < -1e-6)
      throw Error(fmt::format("prolongate_shape: fine vertex {} lies in no coarse triangle (best barycentric {:.3e})", i, best_min));
    const auto fi = static_cast<std::size_t>(i);
    for (std::size_t k = 0; k < 3; ++k) {
      out.corner[fi][k] = tris[static_cast<std::size_t>(best)][k];
      out.weight[fi][k] = std::max(0.0, best_w[k]);
    }
    out.weight_sum[fi] = out.weight[fi][0] + out.weight[fi][1] + out.weight[fi][2];
  }
  return out;
}

Eigen::VectorXd Prolongation::apply(const Eigen::VectorXd& coarse_x) const {
  if (coarse_x.size() != 3 * static_cast<Eigen::Index>(coarse_n))
    throw Error(fmt::format("Prolongation::apply: {} coordinates for {} coarse particles", coarse_x.size(), coarse_n));
  Eigen::VectorXd out(3 * static_cast<Eigen::Index>(corner.size()));
  for (std::size_t i = 0; i < corner.size(); ++i) {
    V3 x = V3::Zero();
    for (std::size_t k = 0; k < 3; ++k) x += weight[i][k] * coarse_x.segment<3>(3 * corner[i][k]);
    out.segment<3>(3 * static_cast<Eigen::Index>(i)) = x / weight_sum[i];
  }
  return out;
}

void Prolongation::apply_transpose(std::span<const double> fine_g, std::span<double> coarse_g) const {
  if (fine_g.size() != 3 * corner.size() || coarse_g.size() != 3 * static_cast<std::size_t>(coarse_n))
    throw Error(fmt::format("Prolongation::apply_transpose: {} fine and {} coarse coordinates for {} and {} particles",
                            fine_g.size(), coarse_g.size(), corner.size(), coarse_n));
  std::fill(coarse_g.begin(), coarse_g.end(), 0.0);
  for (std::size_t i = 0; i < corner.size(); ++i)
    for (std::size_t k = 0; k < 3; ++k) {
      const double w = weight[i][k] / weight_sum[i];
      for (std::size_t d = 0; d < 3; ++d) coarse_g[3 * static_cast<std::size_t>(corner[i][k]) + d] += w * fine_g[3 * i + d];
    }
}

Eigen::VectorXd prolongate_shape(const Membrane& coarse, const Membrane& fine) {
  return make_prolongation(coarse, fine).apply(coarse.positions);
}


std::vector<int> coarse_sphere_chain(int n, int min_n) {
  std::vector<int> chain{n};
  for (const int base : {30, 10}) {
    if (n <= 2 || (n - 2) % base != 0) continue;
    const int kk = (n - 2) / base;
    int k = static_cast<int>(std::lround(std::sqrt(static_cast<double>(kk))));
    if (k * k != kk) continue;
    while (k % 2 == 0 && base * (k / 2) * (k / 2) + 2 >= min_n) {
      k /= 2;
      chain.push_back(base * k * k + 2);
    }
    break;  // class II first, as make_sphere_with_count
  }
  std::reverse(chain.begin(), chain.end());
  return chain;
}

}  // namespace erythro
