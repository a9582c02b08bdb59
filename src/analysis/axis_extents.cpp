#include "erythro/analysis/axis_extents.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace erythro {

AxisExtents axis_extents(const Eigen::VectorXd& x) {
  const Eigen::Index n = x.size() / 3;
  const auto xs = x(Eigen::seqN(0, n, 3)), ys = x(Eigen::seqN(1, n, 3)), zs = x(Eigen::seqN(2, n, 3));
  AxisExtents e{xs.maxCoeff() - xs.minCoeff(), ys.maxCoeff() - ys.minCoeff(), zs.maxCoeff() - zs.minCoeff(), 0,
                std::numeric_limits<double>::infinity()};
  constexpr int kDirections = 360;
  for (int k = 0; k < kDirections; ++k) {
    const double a = M_PI * k / kDirections, c = std::cos(a), s = std::sin(a);
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (Eigen::Index i = 0; i < n; ++i) {
      const double t = c * ys[i] + s * zs[i];
      lo = std::min(lo, t);
      hi = std::max(hi, t);
    }
    e.width_max = std::max(e.width_max, hi - lo);
    e.width_min = std::min(e.width_min, hi - lo);
  }
  return e;
}

void align_major_axis_with_y(Eigen::VectorXd& x) {
  const Eigen::Index n = x.size() / 3;
  const double count = static_cast<double>(n);
  double my = 0, mz = 0;
  for (Eigen::Index i = 0; i < n; ++i) my += x[3 * i + 1] / count, mz += x[3 * i + 2] / count;
  double syy = 0, szz = 0, syz = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double y = x[3 * i + 1] - my, z = x[3 * i + 2] - mz;
    syy += y * y, szz += z * z, syz += y * z;
  }
  const double a = 0.5 * std::atan2(2 * syz, syy - szz);  // angle of the major axis from y
  const double c = std::cos(a), s = std::sin(a);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double y = x[3 * i + 1], z = x[3 * i + 2];
    x[3 * i + 1] = c * y + s * z;
    x[3 * i + 2] = -s * y + c * z;
  }
}

}  // namespace erythro
