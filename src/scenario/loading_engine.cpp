#include "erythro/scenario/loading_engine.hpp"

#include <cmath>
#include <numeric>
#include <span>

#include "erythro/contact/contact_stiffness.hpp"
#include "erythro/core/interrupt.hpp"
#include "erythro/energy/build_energy_model.hpp"
#include "erythro/scenario/loading.hpp"

namespace erythro {
namespace {

std::span<const double> view(const Eigen::VectorXd& x) { return {x.data(), static_cast<std::size_t>(x.size())}; }

EnergyModel membrane_model(const Membrane& m, const ModelParameters& params, const std::vector<unsigned char>& held) {
  return held.empty() ? build_energy_model(m, params) : build_energy_model(m, params, without_frozen_interactions(m, held));
}

// options with force_scale_pN set to the characteristic force of the model's bending term
// (unless already set): the scale of the loading tolerances (loading.hpp).
MinimizerOptions with_bending_force_scale(const EnergyModel& model, MinimizerOptions o) {
  if (o.force_scale_pN <= 0)
    for (std::size_t t = 0; t < model.num_terms(); ++t)
      if (model.term(t).name() == "bending" && model.term(t).characteristic_force() > 0)
        o.force_scale_pN = model.term(t).characteristic_force();
  return o;
}

}  // namespace

LoadingEngine::LoadingEngine(const Membrane& membrane, const ModelParameters& params, const std::vector<unsigned char>& held)
    : membrane_(membrane),
      params_(params),
      model_(membrane_model(membrane, params, held)),
      held_offset_(model_.num_terms(), 0.0),
      kind_(loading_minimizer_default(membrane.dim)),
      options_(loading_minimizer_defaults(membrane.dim)) {
  if (!held.empty()) {
    const EnergyModel full = build_energy_model(membrane, params);
    std::vector<double> e_full(full.num_terms()), e_model(model_.num_terms());
    full.evaluate(view(membrane.positions), {}, e_full);
    model_.evaluate(view(membrane.positions), {}, e_model);
    for (std::size_t t = 0; t < e_model.size(); ++t) held_offset_[t] = e_full[t] - e_model[t];
    model_.set_fixed(held);
  }
  set_minimizer(kind_, options_);
}

double LoadingEngine::contact_stiffness(const ContactStiffnessSetting& s, double default_factor) const {
  if (s.stiffness > 0) return s.stiffness;
  return default_contact_stiffness(params_, membrane_, s.factor > 0 ? s.factor : default_factor);
}

std::vector<std::string> LoadingEngine::term_names() const {
  std::vector<std::string> out;
  for (std::size_t t = 0; t < model_.num_terms(); ++t) out.emplace_back(model_.term(t).name());
  return out;
}

std::vector<std::string> LoadingEngine::term_symbols() const {
  std::vector<std::string> out;
  for (std::size_t t = 0; t < model_.num_terms(); ++t) out.emplace_back(model_.term(t).symbol());
  return out;
}

double LoadingEngine::energy(const Eigen::VectorXd& x) const { return model_.evaluate(view(x), {}); }

std::vector<double> LoadingEngine::cell_term_energy(const MinimizerSummary& s) const {
  std::vector<double> e = s.term_energy;
  for (std::size_t t = 0; t < e.size() && t < held_offset_.size(); ++t) e[t] += held_offset_[t];
  return e;
}

double LoadingEngine::cell_energy(const MinimizerSummary& s) const {
  double total = 0;
  for (const double e : cell_term_energy(s)) total += e;
  return total;
}

double LoadingEngine::held_energy() const { return std::accumulate(held_offset_.begin(), held_offset_.end(), 0.0); }

void LoadingEngine::set_minimizer(MinimizerKind kind, const MinimizerOptions& options) {
  kind_ = kind;
  options_ = with_bending_force_scale(model_, options);
  if (!options_.newton_cache) options_.newton_cache = make_newton_cache();  // one factorisation for the sweep
  // Under a probe or beads no particle may move further per step than the loading's cap (a thin
  // probe could otherwise be passed through); from a free start Newton's trust region alone is
  // faster (docs/performance.md).
  if (!(options_.newton_max_displacement_um > 0)) options_.newton_max_displacement_um = options_.max_displacement_um;
}

MinimizerSummary LoadingEngine::minimize(Eigen::VectorXd& x, bool start_with_lbfgs) {
  MinimizerSummary s = minimize_loading(kind_, model_, x, options_, start_with_lbfgs);
  evaluations_ += s.evaluations;
  if (!s.converged()) all_converged_ = false;
  if (s.termination == Termination::Diverged) diverged_ = true;
  return s;
}

std::size_t LoadingEngine::run(const Sweep& sw, Eigen::VectorXd& x) {
  Eigen::VectorXd x_prev = x, start, trial;
  double prev_value = sw.start_value, prev_step = 0;
  if (diverged_) return 0;  // a diverged state is no start
  std::size_t k = 0;
  for (; k < sw.values.size(); ++k) {
    if (interrupt_requested()) return k;  // the remaining steps are not taken (core/interrupt.hpp)
    const double value = sw.values[k], step = value - prev_value;
    if (sw.place) sw.place(k);
    if (sw.admit) sw.admit(x);
    start = x;
    if (sw.predict) sw.predict(prev_value, value, start);
    if (sw.secant_predictor && k >= 2 && prev_step > 0) {
      trial = x + (x - x_prev) * (step / prev_step);
      if (sw.admit) sw.admit(trial);
      const double e_start = energy(start), e_trial = energy(trial);
      if (std::isfinite(e_trial) && e_trial < e_start) start = trial;
    }
    x_prev = x;
    x = start;
    const MinimizerSummary s = minimize(x);
    prev_step = step;
    prev_value = value;
    const bool go_on = !sw.measure || sw.measure(k, x, s);
    if (diverged_ || !go_on) return k + 1;
  }
  return k;
}

}  // namespace erythro
