// Benchmarks: energy + gradient evaluation at the thesis's mesh sizes, and sphere -> discocyte
// convergence with each minimiser. Report ratios (e.g. damped / fire), not absolute promises.
#include <algorithm>
#include <array>
#include <cmath>
#include <memory>

#include <random>

#include <LBFGSpp/BFGSMat.h>
#include <fmt/format.h>
#include <benchmark/benchmark.h>

#include "../src/minimize/cholmod_llt.hpp"
#include "../src/minimize/lbfgs_passes.hpp"
#include "../src/minimize/supernodal_solve.hpp"

#include "erythro/core/parallel.hpp"

#include "erythro/config/presets.hpp"
#include "erythro/energy/block_hessian.hpp"
#include "erythro/energy/build_energy_model.hpp"
#include "erythro/energy/surface_passes.hpp"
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

// T4.1-3D's model of the squashed sphere of n particles.
EnergyModel squashed_model(const Membrane& m) {
  ModelParameters p = find_preset("T4.1-3D").params;
  p.n = m.num_particles();
  return build_energy_model(m, p);
}

void per_particle_counters(benchmark::State& state, int n) {
  state.counters["particles"] = n;
  state.counters["ns_per_particle"] =
      benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// Arguments: N, then the evaluation threads (core/parallel.hpp; results identical for any).
void BM_EnergyGradient(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const int threads_before = num_threads();
  set_num_threads(static_cast<int>(state.range(1)));
  const Membrane m = squashed(n);
  const EnergyModel model = squashed_model(m);
  Eigen::VectorXd g(m.positions.size());
  for (auto _ : state) {
    const double e = model.evaluate({m.positions.data(), static_cast<std::size_t>(m.positions.size())},
                                    {g.data(), static_cast<std::size_t>(g.size())});
    benchmark::DoNotOptimize(e);
    benchmark::ClobberMemory();
  }
  per_particle_counters(state, n);
  set_num_threads(threads_before);
}
BENCHMARK(BM_EnergyGradient)
    ->ArgsProduct({{482, 1922, 7682, 30722}, {1, 2}})
    ->ArgNames({"n", "threads"})
    ->Unit(benchmark::kMicrosecond);

// Newton's exact sparse Hessian (every term's EnergyTerm::add_hessian into the block matrix) at
// the same states: compare with BM_EnergyGradient (the AD element kernels cost a few gradients).
void BM_HessianAssembly(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const Membrane m = squashed(n);
  const EnergyModel model = squashed_model(m);
  BlockHessian h(3, model.interaction_graph());
  for (auto _ : state) {
    benchmark::DoNotOptimize(model.assemble_hessian({m.positions.data(), static_cast<std::size_t>(m.positions.size())}, h));
    benchmark::ClobberMemory();
  }
  per_particle_counters(state, n);
}
BENCHMARK(BM_HessianAssembly)->Arg(482)->Arg(1922)->Arg(7682)->Unit(benchmark::kMicrosecond);

// One solve with Newton's preconditioner factor (the supernodal LL^T of the sparse Hessian plus a
// shift, as newton.cpp factorises it) at the same states: method 0 cholmod_solve (double, BLAS
// dtrsv + dgemv per supernode), 1 SupernodalSolve (the factor as float, four columns at a time,
// SSE2/AVX2 clones; what Newton's CG uses since issue 17's fifth part). Compare with
// BM_EnergyGradient: the truncated CG takes one solve and one gradient per iteration.
void BM_PreconditionerSolve(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const bool own = state.range(1) == 1;
  const Membrane m = squashed(n);
  const EnergyModel model = squashed_model(m);
  BlockHessian h(3, model.interaction_graph());
  model.assemble_hessian({m.positions.data(), static_cast<std::size_t>(m.positions.size())}, h);
  std::vector<Eigen::Triplet<double>> t;
  double diag_max = 0;
  for (int i = 0; i < h.num_particles(); ++i)
    for (int b = h.row_start()[static_cast<std::size_t>(i)]; b < h.row_start()[static_cast<std::size_t>(i) + 1]; ++b) {
      const int j = h.cols()[static_cast<std::size_t>(b)];
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
          const double v = h.values()[static_cast<std::size_t>(9 * b + 3 * r + c)];
          if (3 * i + r >= 3 * j + c) t.emplace_back(3 * i + r, 3 * j + c, v);
          if (3 * i + r == 3 * j + c) diag_max = std::max(diag_max, std::abs(v));
        }
    }
  Eigen::SparseMatrix<double> a(3 * n, 3 * n);
  a.setFromTriplets(t.begin(), t.end());
  detail::CholmodLlt f;
  f.setMode(Eigen::CholmodSupernodalLLt);
  f.cholmod().nmethods = 1;
  f.cholmod().method[0].ordering = CHOLMOD_NESDIS;
  f.cholmod().print = 0;
  f.analyzePattern(a);
  // The squashed (not resting) state's Hessian is indefinite: the first shift of 1e-3 x 10^k of
  // the largest diagonal entry that factorises (the solve's cost does not depend on the values).
  for (double shift = 1e-3 * diag_max; shift < 1e3 * diag_max; shift *= 10) {
    f.setShift(shift);
    f.factorize(a);
    if (f.info() == Eigen::Success) break;
  }
  detail::SupernodalSolve own_solve;
  if (f.info() != Eigen::Success || !own_solve.bind(*f.factor())) {
    state.SkipWithError("the shifted Hessian did not factorise");
    return;
  }
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(3 * n);
  Eigen::VectorXd x(3 * n);
  for (auto _ : state) {
    if (own) own_solve.solve(b, x);
    else x = f.solve(b);
    benchmark::DoNotOptimize(x.data());
    benchmark::ClobberMemory();
  }
  state.counters["factor_entries"] = static_cast<double>(f.factor()->xsize);
  per_particle_counters(state, n);
}
BENCHMARK(BM_PreconditionerSolve)
    ->ArgsProduct({{482, 1922, 7682}, {0, 1}})
    ->ArgNames({"n", "own"})
    ->Unit(benchmark::kMicrosecond);

// One L-BFGS direction, -H g by the two-loop recursion over a full history (m = 10 pairs of 3N
// entries) followed by g . drt, as each L-BFGS iteration computes it: method 0 LBFGS++'s
// BFGSMat::apply_Hv and Eigen's dot (what erythro used before issue 17's sixth part), 1
// erythro's LbfgsHistory (fused passes, SSE2/AVX2 clones; beyond 8192 entries, blocks of 2048 shared
// among the threads: OMP_NUM_THREADS or the machine's cores). Both give the same bits up to 8192
// entries. Compare with BM_EnergyGradient: an iteration takes one direction and (mostly) one
// evaluation.
void BM_LbfgsDirection(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const bool own = state.range(1) == 1;
  const Eigen::Index len = 3 * static_cast<Eigen::Index>(n);
  constexpr int kPairs = 10;
  std::mt19937_64 rng(11);
  std::normal_distribution<double> u(0.0, 1.0);
  auto random = [&] {
    Eigen::VectorXd v(len);
    for (Eigen::Index i = 0; i < len; ++i) v[i] = u(rng);
    return v;
  };
  const Eigen::VectorXd g = random();
  LBFGSpp::BFGSMat<double> lbfgspp;
  lbfgspp.reset(static_cast<int>(len), kPairs);
  detail::LbfgsPasses passes(len);
  detail::LbfgsHistory history(len, kPairs);
  Eigen::VectorXd x0 = random(), g0 = random();
  for (int k = 0; k < kPairs; ++k) {
    // Pairs with s . y > 0 (y = s + noise), as a line search satisfying Wolfe's conditions gives.
    const Eigen::VectorXd s = 1e-2 * random(), y = s + 1e-3 * random();
    const Eigen::VectorXd x1 = x0 + s, g1 = g0 + y;
    lbfgspp.add_correction(x1 - x0, g1 - g0);
    history.add(passes, x1.data(), x0.data(), g1.data(), g0.data());
    x0 = x1;
    g0 = g1;
  }
  Eigen::VectorXd drt(len);
  for (auto _ : state) {
    double dg;
    if (own) {
      dg = history.direction(passes, drt.data(), g.data());
    } else {
      lbfgspp.apply_Hv(g, -1.0, drt);
      dg = g.dot(drt);
    }
    benchmark::DoNotOptimize(dg);
    benchmark::ClobberMemory();
  }
  per_particle_counters(state, n);
}
BENCHMARK(BM_LbfgsDirection)
    ->ArgsProduct({{1922, 7682, 30722}, {0, 1}})
    ->ArgNames({"n", "own"})
    ->Unit(benchmark::kMicrosecond);

// Times term `index` of model at the membrane's positions (energy + gradient).
void time_term(benchmark::State& state, const Membrane& m, const EnergyModel& model, std::size_t index) {
  const auto& term = model.term(index);
  Eigen::VectorXd g(m.positions.size());
  for (auto _ : state) {
    g.setZero();
    benchmark::DoNotOptimize(term.evaluate({m.positions.data(), static_cast<std::size_t>(m.positions.size())},
                                           {g.data(), static_cast<std::size_t>(g.size())}));
  }
  state.SetLabel(std::string(term.name()));
}

void BM_EnergyTerm(benchmark::State& state) {
  const Membrane m = squashed(1922);
  const EnergyModel model = build_energy_model(m, find_preset("T4.1-3D").params);
  time_term(state, m, model, static_cast<std::size_t>(state.range(0)));
}
BENCHMARK(BM_EnergyTerm)->DenseRange(0, 3)->Unit(benchmark::kMicrosecond);

// The two fused passes of a 3D model (surface_passes.hpp) at N = 1922 (serial loops): 0 = the
// edge pass (stretch + bending), 1 = the triangle pass (local area + volume). Compare with the
// terms' own loops (BM_EnergyTerm: 0 + 2 and 1 + 3).
void BM_FusedPass(benchmark::State& state) {
  const Membrane m = squashed(1922);
  const EnergyModel model = build_energy_model(m, find_preset("T4.1-3D").params);
  const std::size_t a = state.range(0) == 0 ? 0 : 1, b = state.range(0) == 0 ? 2 : 3;
  Eigen::VectorXd g(m.positions.size());
  std::unique_ptr<FusedTerms> pass;
  if (state.range(0) == 0)
    pass = std::make_unique<SurfaceEdgePass>(dynamic_cast<const SurfaceStretch&>(model.term(a)),
                                             dynamic_cast<const SurfaceBending&>(model.term(b)));
  else
    pass = std::make_unique<SurfaceTrianglePass>(dynamic_cast<const SurfaceLocalArea&>(model.term(a)),
                                                 dynamic_cast<const SurfaceVolume&>(model.term(b)));
  std::array<double, 2> e{};
  for (auto _ : state) {
    g.setZero();
    pass->evaluate({m.positions.data(), static_cast<std::size_t>(m.positions.size())}, {g.data(), static_cast<std::size_t>(g.size())}, e);
    benchmark::DoNotOptimize(e);
  }
  state.SetLabel(state.range(0) == 0 ? "stretch+bending" : "local_area+volume");
}
BENCHMARK(BM_FusedPass)->DenseRange(0, 1)->Unit(benchmark::kMicrosecond);

// The morphology terms beside the others of their model: 3D with the area-difference term
// (term 4 = E_ADE; 0..3 as above), 2D App. C's ring (N = 80) with the leaflet term (term 3 = E_d;
// 0 = stretch, 1 = bending, 2 = area). Compare a term's time with the bending term's.
void BM_MorphologyTerm(benchmark::State& state) {
  const bool three_d = state.range(0) == 3;
  ModelParameters p = find_preset(three_d ? "T7.1-3D" : "T4.1-2D").params;
  Membrane m;
  if (three_d) {
    m = squashed(1922);
    p.morphology.area_difference = {0.1, 1.1};
  } else {
    p.n = 80;
    m = make_ring(80, 3.0);
    for (int i = 0; i < 80; ++i) m.positions[2 * i] *= 1 + 0.1 * std::cos(8 * 2 * M_PI * i / 80.0);
    p.morphology.leaflet = {8, 0.05, 100.0, 0.43, 1.2};
  }
  time_term(state, m, build_energy_model(m, p), static_cast<std::size_t>(state.range(1)));
}
BENCHMARK(BM_MorphologyTerm)->Args({3, 2})->Args({3, 4})->Args({2, 1})->Args({2, 3})->Unit(benchmark::kMicrosecond);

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
              kDamped = static_cast<int>(MinimizerKind::Damped), kNewton = static_cast<int>(MinimizerKind::Newton);
BENCHMARK(BM_SphereToDiscocyte)
    ->Args({kNewton, 0, 0})->Args({kLbfgs, 0, 0})->Args({kFire, 0, 0})->Args({kDamped, 0, 0})
    ->Args({kLbfgs, 1, 0})->Args({kFire, 1, 0})->Args({kDamped, 1, 0})
    ->Args({kLbfgs, 1, 1})->Args({kFire, 1, 1})
    ->Unit(benchmark::kSecond)
    ->Iterations(1);

// T3.3's rest from the sphere of N particles as `erythro rest` runs it (default L-BFGS, the
// coarse-to-fine start from 122), with multilevel cycles on the levels of >= 7682 particles (1,
// the default) or without (0). Counters: the finest level's own iterations and the minimisations'
// seconds (the stages' wall_s); the time exponent from 1922 to 30722 is the issue-17 goal.
void BM_RestFromSphere(benchmark::State& state) {
  RestOptions o;
  o.preset = "T3.3";
  o.params = find_preset("T3.3").params;
  o.params.n = static_cast<int>(state.range(0));
  o.multilevel_min_n = state.range(1) != 0 ? kDefaultMultilevelMinN : 0;
  o.snapshot_every = 0;
  double minimisation_s = 0;
  long finest = 0;
  bool converged = true;
  for (auto _ : state) {
    const RestResult r = run_rest(o);
    minimisation_s = 0;
    for (const RestStage& st : r.stages) minimisation_s += st.summary.wall_s;
    finest = r.stages.back().summary.iterations;
    converged = converged && r.converged;
  }
  state.counters["finest_iterations"] = static_cast<double>(finest);
  state.counters["minimisation_s"] = minimisation_s;
  state.counters["converged"] = converged ? 1 : 0;
  state.SetLabel(fmt::format("T3.3 N={} multilevel {}", o.params.n, state.range(1) != 0 ? "on" : "off"));
}
BENCHMARK(BM_RestFromSphere)
    ->ArgsProduct({{1922, 7682, 30722}, {0, 1}})
    ->ArgNames({"n", "multilevel"})
    ->Unit(benchmark::kSecond)
    ->Iterations(1);

}  // namespace
