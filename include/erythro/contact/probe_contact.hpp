#pragma once
#include <memory>
#include <span>

#include <Eigen/Core>

#include "erythro/contact/probe.hpp"
#include "erythro/energy/energy_term.hpp"

namespace erythro {

// Probe-membrane contact, thesis Eq. 4.2: E_con = sum over penetrating particles of
// k_con/2 d_i^2, d_i the exact penetration of particle i into the rigid probe (Probe::penetration).
// k_con in pN/um (1 N/m = 1e6 pN/um). The probe is moved between minimisations with probe().
class ProbeContact final : public EnergyTerm {
 public:
  ProbeContact(int dim, int num_particles, const ProbeGeometry& geometry, double k_con_pN_per_um);
  std::string_view name() const override { return "probe_contact"; }
  std::string_view symbol() const override { return "E_con"; }
  double evaluate(std::span<const double> x, std::span<double> grad) const override;
  bool add_hessian(std::span<const double> x, BlockHessian& h) const override;
  // A penalty: stiff by design, it does not set the force scale (0).
  double characteristic_force() const override { return 0.0; }

  Probe& probe() { return probe_; }
  const Probe& probe() const { return probe_; }
  double stiffness() const { return k_; }

  // Penetration of every particle (um, 0 when outside), into out (size N).
  void penetrations(std::span<const double> x, std::span<double> out) const;
  // Force the probe applies to the membrane (pN, size dim): sum of k d_i n_i over penetrating
  // particles, n_i the probe's outward normal. Its vertical component is negative when pushing down.
  Eigen::VectorXd force_on_membrane(std::span<const double> x) const;

 private:
  int dim_, n_;
  Probe probe_;
  double k_;
};

}  // namespace erythro
