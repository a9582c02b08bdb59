// Benchmark: the echinocyte stages of validate (thesis Ch. 7, T7.1-3D, Table 7.2's spicule
// regions) from the sphere at N = 1922, one whole rest per iteration, with L-BFGS alone and with
// lbfgs-newton (their default since issue 17's eighth part). Args: stage (1-3), minimiser kind.
// Counters: iterations, Newton's factorisations, the energy at the end (J), and
// whether it converged.
#include <string>

#include <benchmark/benchmark.h>

#include "erythro/config/case_file.hpp"
#include "erythro/config/presets.hpp"
#include "erythro/core/units.hpp"
#include "erythro/scenario/rest.hpp"

namespace {

using namespace erythro;

void BM_EchinocyteStage(benchmark::State& state) {
  const std::string stage = "echinocyte-" + std::string(static_cast<std::size_t>(state.range(0)), 'I');
  const auto kind = static_cast<MinimizerKind>(state.range(1));
  MorphologySettings m;
  m.stage = stage;
  RestOptions o;
  o.preset = "T7.1-3D";
  o.params = apply_morphology(find_preset("T7.1-3D").params, m);
  o.minimizer = kind;
  o.snapshot_every = 0;
  long iterations = 0, factorisations = 0;
  double energy_J = 0;
  bool converged = true;
  for (auto _ : state) {
    const RestResult r = run_rest(o);
    iterations = r.iterations;
    factorisations = 0;
    for (const RestStage& st : r.stages) factorisations += st.summary.factorisations;
    energy_J = units::to_joule(r.stages.back().summary.energy);
    converged = converged && r.converged;
  }
  state.counters["iterations"] = static_cast<double>(iterations);
  state.counters["factorisations"] = static_cast<double>(factorisations);
  state.counters["energy_J"] = energy_J;
  state.counters["converged"] = converged ? 1 : 0;
  state.SetLabel(stage + " " + to_string(kind) + " N " + std::to_string(o.params.n));
}
constexpr int kLbfgs = static_cast<int>(MinimizerKind::Lbfgs), kLbfgsNewton = static_cast<int>(MinimizerKind::LbfgsNewton);
BENCHMARK(BM_EchinocyteStage)
    ->Args({1, kLbfgs})->Args({1, kLbfgsNewton})
    ->Args({2, kLbfgs})->Args({2, kLbfgsNewton})
    ->Args({3, kLbfgs})->Args({3, kLbfgsNewton})
    ->Unit(benchmark::kSecond)
    ->Iterations(1);

}  // namespace
