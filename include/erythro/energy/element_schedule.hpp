#pragma once
// Deterministic parallel sums over an energy term's elements.
//
// A term that loops over elements (edges, triangles, hinges), each scattering its gradient into
// the particles it touches, builds one ElementSchedule from the elements' particle lists. Small
// meshes (fewer than kMinParallelElements elements) keep the natural order, serial: the same
// loop, the same sums as without a schedule. Larger ones are cut into chunks of kBlock
// consecutive elements, and the chunks coloured in order (greedily, then again for colours of
// like sizes) so that no two chunks of a colour share a particle: the threads share a colour's
// chunks (each chunk in element order), a colour ends before the next begins, so every
// particle's gradient receives its contributions in one fixed order, and the energy is the sum
// of the chunk sums in chunk order. The result depends on the mesh, never on the number of
// threads. Sizes measured in docs/performance.md (issue 17).
#include <algorithm>
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "erythro/core/parallel.hpp"

namespace erythro::detail {

class ElementSchedule {
 public:
  static constexpr int kMinParallelElements = 12000;
  static constexpr int kBlock = 512;

  ElementSchedule() = default;

  // vertices_of(i) returns element i's particles as std::array<int, K> (entries < 0 unused).
  template <std::size_t K, class VerticesOf>
  static ElementSchedule build(int num_elements, int num_particles, VerticesOf&& vertices_of) {
    ElementSchedule s;
    s.n_ = num_elements;
    if (num_elements < kMinParallelElements) return s;
    // Chunks of kBlock consecutive elements, coloured in order. A chunk may not take a colour of an
    // earlier chunk that shares one of its particles; among the colours below `balance` that are
    // left it takes the one with the fewest chunks so far, and if none is left, the lowest free
    // colour (which then counts as below `balance`). With balance 0 that is greedy colouring.
    // Returns the colours used, 0 past 64.
    const int chunks = (num_elements + kBlock - 1) / kBlock;
    std::vector<std::uint64_t> used(static_cast<std::size_t>(num_particles), 0);
    std::vector<int> colour(static_cast<std::size_t>(chunks));
    auto colour_in_order = [&](int balance) {
      std::fill(used.begin(), used.end(), 0);
      std::array<int, 64> size{};
      int colours = 0;
      for (int c = 0; c < chunks; ++c) {
        const int lo = c * kBlock, hi = std::min(num_elements, lo + kBlock);
        std::uint64_t taken = 0;
        for (int i = lo; i < hi; ++i)
          for (int p : vertices_of(i))
            if (p >= 0) taken |= used[static_cast<std::size_t>(p)];
        int k = -1;
        for (int q = 0; q < balance; ++q)
          if (!(taken >> q & 1u) && (k < 0 || size[static_cast<std::size_t>(q)] < size[static_cast<std::size_t>(k)])) k = q;
        if (k < 0) {
          if (~taken == 0) return 0;
          k = __builtin_ctzll(~taken);
          if (balance > 0) balance = std::max(balance, k + 1);
        }
        for (int i = lo; i < hi; ++i)
          for (int p : vertices_of(i))
            if (p >= 0) used[static_cast<std::size_t>(p)] |= std::uint64_t{1} << k;
        colour[static_cast<std::size_t>(c)] = k;
        ++size[static_cast<std::size_t>(k)];
        colours = std::max(colours, k + 1);
      }
      return colours;
    };
    // Greedy colouring gives its first colours many chunks and its last ones few (7682 vertices,
    // hinges: 10 10 10 6 3 4 2; triangles 8 5 5 4 4 2 1 1), and a colour of one chunk runs on one
    // thread. So the chunks are coloured again with as many colours, balanced (hinges 6 6 6 5 6 6 5
    // 5; triangles 4 4 4 3 3 4 3 4 1): a colouring, so the same guarantees, fixed by the mesh.
    int colours = colour_in_order(0);
    if (colours > 0) colours = colour_in_order(colours);
    if (colours == 0) return ElementSchedule{num_elements};  // over 64 colours: stay serial
    for (int k = 0; k < colours; ++k) {
      s.colour_chunk_.push_back(static_cast<int>(s.chunk_.size()));
      for (int c = 0; c < chunks; ++c)
        if (colour[static_cast<std::size_t>(c)] == k) s.chunk_.push_back(c);
    }
    s.colour_chunk_.push_back(static_cast<int>(s.chunk_.size()));
    s.partial_.assign(static_cast<std::size_t>(chunks), 0.0);
    s.partial2_.assign(static_cast<std::size_t>(chunks), std::array<double, 2>{});
    return s;
  }

  int colours() const { return colour_chunk_.empty() ? 0 : static_cast<int>(colour_chunk_.size()) - 1; }
  bool parallel() const { return !chunk_.empty(); }
  // The chunks of colour c (0 <= c < colours()), in order; chunk j holds the elements
  // [j kBlock, min(n, (j + 1) kBlock)).
  std::span<const int> colour_chunks(int c) const {
    const int lo = colour_chunk_[static_cast<std::size_t>(c)], hi = colour_chunk_[static_cast<std::size_t>(c) + 1];
    return std::span<const int>(chunk_).subspan(static_cast<std::size_t>(lo), static_cast<std::size_t>(hi - lo));
  }

  // The sum of f(begin, end) over ranges of elements that cover each element once: f sums its
  // range's energies (double) in index order and may add into per-particle arrays at those
  // elements' particles. Serial schedules make one call f(0, n); parallel ones one per chunk,
  // the chunks of a colour side by side. Not reentrant: one sum per schedule at a time (the chunk
  // sums are scratch). Allocates nothing.
  template <class F>
  double sum(F&& f) const {
    if (chunk_.empty()) return f(0, n_);
    return sum_coloured(f, partial_)[0];
  }

  // The same for an f that only reads (adds into no per-particle array): the chunks need no
  // colours, so every chunk runs in one parallel loop (one barrier instead of one per colour);
  // the result is the same sum as sum()'s, bit for bit.
  template <class F>
  double sum_read_only(F&& f) const {
    if (chunk_.empty()) return f(0, n_);
    return sum_read_only_parallel(f);
  }

  // The same for two sums at once (a fused pass: one energy per term): f returns
  // std::array<double, 2>, each entry summed as sum() sums its one.
  template <class F>
  std::array<double, 2> sum2(F&& f) const {
    if (chunk_.empty()) return f(0, n_);
    return sum_coloured(f, partial2_);
  }

 private:
  // The coloured, threaded sum, out of line: the serial path above then holds no team.
  // partial: one entry per chunk (double or std::array<double, K>).
  template <class F, class R>
  [[gnu::noinline]] std::array<double, sizeof(R) / sizeof(double)> sum_coloured(F& f, std::vector<R>& partial) const {
    const int threads = num_threads();
    const int ncol = colours();
    // One team per sum; between colours its threads meet at a spinning barrier.
    SpinBarrier barrier;
    auto body = [&](int me, int team) {
      for (int k = 0; k < ncol; ++k) {
        // The colour's chunks in contiguous shares; the order in which the threads take them
        // changes no result: they share no particle.
        const int lo = colour_chunk_[static_cast<std::size_t>(k)], hi = colour_chunk_[static_cast<std::size_t>(k) + 1];
        for (int j = share_begin(lo, hi, me, team); j < share_begin(lo, hi, me + 1, team); ++j) {
          const int c = chunk_[static_cast<std::size_t>(j)];
          partial[static_cast<std::size_t>(c)] = f(c * kBlock, std::min(n_, (c + 1) * kBlock));
        }
        if (k + 1 < ncol) barrier.arrive_and_wait(team);
      }
    };
    run_team(threads, body);
    constexpr std::size_t kSums = sizeof(R) / sizeof(double);
    std::array<double, kSums> e{};
    for (const R& p : partial) {
      if constexpr (kSums == 1) {
        e[0] += p;
      } else {
        for (std::size_t q = 0; q < kSums; ++q) e[q] += p[q];
      }
    }
    return e;
  }

  template <class F>
  [[gnu::noinline]] double sum_read_only_parallel(F& f) const {
    const int threads = num_threads();
    const int chunks = static_cast<int>(partial_.size());
    auto body = [&](int me, int team) {
      for (int c = share_begin(0, chunks, me, team); c < share_begin(0, chunks, me + 1, team); ++c)
        partial_[static_cast<std::size_t>(c)] = f(c * kBlock, std::min(n_, (c + 1) * kBlock));
    };
    run_team(threads, body);
    double e = 0.0;
    for (double p : partial_) e += p;
    return e;
  }

  // Where thread `me` of `team` starts its contiguous share of [lo, hi) (OpenMP's static schedule).
  static int share_begin(int lo, int hi, int me, int team) { return lo + me * (hi - lo) / team; }

  explicit ElementSchedule(int n) : n_(n) {}
  int n_ = 0;
  std::vector<int> chunk_;         // chunks by colour, then index
  std::vector<int> colour_chunk_;  // each colour's first entry in chunk_, then chunk_.size()
  mutable std::vector<double> partial_;  // the chunks' sums, by chunk (scratch)
  mutable std::vector<std::array<double, 2>> partial2_;  // the same for sum2
};

}  // namespace erythro::detail
