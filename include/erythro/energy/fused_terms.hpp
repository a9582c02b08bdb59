#pragma once
// Several terms of an EnergyModel evaluated in one pass over elements they share (issue 17's
// fused kernels): e.g. the stretch springs and the bending hinges both live on the edges, so one
// pass gathers each edge's particles once, runs both kernels and scatters one gradient. The terms
// stay separate objects (names, per-term energies, Hessians, per-particle energies); the model's
// evaluate() calls the pass instead of the terms' own evaluate(). Adding a term never needs a pass.
#include <span>

#include "erythro/energy/energy_term.hpp"

namespace erythro {

class FusedTerms {
 public:
  virtual ~FusedTerms() = default;

  // The terms this pass evaluates (owned by the model it is added to), in the order of energies.
  virtual std::span<const EnergyTerm* const> terms() const = 0;

  // Each term's energy (pN um) into energies (size terms().size()), bit for bit what that term's
  // own evaluate(x, ...) returns; when grad is non-empty (size 3N), the sum of their gradients
  // (pN) ADDED to it: the same sum as the terms' own, the contributions in another order (equal to
  // round-off). Results are the same for any thread count. Allocates nothing; one evaluate() at a
  // time per object.
  virtual void evaluate(std::span<const double> x, std::span<double> grad, std::span<double> energies) const = 0;
};

}  // namespace erythro
