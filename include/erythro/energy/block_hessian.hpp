#pragma once
#include <span>
#include <vector>

namespace erythro {

// The sparse second derivative d2E/dx2 (pN/um) of an energy, stored as dim x dim blocks, one per
// pair of particles that share an interaction (and one per particle on the diagonal). Block (i, j)
// holds d2E / dx_{i,r} dx_{j,c} at [r * dim + c]; both (i, j) and (j, i) are stored, so the matrix
// is symmetric by construction when every term adds both. Connectivity (the pattern) is fixed at
// construction; values are zeroed and refilled per assembly, so refilling allocates nothing.
class BlockHessian {
 public:
  // graph: for each particle the others it shares an interaction with (EnergyModel::
  // interaction_graph(): sorted or not, no self); dim 2 or 3.
  BlockHessian(int dim, const std::vector<std::vector<int>>& graph);

  int dim() const { return dim_; }
  int num_particles() const { return static_cast<int>(row_start_.size()) - 1; }
  int num_blocks() const { return static_cast<int>(cols_.size()); }

  void set_zero();

  // Index of block (i, j) (values() from dim*dim times it), -1 when the pair is not in the
  // pattern. Rows are short (the particles one interacts with): a linear scan.
  int find(int i, int j) const {
    if (i < 0 || i >= num_particles()) return -1;
    const int end = row_start_[static_cast<std::size_t>(i) + 1];
    for (int k = row_start_[static_cast<std::size_t>(i)]; k < end; ++k)
      if (cols_[static_cast<std::size_t>(k)] == j) return k;
    return -1;
  }
  // Adds b (dim x dim, row-major as above) to block (i, j). Throws erythro::Error when (i, j) is
  // not in the pattern (a term coupling particles the interaction graph does not know).
  void add(int i, int j, const double* b) {
    const int k = find(i, j);
    if (k < 0) not_in_pattern(i, j);
    const int dd = dim_ * dim_;
    double* v = values_.data() + static_cast<std::ptrdiff_t>(k) * dd;
    for (int r = 0; r < dd; ++r) v[r] += b[r];
  }
  // Adds s * b to block (i, j) and s * b^T to block (j, i) (i != j), or s * b to (i, i).
  void add_symmetric(int i, int j, const double* b, double s = 1.0);

  // y += H x, x and y of size dim * N.
  void multiply_add(std::span<const double> x, std::span<double> y) const;

  // The pattern, block-CSR by particle: row i's blocks are [row_start()[i], row_start()[i + 1]),
  // their column particles cols() (sorted, the diagonal included); values() holds dim*dim doubles
  // per block.
  const std::vector<int>& row_start() const { return row_start_; }
  const std::vector<int>& cols() const { return cols_; }
  const std::vector<double>& values() const { return values_; }
  std::vector<double>& values() { return values_; }

 private:
  [[noreturn]] static void not_in_pattern(int i, int j);
  int dim_;
  std::vector<int> row_start_, cols_;
  std::vector<double> values_;
};

}  // namespace erythro
