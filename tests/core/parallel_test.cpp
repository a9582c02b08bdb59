#include "erythro/core/parallel.hpp"

#include <array>
#include <atomic>
#include <stdexcept>
#include <vector>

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

TEST(Parallel, RunTeamCallsEveryRankOnceWithTheTeamSize) {
  for (int team : {1, 2, 3, 5}) {
    std::array<std::atomic<int>, 8> calls{};
    std::atomic<int> wrong_size{0};
    auto body = [&](int rank, int size) {
      if (size != team) ++wrong_size;
      if (rank >= 0 && rank < 8) ++calls[static_cast<std::size_t>(rank)];
    };
    for (int round = 0; round < 50; ++round) run_team(team, body);
    EXPECT_EQ(wrong_size.load(), 0) << "team " << team;
    for (int r = 0; r < 8; ++r) EXPECT_EQ(calls[static_cast<std::size_t>(r)].load(), r < team ? 50 : 0) << "team " << team << ", rank " << r;
  }
}

TEST(Parallel, ATeamOpenedInsideATeamRunsOnItsCallerAlone) {
  std::atomic<int> inner_calls{0}, inner_not_alone{0};
  auto inner = [&](int rank, int size) {
    ++inner_calls;
    if (rank != 0 || size != 1) ++inner_not_alone;
  };
  auto outer = [&](int, int) { run_team(3, inner); };
  run_team(2, outer);
  EXPECT_EQ(inner_calls.load(), 2);  // once per member of the outer team
  EXPECT_EQ(inner_not_alone.load(), 0);
}

TEST(Parallel, SpinBarrierLetsNoThreadIntoTheNextPhaseEarly) {
  constexpr int kTeam = 4, kPhases = 200;
  std::vector<std::atomic<int>> arrived(kPhases);
  std::atomic<int> early{0};
  SpinBarrier barrier;
  auto body = [&](int, int size) {
    for (int p = 0; p < kPhases; ++p) {
      ++arrived[static_cast<std::size_t>(p)];
      barrier.arrive_and_wait(size);
      if (arrived[static_cast<std::size_t>(p)].load() != size) ++early;
    }
  };
  run_team(kTeam, body);
  EXPECT_EQ(early.load(), 0);
  for (int p = 0; p < kPhases; ++p) EXPECT_EQ(arrived[static_cast<std::size_t>(p)].load(), kTeam);
}

TEST(Parallel, AnErrorInTheCallersShareComesOutAfterTheTeamHasFinished) {
  std::atomic<int> finished{0};
  auto body = [&](int rank, int) {
    if (rank == 0) throw std::runtime_error("rank 0 failed");
    ++finished;
  };
  EXPECT_THROW(run_team(3, body), std::runtime_error);
  EXPECT_EQ(finished.load(), 2);  // the workers' shares ran to the end before run_team returned
  // The pool is usable again.
  std::atomic<int> calls{0};
  auto again = [&](int, int) { ++calls; };
  run_team(3, again);
  EXPECT_EQ(calls.load(), 3);
}

}  // namespace
}  // namespace erythro
