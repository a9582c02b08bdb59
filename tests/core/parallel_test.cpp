#include "erythro/core/parallel.hpp"

#include <gtest/gtest.h>

#include "support/input_error.hpp"

namespace erythro {
namespace {

TEST(Parallel, RefusesThreadCountsOutsideOneTo1024) {
  const int before = num_threads();
  EXPECT_GE(before, 1);
  for (int bad : {0, -1, 1025}) {
    try {
      set_num_threads(bad);
      ADD_FAILURE() << bad << " accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), "threads");
      EXPECT_NE(std::string(e.what()).find("from 1 to 1024"), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(num_threads(), before);  // a refused value changes nothing
  set_num_threads(3);
  EXPECT_EQ(num_threads(), threading_available() ? 3 : 1);
  set_num_threads(before);
}

}  // namespace
}  // namespace erythro
