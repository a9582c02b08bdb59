#include "erythro/core/parallel.hpp"

#include <atomic>
#include <string>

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

}  // namespace erythro
