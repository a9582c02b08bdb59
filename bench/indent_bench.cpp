// Benchmark: the timed case, a 20-depth quasi-static indentation (10..200 nm, 10 nm steps,
// plus the first-contact depth 0) of the adhered T4.1-3D cell at N = 1922 (482 -> 1922), 5 um
// sphere at the centre, default loading minimiser. Rest and adhesion are prepared once outside
// the timed loop. Counters: evaluations and the ratio of the sweep to one energy evaluation.
#include <chrono>

#include <benchmark/benchmark.h>

#include "erythro/config/presets.hpp"
#include "erythro/energy/build_energy_model.hpp"
#include "erythro/scenario/indent.hpp"
#include "erythro/scenario/rest.hpp"

namespace {

using namespace erythro;

struct Prepared {
  ModelParameters params;
  AdheredState cell;
};

const Prepared& prepared(int dim) {
  static const Prepared p3 = [] {
    Prepared p;
    p.params = find_preset("T4.1-3D").params;
    RestOptions o;
    o.params = p.params;
    o.params.n = 482;
    o.refine = 1;
    o.snapshot_every = 0;
    const RestResult r = run_rest(o);
    p.cell = adhere(r.membrane, p.params, AdhesionOptions{});
    return p;
  }();
  static const Prepared p2 = [] {
    Prepared p;
    p.params = find_preset("T4.1-2D").params;
    RestOptions o;
    o.params = p.params;
    o.snapshot_every = 0;
    const RestResult r = run_rest(o);
    AdhesionOptions a;
    a.mode = AdhesionMode::ContactLength;
    a.value = 8.5;
    a.minimizer = loading_minimizer_default(2);
    a.minimizer_options = loading_minimizer_defaults(2);
    p.cell = adhere(r.membrane, p.params, a);
    return p;
  }();
  return dim == 2 ? p2 : p3;
}

void BM_Indent20Depths(benchmark::State& state) {
  const int dim = static_cast<int>(state.range(0));
  const Prepared& p = prepared(dim);
  IndentOptions o;
  o.minimizer = loading_minimizer_default(dim);
  o.minimizer_options = loading_minimizer_defaults(dim);
  o.keep_shapes = false;
  long evaluations = 0;
  bool converged = true;
  double f200 = 0;
  for (auto _ : state) {
    const IndentResult r = run_indent(p.cell, p.params, o);
    evaluations = r.evaluations;
    converged = converged && r.converged;
    f200 = r.steps.back().resultant_pN;
  }
  // One evaluation of the loading model, for the ratio.
  const EnergyModel model = build_energy_model(p.cell.membrane, p.params);
  Eigen::VectorXd g(p.cell.membrane.positions.size());
  const auto t0 = std::chrono::steady_clock::now();
  const int reps = 200;
  for (int k = 0; k < reps; ++k)
    benchmark::DoNotOptimize(model.evaluate({p.cell.membrane.positions.data(), static_cast<std::size_t>(g.size())},
                                            {g.data(), static_cast<std::size_t>(g.size())}));
  const double eval_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / reps;
  state.counters["evaluations"] = static_cast<double>(evaluations);
  state.counters["converged"] = converged ? 1 : 0;
  state.counters["F200_nN"] = f200 / 1e3;
  state.counters["eval_us"] = eval_s * 1e6;
  state.SetLabel(dim == 2 ? "T4.1-2D N=400" : "T4.1-3D N=1922");
}
BENCHMARK(BM_Indent20Depths)->Arg(3)->Arg(2)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
