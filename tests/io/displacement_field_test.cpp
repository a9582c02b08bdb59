#include "erythro/io/displacement_field.hpp"

#include <gtest/gtest.h>

namespace erythro {
namespace {

TEST(DisplacementField, PositionsMinusReferenceWithZeroZInTwoDimensions) {
  Eigen::VectorXd x(4), ref(4);
  x << 1.0, 2.0, 3.5, -1.0;
  ref << 0.5, 2.0, 1.0, 1.0;
  const VtkField f = displacement_field(2, x, ref);
  EXPECT_EQ(f.name, "displacement_um");
  EXPECT_EQ(f.components, 3);
  EXPECT_EQ(f.values, (std::vector<double>{0.5, 0.0, 0.0, 2.5, -2.0, 0.0}));
}

TEST(DisplacementField, ThreeComponentsPerParticleInThreeDimensions) {
  Eigen::VectorXd x(6), ref(6);
  x << 1, 2, 3, 4, 5, 6;
  ref << 1, 1, 1, 2, 2, 2;
  EXPECT_EQ(displacement_field(3, x, ref).values, (std::vector<double>{0, 1, 2, 2, 3, 4}));
}

}  // namespace
}  // namespace erythro
