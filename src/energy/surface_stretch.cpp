#include <algorithm>
#include <numeric>

#include "erythro/core/error.hpp"
#include "erythro/energy/surface_terms.hpp"
#include "vec3.hpp"

namespace erythro {
using detail::V3;

SurfaceStretch::SurfaceStretch(std::shared_ptr<const SurfaceTopology> topo, std::vector<double> k, std::vector<double> l0)
    : topo_(std::move(topo)), k_(std::move(k)), l0_(std::move(l0)) {
  if (static_cast<int>(k_.size()) != topo_->num_edges() || l0_.size() != k_.size())
    throw Error("SurfaceStretch: k and l0 need one entry per edge");
}

template <class OnInteraction>
double SurfaceStretch::sum(std::span<const double> x, std::span<double> grad, OnInteraction&& on_interaction) const {
  const auto& edges = topo_->edges();
  double e = 0.0;
  for (std::size_t i = 0; i < edges.size(); ++i) {
    if (k_[i] == 0.0) continue;  // switched off (e.g. frozen: all its particles fixed)
    const auto [a, b] = edges[i];
    const V3 d = detail::load3(x, b) - detail::load3(x, a);
    const double l = d.norm();
    const double dl = l - l0_[i];
    const double ei = 0.5 * k_[i] * dl * dl;
    e += ei;
    on_interaction(i, ei);
    if (!grad.empty()) {
      const V3 f = (k_[i] * dl / l) * d;
      detail::add3(grad, b, f);
      detail::add3(grad, a, -f);
    }
  }
  return e;
}

double SurfaceStretch::evaluate(std::span<const double> x, std::span<double> grad) const {
  return sum(x, grad, [](auto, double) {});
}

bool SurfaceStretch::energy_per_particle(std::span<const double> x, std::span<double> e) const {
  const auto& edges = topo_->edges();
  sum(x, {}, [&](std::size_t i, double ei) {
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
