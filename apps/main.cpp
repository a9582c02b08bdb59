// erythro: coarse-grained particle simulation of red-blood-cell membrane mechanics. Everything
// but the allocator policy lives in the library (run_cli).
#include <malloc.h>

#include "run_cli.hpp"

int main(int argc, char** argv) {
  // A run allocates and frees buffers of 0.1-20 MB (meshes, figures, reports, sparse factors);
  // glibc's defaults give each one fresh mmap'd pages, whose page faults were ~15% of a rest run
  // at N = 1922 (docs/performance.md, issue 17's fourth part). Keeping freed memory in the heap
  // reuses those pages. A policy of the process, so it is set here and not in the library.
  mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);  // glibc's upper limit on 64-bit
  mallopt(M_TRIM_THRESHOLD, 512 * 1024 * 1024);
  mallopt(M_TOP_PAD, 64 * 1024 * 1024);
  return erythro::cli::run_cli(argc, argv);
}
