// Benchmark: the timed case, a 15-step optical-tweezer stretch (0, 0.5, ..., 7 um) of
// T6.1's biconcave discocyte (continued from T3.3's) at N = 1922 (482 -> 1922), 4.12 um beads,
// contact 1-2 um, default loading minimiser. The rest shape is prepared once outside the timed
// loop; each iteration is a whole run_stretch (rest with beads, then the stretch), and the
// counters split the two phases.
#include <benchmark/benchmark.h>

#include "erythro/config/presets.hpp"
#include "erythro/scenario/rest.hpp"
#include "erythro/scenario/stretch.hpp"

namespace {

using namespace erythro;

void BM_Stretch15Steps(benchmark::State& state) {
  static const RestResult rest = [] {
    RestOptions o;
    o.params = find_preset("T6.1").params;
    o.params.n = 482;
    o.start_params = find_preset("T3.3").params;
    o.start_params->n = 482;
    o.refine = 1;
    o.snapshot_every = 0;
    return run_rest(o);
  }();
  const ModelParameters params = find_preset("T6.1").params;
  StretchOptions o;
  o.keep_shapes = false;
  double rest_s = 0, stretch_s = 0, f7 = 0;
  long evaluations = 0;
  bool converged = true;
  for (auto _ : state) {
    const StretchResult r = run_stretch(rest.membrane, params, o);
    rest_s = r.rest_wall_s;
    stretch_s = r.stretch_wall_s;
    evaluations = r.evaluations;
    converged = converged && r.converged;
    f7 = r.steps.back().force_pN;
  }
  state.counters["rest_with_beads_s"] = rest_s;
  state.counters["stretch_15_steps_s"] = stretch_s;
  state.counters["evaluations"] = static_cast<double>(evaluations);
  state.counters["converged"] = converged ? 1 : 0;
  state.counters["F7_pN"] = f7;
  state.SetLabel("T6.1 (via T3.3) N=1922");
}
BENCHMARK(BM_Stretch15Steps)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
