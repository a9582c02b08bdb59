#include "erythro/analysis/particle_measure.hpp"

namespace erythro {

void particle_measure(const Membrane& mem, const Eigen::VectorXd& x, Eigen::VectorXd& out) {
  const int n = mem.num_particles();
  out.setZero(n);
  if (mem.dim == 3) {
    for (const auto& t : mem.surface->triangles()) {
      const Eigen::Vector3d a = x.segment<3>(3 * t[0]), b = x.segment<3>(3 * t[1]), c = x.segment<3>(3 * t[2]);
      const double third = 0.5 * (b - a).cross(c - a).norm() / 3.0;
      for (int k = 0; k < 3; ++k) out[t[k]] += third;
    }
    return;
  }
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    const double half = 0.5 * (x.segment<2>(2 * j) - x.segment<2>(2 * i)).norm();
    out[i] += half;
    out[j] += half;
  }
}

}  // namespace erythro
