#pragma once
// Batched element loops for the 3D surface terms (header-private to src/energy; issue 17).
//
// A term's hot loop over elements [begin, end) runs in batches of kSize elements, three passes
// each: gather (the elements' particle coordinates into structure-of-arrays columns), compute
// (the element kernel on column j, no memory shared between elements: no store-to-load chain
// through the gradient, and a loop the compiler vectorises), scatter (each element's gradient
// added into its particles, in element order, and its energies into their sums, in element
// order). Every particle and every energy sum receives its contributions in one fixed order, so
// the schedule's determinism (element_schedule.hpp) is kept. Lives on the caller's stack (a few
// tens of KiB): allocates nothing.
#include <algorithm>
#include <array>
#include <cstddef>
#include <span>
#include <vector>

#include "erythro/energy/batch_plan.hpp"
#include "erythro/energy/element_schedule.hpp"
#include "../core/isa_clones.hpp"

// Batch kernels are marked ERYTHRO_ISA_CLONES: compiled for SSE2 and for AVX2 (core/isa_clones.hpp).

namespace erythro::detail {

// A schedule's chunks start at multiples of kBlock, so every batch a chunk runs is a whole batch of
// the plan (batch k = elements [k kBatchSize, (k + 1) kBatchSize)).
static_assert(ElementSchedule::kBlock % kBatchSize == 0);

// P points per element (2: an edge, 3: a triangle, 4: a hinge), C coefficients per element, E
// energies per element (one per term a fused pass evaluates).
template <int P, int C = 2, int E = 1>
struct ElementBatch {
  static constexpr int kSize = kBatchSize;
  // in[3 m + c][j]: coordinate c (x, y, z) of the element's point m, element j of the batch (um).
  alignas(64) double in[3 * P][kSize];
  // out[3 m + c][j]: dE/d(in[3 m + c][j]) (pN).
  alignas(64) double out[3 * P][kSize];
  alignas(64) double energy[E][kSize];  // pN um
  alignas(64) double coeff[C][kSize];   // per-element coefficients (stiffness, reference value, ...)
  int count = 0;

  // Gathers batch k (elements [k kSize, k kSize + count)) from flat positions x (size 3N).
  void gather(const BatchPlan& plan, int k, std::span<const double> x) {
    double* const flat = &in[0][0];
    for (int e = plan.first[static_cast<std::size_t>(k)]; e < plan.first[static_cast<std::size_t>(k) + 1]; ++e) {
      const std::size_t p = 3 * static_cast<std::size_t>(plan.particle[static_cast<std::size_t>(e)]);
      const double px = x[p], py = x[p + 1], pz = x[p + 2];
      for (int q = plan.start[static_cast<std::size_t>(e)]; q < plan.start[static_cast<std::size_t>(e) + 1]; ++q) {
        double* const d = flat + plan.slot[static_cast<std::size_t>(q)];
        d[0] = px;
        d[kSize] = py;
        d[2 * kSize] = pz;
      }
    }
  }

  // Runs the elements [begin, end) (begin a multiple of kSize) batch by batch: gathers batch k's
  // points, fills column j of coeff with coefficients(i) (element i's C coefficients, a
  // std::array<double, C>), then calls step(k): the kernel, the scatter, the energies' sums.
  template <class Coefficients, class Step>
  void run(const BatchPlan& plan, std::span<const double> x, int begin, int end, Coefficients&& coefficients, Step&& step) {
    for (int s = begin; s < end; s += kSize) {
      count = std::min(kSize, end - s);
      gather(plan, s / kSize, x);
      for (int j = 0; j < count; ++j) {
        const std::array<double, C> c = coefficients(static_cast<std::size_t>(s + j));
        for (int q = 0; q < C; ++q) coeff[q][j] = c[static_cast<std::size_t>(q)];
      }
      step(s / kSize);
    }
  }

  // Stores element j's gradient g[m] (point m's dE/dp, pN) into out; zero where !on (a
  // switched-off element: its kernel's output is discarded, whatever it is).
  template <class G>
  void put_gradient(int j, const std::array<G, P>& g, bool on = true) {
    for (int m = 0; m < P; ++m) {
      out[3 * m][j] = on ? g[static_cast<std::size_t>(m)].x : 0.0;
      out[3 * m + 1][j] = on ? g[static_cast<std::size_t>(m)].y : 0.0;
      out[3 * m + 2][j] = on ? g[static_cast<std::size_t>(m)].z : 0.0;
    }
  }

  // Adds batch k's gradients into grad (size 3N): each particle's contributions summed in element
  // order onto its value, stored once.
  void scatter_gradient(const BatchPlan& plan, int k, std::span<double> grad) const {
    const double* const flat = &out[0][0];
    for (int e = plan.first[static_cast<std::size_t>(k)]; e < plan.first[static_cast<std::size_t>(k) + 1]; ++e) {
      const std::size_t p = 3 * static_cast<std::size_t>(plan.particle[static_cast<std::size_t>(e)]);
      double gx = grad[p], gy = grad[p + 1], gz = grad[p + 2];
      for (int q = plan.start[static_cast<std::size_t>(e)]; q < plan.start[static_cast<std::size_t>(e) + 1]; ++q) {
        const double* const d = flat + plan.slot[static_cast<std::size_t>(q)];
        gx += d[0];
        gy += d[kSize];
        gz += d[2 * kSize];
      }
      grad[p] = gx;
      grad[p + 1] = gy;
      grad[p + 2] = gz;
    }
  }

  // sum + energy[q][0] + energy[q][1] + ..., in order, over the elements whose coefficient
  // coeff[on][j] is non-zero (the others are switched off and add nothing).
  double add_energy(int q, double sum, int on) const {
    for (int j = 0; j < count; ++j)
      if (coeff[on][j] != 0.0) sum += energy[q][j];
    return sum;
  }
};

}  // namespace erythro::detail
