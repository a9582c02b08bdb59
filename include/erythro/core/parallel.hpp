#pragma once
// Threads of one run's energy evaluation. erythro's large-mesh energy terms split their elements
// into colour classes (no two elements of a class share a particle) and evaluate each class in
// parallel (run_team); every particle then receives its contributions in the same order, and
// energies are summed over fixed blocks in a fixed order, so results are identical for any thread
// count (tests/core/parallel_test.cpp). Without OpenMP (e.g. a clang build without libomp) every
// evaluation is serial and these report 1.

#include <atomic>

namespace erythro {

// True when erythro was built with OpenMP.
bool threading_available();

// The threads an energy evaluation may use: set_num_threads()'s value, else OMP_NUM_THREADS, else
// the machine's cores (1 without OpenMP).
int num_threads();

// Sets the threads of every later evaluation in this process (the CLI's --threads). Throws
// InputError (field "threads") unless 1 <= n <= 1024. Without OpenMP only 1 is meaningful; larger
// values are accepted and ignored.
void set_num_threads(int n);

// Runs body(rank, team) once on each of `team` threads (rank 0 is the caller, the others erythro's
// persistent workers) and returns when every call has returned: the team of one element sum
// (energy/element_schedule.hpp). The workers wait for the next team by spinning for ~1 ms, then
// sleep: an energy evaluation opens 2-3 teams, and an optimiser's step between two evaluations
// takes 0.05-1 ms. (Against OpenMP's teams, N = 7682 on 2 cores: 357 against 380 us with 2
// threads, 496 against 540 us with 1: docs/performance.md, issue 17's fourth part.) A call made
// from inside a body, or while another thread's team runs, runs body(0, 1) on the caller alone:
// the element sums give the same bits for any team size. An exception from the caller's share
// comes out once the whole team has finished; the workers' shares must not throw
// (std::terminate). With more threads than cores, waiting threads do not spin. Allocates nothing
// after the workers exist.
template <class F>
void run_team(int team, F& body);

// A barrier for the `team` threads of one run_team call, waiting by spinning (the CPU's pause
// hint, then yielding): for the short waits between the colours of one element sum.
// arrive_and_wait(team) returns once `team` threads have arrived; reusable at once.
class SpinBarrier {
 public:
  void arrive_and_wait(int team);

 private:
  alignas(64) std::atomic<int> arrived_{0};
  alignas(64) std::atomic<unsigned> generation_{0};
};

// While one lives, the OpenMP parallel regions the calling thread opens run on that thread alone
// (OpenMP's max-active-levels set to 0, restored on destruction). For libraries whose own regions
// cost more than they give: Debian 12's CHOLMOD (3.0.14) opens regions of a compiled-in 4 threads
// (CHOLMOD_OMP_NUM_THREADS) in its supernodal factorisation; on 2 cores the thread wake-ups were
// ~18% of a stretch run at N = 1922 and the run was 1.2x faster with them serial
// (docs/performance.md, issue 17's fourth part).
class SerialOpenMpRegions {
 public:
  SerialOpenMpRegions();
  ~SerialOpenMpRegions();
  SerialOpenMpRegions(const SerialOpenMpRegions&) = delete;
  SerialOpenMpRegions& operator=(const SerialOpenMpRegions&) = delete;

 private:
  int saved_levels_ = 0;
};

namespace detail {
// run_team without the template: fn(context, rank, team).
void run_team_erased(int team, void (*fn)(void*, int, int), void* context);
}  // namespace detail

template <class F>
void run_team(int team, F& body) {
  detail::run_team_erased(team, [](void* c, int rank, int size) { (*static_cast<F*>(c))(rank, size); }, &body);
}

}  // namespace erythro
