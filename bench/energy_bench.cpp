// Benchmarks of the energy + gradient evaluation (filled in with the energy terms).
#include <benchmark/benchmark.h>

#include "erythro/mesh/generators.hpp"

static void BM_MakeSphere1922(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(erythro::make_sphere_with_count(1922, 3.3));
}
BENCHMARK(BM_MakeSphere1922);
