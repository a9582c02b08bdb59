#include "erythro/energy/batch_plan.hpp"

#include <array>
#include <set>
#include <vector>

#include <gtest/gtest.h>

#include "erythro/mesh/generators.hpp"

namespace erythro {
namespace {

// The plan of the hinges of a 1922-particle sphere: in every batch each distinct particle once,
// and each (element, point) slot exactly once, under the particle it names, in element order.
TEST(BatchPlan, EverySlotOnceUnderItsParticleInElementOrder) {
  const Membrane m = make_sphere_with_count(1922, 3.3);
  const auto& topo = *m.surface;
  auto hinge = [&](int i) {
    const Hinge& h = topo.hinges()[static_cast<std::size_t>(i)];
    return std::array<int, 4>{h.a, h.b, h.v0, h.v1};
  };
  const int n = topo.num_edges();
  const auto plan = detail::BatchPlan::build<4>(n, topo.num_vertices(), hinge);
  const int batches = (n + detail::kBatchSize - 1) / detail::kBatchSize;
  ASSERT_EQ(plan.first.size(), static_cast<std::size_t>(batches) + 1);
  ASSERT_EQ(plan.start.size(), plan.particle.size() + 1);
  ASSERT_EQ(plan.slot.size(), 4 * static_cast<std::size_t>(n));
  for (int k = 0; k < batches; ++k) {
    const int lo = k * detail::kBatchSize, count = std::min(detail::kBatchSize, n - lo);
    std::set<int> particles;
    std::vector<int> seen(4 * static_cast<std::size_t>(detail::kBatchSize), 0);
    for (int e = plan.first[static_cast<std::size_t>(k)]; e < plan.first[static_cast<std::size_t>(k) + 1]; ++e) {
      const int p = plan.particle[static_cast<std::size_t>(e)];
      EXPECT_TRUE(particles.insert(p).second) << "particle " << p << " twice in batch " << k;
      int last_j = -1;
      for (int q = plan.start[static_cast<std::size_t>(e)]; q < plan.start[static_cast<std::size_t>(e) + 1]; ++q) {
        const int slot = plan.slot[static_cast<std::size_t>(q)];
        const int m3 = slot / detail::kBatchSize, j = slot % detail::kBatchSize;
        ASSERT_EQ(m3 % 3, 0);
        const int point = m3 / 3;
        ASSERT_LT(j, count);
        EXPECT_EQ(hinge(lo + j)[static_cast<std::size_t>(point)], p) << "batch " << k << " slot " << slot;
        EXPECT_GT(j, last_j) << "slots of particle " << p << " out of element order";
        last_j = j;
        ++seen[static_cast<std::size_t>(4 * j + point)];
      }
    }
    for (int j = 0; j < count; ++j)
      for (int point = 0; point < 4; ++point) EXPECT_EQ(seen[static_cast<std::size_t>(4 * j + point)], 1) << k << " " << j;
  }
}

}  // namespace
}  // namespace erythro
