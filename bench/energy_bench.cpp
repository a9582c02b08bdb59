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

// Sphere -> discocyte at N = 1922 (T4.1-3D coefficients, which are per-interaction values for
// N = 1922), directly and via 482 -> 1922 refinement.
void BM_SphereToDiscocyte(benchmark::State& state) {
  const auto kind = static_cast<MinimizerKind>(state.range(0));
  const bool via_refinement = state.range(1) != 0;
  RestOptions o;
  o.preset = "T4.1-3D";
  o.params = find_preset("T4.1-3D").params;
  o.minimizer = kind;
  o.snapshot_every = 0;
  if (via_refinement) {
    o.params.n = 482;
    o.refine = 1;
  }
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
  state.SetLabel(to_string(kind) + (via_refinement ? " 482->1922" : " 1922"));
}
BENCHMARK(BM_SphereToDiscocyte)
    ->Args({static_cast<int>(MinimizerKind::Fire), 0})
    ->Args({static_cast<int>(MinimizerKind::Lbfgs), 0})
    ->Args({static_cast<int>(MinimizerKind::Fire), 1})
    ->Args({static_cast<int>(MinimizerKind::Lbfgs), 1})
    ->Args({static_cast<int>(MinimizerKind::Damped), 0})
    ->Unit(benchmark::kSecond)
    ->Iterations(1);

}  // namespace
