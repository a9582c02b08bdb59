#pragma once
// The quasi-static loading engine: what adhesion, indentation and stretching (and any new
// quasi-static loading) share. A loading supplies only how to place its load at a step and what
// to measure there; the engine owns the model, the minimiser settings and the step loop.
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "erythro/config/model_parameters.hpp"
#include "erythro/energy/energy_model.hpp"
#include "erythro/mesh/membrane.hpp"
#include "erythro/minimize/minimizer.hpp"

namespace erythro {

// A contact or load term's stiffness as a loading's options give it: an explicit value, or a
// factor of the default rule (contact/contact_stiffness.hpp, thesis Eq. 4.2).
struct ContactStiffnessSetting {
  double stiffness = 0;  // pN/um; 0 = the default rule
  double factor = 0;     // factor of the default rule; 0 = the loading's default factor
};

class LoadingEngine {
 public:
  // The membrane model of `membrane` (its positions: the loading's start) with `params`.
  // held: size N (1 = held fixed, e.g. adhered), or empty for none.
  // Interactions whose particles are all held store a constant energy: the minimised model
  // leaves them out (round-off, speed; see without_frozen_interactions) and the engine keeps
  // each term's constant (evaluated at membrane.positions) to add back in cell_term_energy().
  // Held particles are fixed in the model.
  LoadingEngine(const Membrane& membrane, const ModelParameters& params, const std::vector<unsigned char>& held = {});

  // Adds a contact or load term (probe, substrate, beads), after the membrane terms; returns it.
  template <class Term>
  Term& add(std::unique_ptr<Term> term) {
    Term& ref = *term;
    model_.add(std::move(term));
    return ref;
  }

  // The stiffness a setting asks for on this membrane: setting.stiffness when > 0, else
  // default_contact_stiffness(params, membrane, setting.factor or default_factor), pN/um.
  double contact_stiffness(const ContactStiffnessSetting& setting, double default_factor) const;

  EnergyModel& model() { return model_; }
  const EnergyModel& model() const { return model_; }
  // Each term's name() and symbol(), in model order (membrane terms, then those added).
  std::vector<std::string> term_names() const;
  std::vector<std::string> term_symbols() const;

  // The model's energy at x (size dim*N, um), pN*um; interactions among held particles left out.
  double energy(const Eigen::VectorXd& x) const;
  // Per-term energies of the whole cell (pN*um, per term_names()): a summary's term_energy with
  // the constant energy of the interactions among held particles added back.
  std::vector<double> cell_term_energy(const MinimizerSummary& summary) const;
  // Their sum, in term order (as EnergyModel::evaluate sums the full model's terms), pN*um.
  double cell_energy(const MinimizerSummary& summary) const;
  // The sum of the held interactions' constants, pN*um (0 without held particles).
  double held_energy() const;

  // The minimiser of every minimisation (default: loading_minimizer_default / _defaults). Its
  // force tolerance is relative to the bending term's characteristic force (k_b / l) unless the
  // options set force_scale_pN; one Newton cache serves every minimisation of the engine unless
  // the options bring their own.
  void set_minimizer(MinimizerKind kind, const MinimizerOptions& options);
  MinimizerKind minimizer() const { return kind_; }
  const MinimizerOptions& minimizer_options() const { return options_; }

  // Minimises from x (updated) with minimize_loading (loading.hpp) and accounts for the result.
  MinimizerSummary minimize(Eigen::VectorXd& x, bool start_with_lbfgs = false);

  // Accounting over every minimize() call.
  long evaluations() const { return evaluations_; }
  bool all_converged() const { return all_converged_; }
  bool diverged() const { return diverged_; }

  // A quasi-static load sweep: the load parameter (a depth, a bead separation, ...) takes
  // values[k] at step k, from start_value at the starting state. At each step the engine
  //   1. calls place(k) to put the load there,
  //   2. calls admit(x) on the previous step's state (optional: e.g. move particles out of the
  //      probe), which becomes the plain start,
  //   3. calls predict(from, to, start) on a copy (optional: a loading's own warm start, e.g.
  //      patches moved with their beads, kept by the loading only when lower in energy),
  //   4. with secant_predictor from step 2 on, tries x + (x - x_prev) * step / previous step
  //      (admitted too) and keeps it when its energy is lower than the start's,
  //   5. minimises (minimize() above), then calls measure(k, x, summary).
  // It stops after a step that diverged, or when measure returns false (e.g. a slip), and runs
  // no step when an earlier minimisation of the engine diverged.
  struct Sweep {
    std::vector<double> values;
    double start_value = 0;
    bool secant_predictor = true;
    std::function<void(std::size_t k)> place;
    std::function<void(Eigen::VectorXd& x)> admit;
    std::function<void(double from, double to, Eigen::VectorXd& start)> predict;
    std::function<bool(std::size_t k, const Eigen::VectorXd& x, const MinimizerSummary& summary)> measure;
  };
  // Runs the sweep from x (updated to the last step's state). Returns the steps completed.
  std::size_t run(const Sweep& sweep, Eigen::VectorXd& x);

 private:
  Membrane membrane_;
  ModelParameters params_;
  EnergyModel model_;
  std::vector<double> held_offset_;  // per membrane term, pN*um
  MinimizerKind kind_;
  MinimizerOptions options_;
  long evaluations_ = 0;
  bool all_converged_ = true;
  bool diverged_ = false;
};

}  // namespace erythro
