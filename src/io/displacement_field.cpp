#include "erythro/io/displacement_field.hpp"

namespace erythro {

VtkField displacement_field(int dim, const Eigen::VectorXd& positions, const Eigen::VectorXd& reference) {
  VtkField f{"displacement_um", 3, {}};
  const int n = static_cast<int>(positions.size()) / dim;
  f.values.reserve(3 * static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
    for (int d = 0; d < 3; ++d) f.values.push_back(d < dim ? positions[dim * i + d] - reference[dim * i + d] : 0.0);
  return f;
}

}  // namespace erythro
