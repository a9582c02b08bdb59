// Benchmarks: energy + gradient evaluation at the thesis's mesh sizes, and sphere -> discocyte
// convergence with each minimiser. Report ratios (e.g. damped / fire), not absolute promises.
#include <benchmark/benchmark.h>

#include "erythro/config/presets.hpp"
#include "erythro/energy/build_energy_model.hpp"
#include "erythro/mesh/generators.hpp"
#include "erythro/scenario/rest.hpp"

namespace {

using namespace erythro;

// A discocyte-like perturbed state so that every term is active.
Membrane squashed(int n) {
  Membrane m = make_sphere_with_count(n, 3.3);
  for (int i = 0; i < m.num_particles(); ++i) m.positions[3 * i + 2] *= 0.4 + 0.6 * (m.positions[3 * i] * m.positions[3 * i]) / (3.3 * 3.3);
  return m;
}

void BM_EnergyGradient(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const Membrane m = squashed(n);
  ModelParameters p = find_preset("T4.1-3D").params;
  p.n = n;
  const EnergyModel model = build_energy_model(m, p);
  Eigen::VectorXd g(m.positions.size());
  for (auto _ : state) {
    const double e = model.evaluate({m.positions.data(), static_cast<std::size_t>(m.positions.size())},
                                    {g.data(), static_cast<std::size_t>(g.size())});
    benchmark::DoNotOptimize(e);
    benchmark::ClobberMemory();
  }
  state.counters["particles"] = n;
  state.counters["ns_per_particle"] =
      benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_EnergyGradient)->Arg(482)->Arg(1922)->Arg(7682)->Unit(benchmark::kMicrosecond);

void BM_EnergyTerm(benchmark::State& state) {
  const Membrane m = squashed(1922);
  ModelParameters p = find_preset("T4.1-3D").params;
  const EnergyModel model = build_energy_model(m, p);
  const auto& term = model.term(static_cast<std::size_t>(state.range(0)));
  Eigen::VectorXd g(m.positions.size());
  for (auto _ : state) {
    g.setZero();
    benchmark::DoNotOptimize(term.evaluate({m.positions.data(), static_cast<std::size_t>(m.positions.size())},
                                           {g.data(), static_cast<std::size_t>(g.size())}));
  }
  state.SetLabel(std::string(term.name()));
}
BENCHMARK(BM_EnergyTerm)->DenseRange(0, 3)->Unit(benchmark::kMicrosecond);

// Sphere -> resting shape at N = 1922: directly, and via 482 -> 1922 refinement (the thesis's
// path). Preset 0 = T3.3 (the discocyte), 1 = T4.1-3D (reaches a triaxial disc).
void BM_SphereToDiscocyte(benchmark::State& state) {
  const auto kind = static_cast<MinimizerKind>(state.range(0));
  const bool via_refinement = state.range(1) != 0;
  const char* preset = state.range(2) == 0 ? "T3.3" : "T4.1-3D";
  RestOptions o;
  o.preset = preset;
  o.params = find_preset(preset).params;
  o.minimizer = kind;
  o.snapshot_every = 0;
  o.params.n = via_refinement ? 482 : 1922;
  o.refine = via_refinement ? 1 : 0;
  long iterations = 0, evaluations = 0;
  bool converged = true;
  for (auto _ : state) {
    const RestResult r = run_rest(o);
    iterations = r.iterations;
    evaluations = r.evaluations;
    converged = converged && r.converged;
  }
  state.counters["iterations"] = static_cast<double>(iterations);
  state.counters["evaluations"] = static_cast<double>(evaluations);
  state.counters["converged"] = converged ? 1 : 0;
  state.SetLabel(std::string(preset) + " " + to_string(kind) + (via_refinement ? " 482->1922" : " 1922"));
}
constexpr int kFire = static_cast<int>(MinimizerKind::Fire), kLbfgs = static_cast<int>(MinimizerKind::Lbfgs),
              kDamped = static_cast<int>(MinimizerKind::Damped);
BENCHMARK(BM_SphereToDiscocyte)
    ->Args({kLbfgs, 0, 0})->Args({kFire, 0, 0})->Args({kDamped, 0, 0})
    ->Args({kLbfgs, 1, 0})->Args({kFire, 1, 0})->Args({kDamped, 1, 0})
    ->Args({kLbfgs, 1, 1})->Args({kFire, 1, 1})
    ->Unit(benchmark::kSecond)
    ->Iterations(1);

}  // namespace
