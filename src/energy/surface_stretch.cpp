#include <algorithm>
#include <array>
#include <numeric>

#include "erythro/core/error.hpp"
#include "spring_kernel.hpp"
#include "erythro/energy/block_hessian.hpp"
#include "erythro/energy/surface_terms.hpp"
#include "vec3.hpp"

namespace erythro {
using detail::V3;

SurfaceStretch::SurfaceStretch(std::shared_ptr<const SurfaceTopology> topo, std::vector<double> k, std::vector<double> l0)
    : topo_(std::move(topo)), k_(std::move(k)), l0_(std::move(l0)) {
  if (static_cast<int>(k_.size()) != topo_->num_edges() || l0_.size() != k_.size())
    throw Error("SurfaceStretch: k and l0 need one entry per edge");
  schedule_ = detail::ElementSchedule::build<2>(topo_->num_edges(), topo_->num_vertices(),
                                                [&](int i) { return topo_->edges()[static_cast<std::size_t>(i)]; });
}

template <class OnInteraction>
double SurfaceStretch::sum(std::span<const double> x, std::span<double> grad, std::size_t begin, std::size_t end,
                         OnInteraction&& on_interaction) const {
  const auto& edges = topo_->edges();
  double e = 0.0;
  for (std::size_t i = begin; i < end; ++i) {
    if (k_[i] == 0.0) continue;  // switched off (e.g. frozen: all its particles fixed)
    const auto [a, b] = edges[i];
    std::array<detail::P3<double>, 2> g;
    const double ei = detail::spring_energy(detail::load_p3(x, a), detail::load_p3(x, b), k_[i], l0_[i], grad.empty() ? nullptr : &g);
    e += ei;
    on_interaction(i, ei);
    if (!grad.empty()) {
      for (int c = 0; c < 3; ++c) grad[3 * static_cast<std::size_t>(b) + c] += g[1][c];
      for (int c = 0; c < 3; ++c) grad[3 * static_cast<std::size_t>(a) + c] += g[0][c];
    }
  }
  return e;
}

double SurfaceStretch::evaluate(std::span<const double> x, std::span<double> grad) const {
  return schedule_.sum([&](int begin, int end) {
    return sum(x, grad, static_cast<std::size_t>(begin), static_cast<std::size_t>(end), [](auto, double) {});
  });
}

// d2E/dx_b2 = k [u u^T + (1 - l0/l)(I - u u^T)], u = d/l; the a-a block is the same, a-b its
// negative.
bool SurfaceStretch::add_hessian(std::span<const double> x, BlockHessian& h) const {
  const auto& edges = topo_->edges();
  for (std::size_t i = 0; i < edges.size(); ++i) {
    if (k_[i] == 0.0) continue;
    const auto [a, b] = edges[i];
    const V3 d = detail::load3(x, b) - detail::load3(x, a);
    const double l = d.norm();
    const V3 u = d / l;
    const double s = 1.0 - l0_[i] / l;
    Eigen::Matrix<double, 3, 3, Eigen::RowMajor> m = (k_[i] * (1.0 - s)) * (u * u.transpose());
    m.diagonal().array() += k_[i] * s;
    h.add(a, a, m.data());
    h.add(b, b, m.data());
    m = -m;
    h.add(a, b, m.data());
    h.add(b, a, m.data());
  }
  return true;
}

bool SurfaceStretch::energy_per_particle(std::span<const double> x, std::span<double> e) const {
  const auto& edges = topo_->edges();
  sum(x, {}, 0, k_.size(), [&](std::size_t i, double ei) {
    e[edges[i][0]] += 0.5 * ei;
    e[edges[i][1]] += 0.5 * ei;
  });
  return true;
}

double SurfaceStretch::characteristic_force() const {
  return *std::max_element(k_.begin(), k_.end()) * std::accumulate(l0_.begin(), l0_.end(), 0.0) /
         static_cast<double>(l0_.size());
}

}  // namespace erythro
