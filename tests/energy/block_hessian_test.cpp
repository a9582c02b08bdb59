#include "erythro/energy/block_hessian.hpp"

#include <gtest/gtest.h>

#include "erythro/core/error.hpp"

namespace erythro {
namespace {

// A path 0 - 1 - 2 in 2D: blocks (0,0) (0,1) (1,0) (1,1) (1,2) (2,1) (2,2), none for (0,2).
TEST(BlockHessian, PatternIsTheGraphPlusTheDiagonalAndRefusesOtherPairs) {
  BlockHessian h(2, {{1}, {0, 2}, {1}});
  EXPECT_EQ(h.num_blocks(), 7);
  EXPECT_GE(h.find(1, 2), 0);
  EXPECT_GE(h.find(2, 2), 0);
  EXPECT_EQ(h.find(0, 2), -1);
  const double b[4] = {1, 2, 3, 4};
  EXPECT_THROW(h.add(0, 2, b), Error);
}

// add_symmetric puts s b at (i, j) and s b^T at (j, i); multiply_add is y += H x with that layout.
TEST(BlockHessian, SymmetricBlocksAndProductMatchTheDenseMatrix) {
  BlockHessian h(2, {{1}, {0, 2}, {1}});
  const double b01[4] = {1, 2, 3, 4}, d1[4] = {5, 6, 6, 7};
  h.add_symmetric(0, 1, b01, 2.0);
  h.add_symmetric(1, 1, d1);
  // Dense: rows/cols (x0 y0 x1 y1 x2 y2).
  const double dense[6][6] = {{0, 0, 2, 4, 0, 0}, {0, 0, 6, 8, 0, 0}, {2, 6, 5, 6, 0, 0},
                              {4, 8, 6, 7, 0, 0}, {0, 0, 0, 0, 0, 0}, {0, 0, 0, 0, 0, 0}};
  const std::vector<double> x = {1, -2, 0.5, 3, 7, -1};
  std::vector<double> y(6, 1.0);
  h.multiply_add(x, y);
  for (int r = 0; r < 6; ++r) {
    double e = 1.0;
    for (int c = 0; c < 6; ++c) e += dense[r][c] * x[static_cast<std::size_t>(c)];
    EXPECT_DOUBLE_EQ(y[static_cast<std::size_t>(r)], e) << "row " << r;
  }
  h.set_zero();
  for (double v : h.values()) EXPECT_EQ(v, 0.0);
}

TEST(BlockHessian, RefusesABadDimensionOrNeighbour) {
  EXPECT_THROW(BlockHessian(4, {{}}), Error);
  EXPECT_THROW(BlockHessian(3, {{5}}), Error);
}

}  // namespace
}  // namespace erythro
