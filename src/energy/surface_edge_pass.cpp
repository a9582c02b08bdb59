#include "erythro/core/error.hpp"
#include "element_batch.hpp"
#include "erythro/energy/surface_passes.hpp"
#include "hinge_kernel.hpp"
#include "spring_kernel.hpp"

namespace erythro {

SurfaceEdgePass::SurfaceEdgePass(const SurfaceStretch& stretch, const SurfaceBending& bending)
    : stretch_(stretch), bending_(bending), terms_{&stretch, &bending} {
  if (stretch.topology() != bending.topology())
    throw Error("SurfaceEdgePass: the stretch and bending terms must share one topology");
  const SurfaceTopology& topo = *bending.topology();
  // A hinge's particles in its kernel's gradient order (the schedule's colouring does not depend on it).
  auto hinge_particles = [&](int i) {
    const Hinge& h = topo.hinges()[static_cast<std::size_t>(i)];
    return std::array<int, 4>{h.a, h.b, h.v0, h.v1};
  };
  schedule_ = detail::ElementSchedule::build<4>(topo.num_edges(), topo.num_vertices(), hinge_particles);
  plan_ = detail::BatchPlan::build<4>(topo.num_edges(), topo.num_vertices(), hinge_particles);
}

namespace {

// Coefficients: 0 = bending k, 1 = T0, 2 = stretch k, 3 = l0. Points a, b, v0, v1 (the bending
// kernel's gradient order); the spring joins v0 and v1. Energies: 0 = stretch, 1 = bending.
using EdgeBatch = detail::ElementBatch<4, 4, 2>;

template <bool WithGrad>
[[gnu::always_inline]] inline void edge_batch(EdgeBatch& b) {
  using P = detail::P3<double>;
  std::array<P, 4> g;
  std::array<P, 2> gs;
  for (int j = 0; j < b.count; ++j) {
    const P pa{b.in[0][j], b.in[1][j], b.in[2][j]}, pb{b.in[3][j], b.in[4][j], b.in[5][j]};
    const P p0{b.in[6][j], b.in[7][j], b.in[8][j]}, p1{b.in[9][j], b.in[10][j], b.in[11][j]};
    b.energy[1][j] = detail::hinge_energy<double>(p0, p1, pa, pb, b.coeff[0][j], b.coeff[1][j], WithGrad ? &g : nullptr);
    b.energy[0][j] = detail::spring_energy(p0, p1, b.coeff[2][j], b.coeff[3][j], WithGrad ? &gs : nullptr);
    if constexpr (WithGrad) {
      // A switched-off kernel's output is discarded (selects, not products: it may be inf).
      b.put_gradient(j, g, b.coeff[0][j] != 0.0);
      if (b.coeff[2][j] != 0.0) {
        b.out[6][j] += gs[0].x;
        b.out[7][j] += gs[0].y;
        b.out[8][j] += gs[0].z;
        b.out[9][j] += gs[1].x;
        b.out[10][j] += gs[1].y;
        b.out[11][j] += gs[1].z;
      }
    }
  }
}
ERYTHRO_ISA_CLONES void edge_batch_value(EdgeBatch& b) { edge_batch<false>(b); }
ERYTHRO_ISA_CLONES void edge_batch_gradient(EdgeBatch& b) { edge_batch<true>(b); }

}  // namespace

void SurfaceEdgePass::evaluate(std::span<const double> x, std::span<double> grad, std::span<double> energies) const {
  const auto kb = bending_.stiffness(), t0 = bending_.tan_half_supplement();
  const auto ks = stretch_.stiffness(), l0 = stretch_.rest_length();
  const bool with_grad = !grad.empty();
  const std::array<double, 2> e = schedule_.sum2([&](int begin, int end) {
    EdgeBatch b;
    std::array<double, 2> sums{0.0, 0.0};
    b.run(plan_, x, begin, end, [&](std::size_t i) { return std::array<double, 4>{kb[i], t0[i], ks[i], l0[i]}; }, [&](int k) {
      with_grad ? edge_batch_gradient(b) : edge_batch_value(b);
      if (with_grad) b.scatter_gradient(plan_, k, grad);
      sums[0] = b.add_energy(0, sums[0], 2);
      sums[1] = b.add_energy(1, sums[1], 0);
    });
    return sums;
  });
  energies[0] = e[0];
  energies[1] = e[1];
}

}  // namespace erythro
