#include "erythro/core/error.hpp"
#include "element_batch.hpp"
#include "erythro/energy/surface_passes.hpp"
#include "triangle_area_kernel.hpp"

namespace erythro {

SurfaceTrianglePass::SurfaceTrianglePass(const SurfaceLocalArea& area, const SurfaceVolume& volume)
    : area_(area), volume_(volume), terms_{&area, &volume} {
  if (area.topology() != volume.topology())
    throw Error("SurfaceTrianglePass: the local-area and volume terms must share one topology");
  const SurfaceTopology& topo = *area.topology();
  schedule_ = detail::ElementSchedule::build<3>(topo.num_triangles(), topo.num_vertices(),
                                                [&](int t) { return topo.triangles()[static_cast<std::size_t>(t)]; });
  plan_ = detail::BatchPlan::build<3>(topo.num_triangles(), topo.num_vertices(),
                                     [&](int t) { return topo.triangles()[static_cast<std::size_t>(t)]; });
}

namespace {

// Coefficients: 0 = local-area k, 1 = A0. Energy 0 = local area (the volume's is global).
using TriangleBatch = detail::ElementBatch<3, 2, 1>;

// With cv = dE_V/dV / 6: the volume's gradient cv (p1 x p2, p2 x p0, p0 x p1) beside the area's.
template <bool WithGrad>
[[gnu::always_inline]] inline void triangle_batch(TriangleBatch& b, double cv) {
  using P = detail::P3<double>;
  std::array<P, 3> g;
  for (int j = 0; j < b.count; ++j) {
    const P p0{b.in[0][j], b.in[1][j], b.in[2][j]}, p1{b.in[3][j], b.in[4][j], b.in[5][j]}, p2{b.in[6][j], b.in[7][j], b.in[8][j]};
    b.energy[0][j] = detail::triangle_area_energy<double>(p0, p1, p2, b.coeff[0][j], b.coeff[1][j], WithGrad ? &g : nullptr);
    if constexpr (WithGrad) {
      if (b.coeff[0][j] == 0.0) g = {P{0.0, 0.0, 0.0}, P{0.0, 0.0, 0.0}, P{0.0, 0.0, 0.0}};
      g[0] = g[0] + cv * p1.cross(p2);
      g[1] = g[1] + cv * p2.cross(p0);
      g[2] = g[2] + cv * p0.cross(p1);
      b.put_gradient(j, g);
    }
  }
}
ERYTHRO_ISA_CLONES void triangle_batch_value(TriangleBatch& b) { triangle_batch<false>(b, 0.0); }
ERYTHRO_ISA_CLONES void triangle_batch_gradient(TriangleBatch& b, double cv) { triangle_batch<true>(b, cv); }

}  // namespace

void SurfaceTrianglePass::evaluate(std::span<const double> x, std::span<double> grad, std::span<double> energies) const {
  const auto ka = area_.stiffness(), a0 = area_.reference_area();
  // The volume penalty exactly as SurfaceVolume::evaluate() computes it.
  const double kv = volume_.stiffness(), v_ref = volume_.reference_volume();
  const double rel = (volume_.volume(x) - v_ref) / v_ref;
  const double cv = kv * rel / v_ref / 6.0;
  const bool with_grad = !grad.empty();
  energies[0] = schedule_.sum([&](int begin, int end) {
    TriangleBatch b;
    double e = 0.0;
    b.run(plan_, x, begin, end, [&](std::size_t t) { return std::array<double, 2>{ka[t], a0[t]}; }, [&](int k) {
      with_grad ? triangle_batch_gradient(b, cv) : triangle_batch_value(b);
      if (with_grad) b.scatter_gradient(plan_, k, grad);
      e = b.add_energy(0, e, 0);
    });
    return e;
  });
  energies[1] = 0.5 * kv * rel * rel;
}

}  // namespace erythro
