#include "erythro/core/parallel.hpp"

#include <atomic>
#include <chrono>
#include <exception>
#include <string>
#include <thread>
#include <vector>

#if defined(ERYTHRO_HAVE_OPENMP)
#include <omp.h>
#endif

#include "erythro/core/error.hpp"

namespace erythro {
namespace {
std::atomic<int> g_threads{0};  // 0: not set, use OpenMP's default
}  // namespace

bool threading_available() {
#if defined(ERYTHRO_HAVE_OPENMP)
  return true;
#else
  return false;
#endif
}

int num_threads() {
#if defined(ERYTHRO_HAVE_OPENMP)
  const int set = g_threads.load(std::memory_order_relaxed);
  return set > 0 ? set : omp_get_max_threads();
#else
  return 1;
#endif
}

void set_num_threads(int n) {
  if (n < 1 || n > 1024) throw InputError("threads", std::to_string(n), "an integer from 1 to 1024");
  g_threads.store(n, std::memory_order_relaxed);
}

namespace {

// The CPU's spin-wait hint.
inline void cpu_pause() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#endif
}

// How long a waiting thread spins before it yields (spin_until) or sleeps (an idle worker); no
// spinning once the workers and the caller outnumber the cores (set by TeamPool), where a spinning
// thread would take a core from one with work.
constexpr auto kSpinFor = std::chrono::microseconds(1000);
std::atomic<bool> g_oversubscribed{false};

std::chrono::microseconds spin_for() {
  return g_oversubscribed.load(std::memory_order_relaxed) ? std::chrono::microseconds(0) : kSpinFor;
}

// Spins (pause) until done() is true; after spin_for(), calls block() between the checks instead.
template <class Done, class Block>
void wait_until(Done&& done, Block&& block) {
  const auto limit = spin_for();
  const auto start = std::chrono::steady_clock::now();
  for (unsigned k = 1; !done(); ++k) {
    cpu_pause();
    if ((k & 63u) == 0 && std::chrono::steady_clock::now() - start > limit) {
      while (!done()) block();
      return;
    }
  }
}

// For waits on threads that are running (a team's last members, the master's pending count):
// spin, then yield.
template <class Done>
void spin_until(Done&& done) {
  wait_until(done, [] { std::this_thread::yield(); });
}

thread_local bool t_in_team = false;  // a worker, or the caller inside its own team's body

// The persistent workers of run_team. Every worker takes part in every team (ranks >= the team's
// size return at once), so no worker is still reading a task when the next one is written.
class TeamPool {
 public:
  static TeamPool& instance() {
    static TeamPool pool;
    return pool;
  }

  ~TeamPool() {
    stop_.store(true, std::memory_order_release);
    epoch_.fetch_add(1, std::memory_order_release);
    epoch_.notify_all();
    for (std::thread& t : workers_) t.join();
  }

  void run(int team, void (*fn)(void*, int, int), void* context) {
    if (team <= 1 || t_in_team || busy_.exchange(true, std::memory_order_acquire)) {
      fn(context, 0, 1);
      return;
    }
    while (static_cast<int>(workers_.size()) < team - 1) {
      const int rank = static_cast<int>(workers_.size()) + 1;
      workers_.emplace_back([this, rank, seen = epoch_.load(std::memory_order_acquire)] { work(rank, seen); });
      const unsigned cores = std::thread::hardware_concurrency();
      g_oversubscribed.store(cores > 0 && workers_.size() + 1 > cores, std::memory_order_relaxed);
    }
    fn_ = fn;
    context_ = context;
    team_ = team;
    pending_.store(static_cast<int>(workers_.size()), std::memory_order_relaxed);
    epoch_.fetch_add(1, std::memory_order_release);
    epoch_.notify_all();
    std::exception_ptr error;
    t_in_team = true;
    try {
      fn(context, 0, team);
    } catch (...) {
      error = std::current_exception();
    }
    t_in_team = false;
    spin_until([&] { return pending_.load(std::memory_order_acquire) == 0; });
    busy_.store(false, std::memory_order_release);
    if (error) std::rethrow_exception(error);
  }

 private:
  TeamPool() = default;

  void work(int rank, unsigned seen) noexcept {
    t_in_team = true;
    for (;;) {
      // The next team: spin, then sleep until run() notifies.
      wait_until([&] { return epoch_.load(std::memory_order_acquire) != seen; },
                 [&] { epoch_.wait(seen, std::memory_order_acquire); });
      seen = epoch_.load(std::memory_order_acquire);
      if (stop_.load(std::memory_order_acquire)) return;
      if (rank < team_) fn_(context_, rank, team_);
      pending_.fetch_sub(1, std::memory_order_acq_rel);
    }
  }

  std::vector<std::thread> workers_;
  std::atomic<bool> busy_{false}, stop_{false};
  alignas(64) std::atomic<unsigned> epoch_{0};
  alignas(64) std::atomic<int> pending_{0};
  void (*fn_)(void*, int, int) = nullptr;
  void* context_ = nullptr;
  int team_ = 1;
};

}  // namespace

void SpinBarrier::arrive_and_wait(int team) {
  if (team <= 1) return;
  const unsigned gen = generation_.load(std::memory_order_acquire);
  if (arrived_.fetch_add(1, std::memory_order_acq_rel) + 1 == team) {
    arrived_.store(0, std::memory_order_relaxed);
    generation_.fetch_add(1, std::memory_order_release);
    return;
  }
  spin_until([&] { return generation_.load(std::memory_order_acquire) != gen; });
}

namespace detail {
void run_team_erased(int team, void (*fn)(void*, int, int), void* context) { TeamPool::instance().run(team, fn, context); }
}  // namespace detail

SerialOpenMpRegions::SerialOpenMpRegions() {
#if defined(ERYTHRO_HAVE_OPENMP)
  saved_levels_ = omp_get_max_active_levels();
  omp_set_max_active_levels(0);
#endif
}

SerialOpenMpRegions::~SerialOpenMpRegions() {
#if defined(ERYTHRO_HAVE_OPENMP)
  omp_set_max_active_levels(saved_levels_);
#endif
}

}  // namespace erythro
