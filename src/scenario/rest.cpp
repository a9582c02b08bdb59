#include "erythro/scenario/rest.hpp"

#include <chrono>
#include <cmath>
#include <random>

#include <fmt/format.h>

#include "erythro/core/error.hpp"
#include "erythro/core/limits.hpp"
#include "erythro/energy/build_energy_model.hpp"
#include "erythro/mesh/generators.hpp"
#include "erythro/mesh/prolongate.hpp"
#include "erythro/minimize/multilevel.hpp"

namespace erythro {
namespace {

// Radial noise of amplitude `amp` (um) about the centroid, from a seeded generator.
void perturb_radially(Membrane& m, double amp, std::mt19937_64& rng) {
  if (amp <= 0) return;
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int n = m.num_particles(), d = m.dim;
  Eigen::VectorXd c = Eigen::VectorXd::Zero(d);
  for (int i = 0; i < n; ++i) c += m.positions.segment(d * i, d) / n;
  for (int i = 0; i < n; ++i) {
    Eigen::VectorXd p = m.positions.segment(d * i, d) - c;
    const double r = p.norm();
    if (r > 0) m.positions.segment(d * i, d) += (amp * u(rng) / r) * p;
  }
}

// A uniformly shrunk sphere/circle: the gyration tensor is isotropic to within 1%.
bool is_isotropic(const Membrane& m) {
  const int n = m.num_particles(), d = m.dim;
  Eigen::VectorXd c = Eigen::VectorXd::Zero(d);
  for (int i = 0; i < n; ++i) c += m.positions.segment(d * i, d) / n;
  Eigen::MatrixXd g = Eigen::MatrixXd::Zero(d, d);
  for (int i = 0; i < n; ++i) {
    const Eigen::VectorXd p = m.positions.segment(d * i, d) - c;
    g += p * p.transpose() / n;
  }
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(g);
  const double lo = es.eigenvalues().minCoeff(), hi = es.eigenvalues().maxCoeff();
  return hi > 0 && (hi - lo) / hi < 0.01;
}

}  // namespace

MinimizerKind default_rest_minimizer(const ModelParameters& params) {
  if (params.dim == 2) return MinimizerKind::Newton;
  return params.morphology.spicules.active() ? MinimizerKind::LbfgsNewton : MinimizerKind::Lbfgs;
}

int effective_coarse_start_min_n(const RestOptions& options) {
  if (options.coarse_start_min_n) return *options.coarse_start_min_n;
  // Measured (docs/performance.md): echinocyte III at N = 7682 from the sphere directly rests at
  // 6.094e-13 J with 43 spicules, through the 1922 level at 6.118e-13 J with 47.
  return options.params.morphology.spicules.active() ? 0 : kDefaultCoarseStartMinN;
}

int effective_multilevel_min_n(const RestOptions& options) {
  const bool applies = !options.start_shape && options.params.dim == 3 && options.minimizer == MinimizerKind::Lbfgs &&
                       effective_coarse_start_min_n(options) > 0;
  return applies ? options.multilevel_min_n : 0;
}

namespace {

// Every option run_rest reads, checked before any computation (InputError naming the field).
void validate_rest_options(const RestOptions& options) {
  options.params.validate(!options.start_shape);
  if (options.start_shape && options.start_shape->dim != options.params.dim)
    throw InputError("start shape", fmt::format("{}D ({})", options.start_shape->dim, options.start_shape_source),
                     fmt::format("a {}D shape, as the model", options.params.dim));
  options.minimizer_options.validate();
  if (options.refine < 0 || options.refine > 4)
    throw InputError("refine", std::to_string(options.refine), "an integer from 0 to 4 (each refinement ~4x the particles in 3D, 2x in 2D)");
  const int coarse_min_n = effective_coarse_start_min_n(options);
  if (coarse_min_n < 0 || coarse_min_n > limits::kMaxParticles)
    throw InputError("coarse start", std::to_string(coarse_min_n),
                     "0 (off) or the smallest particle count of a coarse level, up to " + std::to_string(limits::kMaxParticles));
  if (options.multilevel_min_n < 0 || options.multilevel_min_n > limits::kMaxParticles)
    throw InputError("multilevel", std::to_string(options.multilevel_min_n),
                     "0 (off) or the smallest particle count of a level solved by multilevel cycles, up to " +
                         std::to_string(limits::kMaxParticles));
  options.multilevel.validate();
  if (!(options.perturbation_um >= 0) || !std::isfinite(options.perturbation_um))
    throw InputError("perturbation", std::to_string(options.perturbation_um) + " um", "a length >= 0");
  const ModelParameters& p = options.params;
  if (options.start_params) {
    const ModelParameters& q = *options.start_params;
    q.validate(!options.start_shape);
    const std::string field = "start preset" + (options.start_preset.empty() ? std::string() : " " + options.start_preset);
    if (q.dim != p.dim) throw InputError(field, std::to_string(q.dim) + "D", std::to_string(p.dim) + "D, like the run");
    if (q.radius_um != p.radius_um)
      throw InputError(field, std::to_string(q.radius_um) + " um radius", "the run's radius, " + std::to_string(p.radius_um) + " um (the same reference sphere)");
    if (q.reduction != p.reduction)
      throw InputError(field, "reduction " + std::to_string(q.reduction), "the run's reduction, " + std::to_string(p.reduction));
  }
}

}  // namespace

RestResult run_rest(const RestOptions& options) {
  validate_rest_options(options);
  const auto t0 = std::chrono::steady_clock::now();
  const ModelParameters& p = options.params;
  const int coarse_min_n = effective_coarse_start_min_n(options);
  RestResult res;
  // Coarse-to-fine start: the sphere of n particles reached through the coarser geodesic spheres.
  res.coarse_levels = {options.start_shape ? options.start_shape->num_particles() : p.n};
  if (!options.start_shape && p.dim == 3 && coarse_min_n > 0) res.coarse_levels = coarse_sphere_chain(p.n, coarse_min_n);
  // A coarse level the model cannot be built on (e.g. spicule tips tighter than its edges) is
  // skipped: the chain starts at the coarsest level that holds the model.
  while (res.coarse_levels.size() > 1) {
    ModelParameters sp = options.start_params ? *options.start_params : p;
    sp.n = res.coarse_levels.front();
    try {
      (void)build_energy_model(make_sphere_with_count(sp.n, p.radius_um), sp);
      break;
    } catch (const InputError&) {
      res.coarse_levels.erase(res.coarse_levels.begin());
    }
  }
  const int coarse = static_cast<int>(res.coarse_levels.size()) - 1;
  const int last_stage = coarse + options.refine + (options.start_params ? 1 : 0);
  std::mt19937_64 rng(options.seed);
  Membrane m;
  if (options.start_shape) {
    m = *options.start_shape;
  } else {
    m = p.dim == 2 ? make_ring(p.n, p.radius_um) : make_sphere_with_count(res.coarse_levels.front(), p.radius_um);
    perturb_radially(m, options.perturbation_um, rng);
  }

  long offset = 0;  // cumulative iterations
  res.converged = true;
  const int multilevel_min_n = effective_multilevel_min_n(options);
  std::vector<MultilevelLevel> levels;     // the coarser levels of the current one, next coarser first
  std::optional<EnergyModel> level_model;  // the last stage's model, while it is a coarse level
  for (int stage = 0; stage <= last_stage; ++stage) {
    if (stage > 0 && stage <= coarse) {
      // The next level's own sphere (not a refinement of the coarse one: the same mesh and
      // reference as a direct start), its particles placed on the coarse level's shape.
      Membrane fine = make_sphere_with_count(res.coarse_levels[static_cast<std::size_t>(stage)], p.radius_um);
      Prolongation transfer = make_prolongation(m, fine);
      fine.positions = transfer.apply(m.positions);
      if (level_model) levels.insert(levels.begin(), MultilevelLevel(std::move(*level_model), std::move(transfer), m.positions));
      level_model.reset();
      m = std::move(fine);
    } else if (stage > coarse && stage <= coarse + options.refine) {
      m = refine(m);
    }
    // Continuation: the start coefficients up to the last refinement, then the run's.
    ModelParameters sp = options.start_params && stage <= coarse + options.refine ? *options.start_params : p;
    sp.n = m.num_particles();  // the k/N switch follows the refined count
    EnergyModel built = build_energy_model(m, sp);
    const EnergyModel& model = built;
    // Multilevel: the coarse levels are kept (their models and shapes) while a level at or above
    // multilevel_min_n is to come.
    const bool multilevel = multilevel_min_n > 0 && stage <= coarse && res.coarse_levels.back() >= multilevel_min_n;
    if (res.term_names.empty()) {
      for (std::size_t i = 0; i < model.num_terms(); ++i) {
        res.term_names.emplace_back(model.term(i).name());
        res.term_symbols.emplace_back(model.term(i).symbol());
      }
    }
    MinimizerOptions mo = options.minimizer_options;
    std::vector<double> per_term(model.num_terms());
    auto user_callback = mo.callback;
    mo.callback_every = std::max<long>(1, options.record_every);
    long snapshot_next = options.snapshot_every;
    mo.callback = [&](const MinimizerProgress& pr) {
      EnergyRecord rec{stage, offset + pr.iteration, 0.0, per_term, pr.max_force};
      rec.total = model.evaluate(pr.x, {}, rec.terms);
      res.energy_history.push_back(std::move(rec));
      if (options.snapshot_every > 0 && pr.iteration >= snapshot_next && res.snapshots.size() < 400) {
        Snapshot s{stage, offset + pr.iteration, m.surface,
                   Eigen::Map<const Eigen::VectorXd>(pr.x.data(), static_cast<Eigen::Index>(pr.x.size()))};
        res.snapshots.push_back(std::move(s));
        snapshot_next += options.snapshot_every;
      }
      if (options.progress) options.progress({stage, m.num_particles(), pr.iteration, pr.energy, pr.max_force, pr.force_tolerance});
      return user_callback ? user_callback(pr) : true;
    };
    RestStage st;
    st.n = m.num_particles();
    if (res.snapshots.empty() || res.snapshots.back().stage != stage)
      res.snapshots.push_back(Snapshot{stage, offset, m.surface, m.positions});
    for (int attempt = 0;; ++attempt) {
      MinimizerSummary s = multilevel && m.num_particles() >= multilevel_min_n
                               ? minimize_multilevel(options.minimizer, model, m.positions, levels, mo, options.multilevel)
                               : minimize(options.minimizer, model, m.positions, mo);
      st.summary.iterations += s.iterations;
      st.summary.evaluations += s.evaluations;
      const long its = st.summary.iterations, evs = st.summary.evaluations;
      st.summary = s;
      st.summary.iterations = its;
      st.summary.evaluations = evs;
      offset += s.iterations;
      // Spicule regions break the sphere's symmetry themselves, and an echinocyte with evenly
      // spread spicules is isotropic without being the shrunk sphere: no check then.
      const bool saddle = s.converged() && p.reduction < 0.999 && !p.morphology.spicules.active() && is_isotropic(m);
      if (!saddle || attempt >= options.saddle_retries || options.saddle_retries == 0) {
        if (saddle) {
          st.summary.message = "stopped on the uniformly shrunk " + std::string(p.dim == 2 ? "circle" : "sphere") +
                               " (a saddle), not a resting shape";
          st.summary.termination = Termination::Stagnated;
        }
        break;
      }
      ++st.saddle_escapes;
      perturb_radially(m, std::max(options.perturbation_um, 0.01 * p.radius_um), rng);
    }
    res.saddle_escapes += st.saddle_escapes;
    res.iterations += st.summary.iterations;
    res.evaluations += st.summary.evaluations;
    const bool ok = st.summary.converged();
    if (res.converged && !ok) res.termination = to_string(st.summary.termination);
    res.converged = res.converged && ok;
    res.stages.push_back(std::move(st));
    // Stage-end snapshot and energy record.
    EnergyRecord rec{stage, offset, 0.0, per_term, res.stages.back().summary.max_force};
    rec.total = model.evaluate({m.positions.data(), static_cast<std::size_t>(m.positions.size())}, {}, rec.terms);
    res.energy_history.push_back(std::move(rec));
    res.snapshots.push_back(Snapshot{stage, offset, m.surface, m.positions});
    if (multilevel && stage < coarse) level_model.emplace(std::move(built));
    if (!ok && (res.stages.back().summary.termination == Termination::Diverged ||
                res.stages.back().summary.termination == Termination::Cancelled))
      break;  // refining a diverged shape makes no sense
  }
  if (res.converged) res.termination = "converged";
  res.membrane = std::move(m);
  res.metrics = measure_shape(res.membrane);
  res.evans_fung = compare_to_reference(res.metrics.section, evans_fung_1972());
  res.ponder = compare_to_reference(res.metrics.section, ponder_fit());
  const std::vector<double> radii = default_thickness_radii_um();
  res.thickness = thickness_profile(res.membrane, res.metrics, radii);
  res.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

}  // namespace erythro
