#include "erythro/contact/contact_stiffness.hpp"

#include "erythro/config/coefficient_table.hpp"

namespace erythro {

double mean_edge_length(const Membrane& m) {
  const int d = m.dim;
  double sum = 0;
  long count = 0;
  auto length = [&](int a, int b) { return (m.positions.segment(d * a, d) - m.positions.segment(d * b, d)).norm(); };
  if (d == 2) {
    const int n = m.num_particles();
    for (int i = 0; i < n; ++i) sum += length(i, (i + 1) % n);
    count = n;
  } else {
    for (const auto& e : m.surface->edges()) {
      sum += length(e[0], e[1]);
      ++count;
    }
  }
  return count > 0 ? sum / static_cast<double>(count) : 0.0;
}

double default_contact_stiffness(const ModelParameters& params, const Membrane& membrane, double factor) {
  ModelParameters counted = params;  // the k/N switch counts this membrane's particles
  counted.n = membrane.num_particles();
  return factor * per_interaction_coefficients(counted).k_bend / (mean_edge_length(membrane) * params.radius_um);
}

}  // namespace erythro
