#pragma once
// Threads of one run's energy evaluation. erythro's large-mesh energy terms split their elements
// into colour classes (no two elements of a class share a particle) and evaluate each class in
// parallel with OpenMP; every particle then receives its contributions in the same order, and
// energies are summed over fixed blocks in a fixed order, so results are identical for any thread
// count (tests/core/parallel_test.cpp). Without OpenMP (e.g. a clang build without libomp) every
// evaluation is serial and these report 1.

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

}  // namespace erythro
