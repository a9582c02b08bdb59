#pragma once
// The particles each batch of a term's batched element loop touches (src/energy/element_batch.hpp;
// issue 17). Built once per term from its elements' particle lists; allocates nothing afterwards.
#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

namespace erythro::detail {

inline constexpr int kBatchSize = 64;

// Which particles each batch of kBatchSize consecutive elements (batch k: elements
// [k kBatchSize, (k + 1) kBatchSize)) touches, built once per term: each distinct particle once,
// in the order of first appearance, with the batch slots where it sits (slot = 3 m kBatchSize + j:
// point m of element j), in element order. The gather then loads each particle once; the scatter
// sums a particle's contributions in a register, in element order (the same additions, in the same
// order, as adding element by element), and stores it once: no chain of stores and reloads through
// memory when consecutive elements share a particle.
struct BatchPlan {
  std::vector<int> first;     // per batch: its first entry in particle; size batches + 1
  std::vector<int> particle;  // the batches' distinct particles
  std::vector<int> start;     // per entry of particle: its first slot; size particle.size() + 1
  std::vector<int> slot;      // the slots, particle by particle

  // vertices_of(i): element i's particles (std::array<int, P>, none repeated).
  template <std::size_t P, class VerticesOf>
  static BatchPlan build(int num_elements, int num_particles, VerticesOf&& vertices_of) {
    BatchPlan plan;
    std::vector<int> local(static_cast<std::size_t>(num_particles), -1);  // particle -> its entry in this batch
    std::vector<std::vector<int>> slots;
    plan.first.push_back(0);
    plan.start.push_back(0);
    for (int lo = 0; lo < num_elements; lo += kBatchSize) {
      const int hi = std::min(num_elements, lo + kBatchSize);
      std::vector<int> batch;
      slots.clear();
      for (int i = lo; i < hi; ++i) {
        const std::array<int, P> v = vertices_of(i);
        for (std::size_t m = 0; m < P; ++m) {
          int& e = local[static_cast<std::size_t>(v[m])];
          if (e < 0) {
            e = static_cast<int>(batch.size());
            batch.push_back(v[m]);
            slots.emplace_back();
          }
          slots[static_cast<std::size_t>(e)].push_back(3 * static_cast<int>(m) * kBatchSize + (i - lo));
        }
      }
      for (std::size_t e = 0; e < batch.size(); ++e) {
        local[static_cast<std::size_t>(batch[e])] = -1;
        plan.particle.push_back(batch[e]);
        plan.slot.insert(plan.slot.end(), slots[e].begin(), slots[e].end());
        plan.start.push_back(static_cast<int>(plan.slot.size()));
      }
      plan.first.push_back(static_cast<int>(plan.particle.size()));
    }
    return plan;
  }
};

}  // namespace erythro::detail
