#include "erythro/energy/block_hessian.hpp"

#include <algorithm>
#include <string>

#include "erythro/core/error.hpp"

namespace erythro {

BlockHessian::BlockHessian(int dim, const std::vector<std::vector<int>>& graph) : dim_(dim) {
  if (dim != 2 && dim != 3) throw Error("BlockHessian: dim " + std::to_string(dim) + " (2 or 3)");
  const int n = static_cast<int>(graph.size());
  row_start_.assign(static_cast<std::size_t>(n) + 1, 0);
  std::vector<int> row;
  for (int i = 0; i < n; ++i) {
    row.assign(graph[static_cast<std::size_t>(i)].begin(), graph[static_cast<std::size_t>(i)].end());
    row.push_back(i);
    std::sort(row.begin(), row.end());
    row.erase(std::unique(row.begin(), row.end()), row.end());
    for (int j : row)
      if (j < 0 || j >= n) throw Error("BlockHessian: particle " + std::to_string(i) + " lists " + std::to_string(j));
    cols_.insert(cols_.end(), row.begin(), row.end());
    row_start_[static_cast<std::size_t>(i) + 1] = static_cast<int>(cols_.size());
  }
  values_.assign(cols_.size() * static_cast<std::size_t>(dim * dim), 0.0);
}

void BlockHessian::set_zero() { std::fill(values_.begin(), values_.end(), 0.0); }

void BlockHessian::not_in_pattern(int i, int j) {
  throw Error("BlockHessian: particles " + std::to_string(i) + " and " + std::to_string(j) +
              " are coupled by a term but not by the interaction graph");
}

void BlockHessian::add_symmetric(int i, int j, const double* b, double s) {
  const int d = dim_;
  double tmp[9], tr[9];
  for (int r = 0; r < d * d; ++r) tmp[r] = s * b[r];
  add(i, j, tmp);
  if (i == j) return;
  for (int r = 0; r < d; ++r)
    for (int c = 0; c < d; ++c) tr[c * d + r] = tmp[r * d + c];
  add(j, i, tr);
}

void BlockHessian::multiply_add(std::span<const double> x, std::span<double> y) const {
  const int n = num_particles(), d = dim_, dd = d * d;
  for (int i = 0; i < n; ++i) {
    double acc[3] = {0, 0, 0};
    for (int k = row_start_[static_cast<std::size_t>(i)]; k < row_start_[static_cast<std::size_t>(i) + 1]; ++k) {
      const double* v = values_.data() + static_cast<std::ptrdiff_t>(k) * dd;
      const double* xj = x.data() + static_cast<std::ptrdiff_t>(d) * cols_[static_cast<std::size_t>(k)];
      for (int r = 0; r < d; ++r)
        for (int c = 0; c < d; ++c) acc[r] += v[r * d + c] * xj[c];
    }
    for (int r = 0; r < d; ++r) y[static_cast<std::size_t>(d * i + r)] += acc[r];
  }
}

}  // namespace erythro
