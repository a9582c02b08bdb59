#include "erythro/energy/surface_passes.hpp"

#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "erythro/config/presets.hpp"
#include "erythro/core/error.hpp"
#include "erythro/core/parallel.hpp"
#include "erythro/energy/build_energy_model.hpp"
#include "erythro/energy/energy_model.hpp"
#include "erythro/mesh/generators.hpp"
#include "support/gradient_check.hpp"

namespace erythro {
namespace {

using testing_support::cs;
using testing_support::ms;

// A sphere of n particles squashed towards a disc and roughened (convex and concave hinges).
Membrane rough(int n, unsigned seed) {
  Membrane m = make_sphere_with_count(n, 3.3);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-0.04, 0.04);
  for (int i = 0; i < m.num_particles(); ++i) {
    m.positions[3 * i + 2] *= 0.4 + 0.6 * m.positions[3 * i] * m.positions[3 * i] / (3.3 * 3.3);
    for (int d = 0; d < 3; ++d) m.positions[3 * i + d] += u(rng);
  }
  return m;
}

EnergyModel model_of(const Membrane& m, const char* preset) {
  ModelParameters p = find_preset(preset).params;
  p.n = m.num_particles();
  return build_energy_model(m, p);
}

// The model (its fused edge and triangle passes) against each term's own evaluate(): the same
// energies bit for bit, with and without the gradient, and the same gradient to round-off. At 122
// and 482 particles the passes run serially; at 7682 on their coloured schedules.
TEST(SurfacePasses, GiveEachTermsOwnEnergyAndTheSumOfTheirGradients) {
  for (const char* preset : {"T3.3", "T4.1-3D", "T7.1-3D"}) {
    for (int n : {122, 482, 7682}) {
      const Membrane m = rough(n, 3);
      const EnergyModel model = model_of(m, preset);
      ASSERT_EQ(model.num_fused(), 2u) << preset;
      std::vector<double> per_term(model.num_terms());
      Eigen::VectorXd g = Eigen::VectorXd::Zero(m.positions.size());
      const double total = model.evaluate(cs(m.positions), ms(g), per_term);
      std::vector<double> per_term_value_only(model.num_terms());
      EXPECT_EQ(model.evaluate(cs(m.positions), {}, per_term_value_only), total);
      Eigen::VectorXd own = Eigen::VectorXd::Zero(m.positions.size());
      double own_total = 0.0;
      for (std::size_t t = 0; t < model.num_terms(); ++t) {
        const double e = model.term(t).evaluate(cs(m.positions), ms(own));
        EXPECT_EQ(per_term[t], e) << preset << " N " << n << " " << model.term(t).name();
        EXPECT_EQ(per_term_value_only[t], e) << preset << " N " << n << " " << model.term(t).name();
        own_total += e;
      }
      EXPECT_EQ(total, own_total) << preset << " N " << n;
      const double scale = own.cwiseAbs().maxCoeff();
      ASSERT_GT(scale, 0.0);
      EXPECT_LE((g - own).cwiseAbs().maxCoeff(), 1e-13 * scale) << preset << " N " << n;
    }
  }
}

// Switched-off elements (k = 0) contribute nothing to either energy or gradient, even where their
// geometry is degenerate (a collapsed hinge whose kernel gives inf or NaN).
TEST(SurfacePasses, SwitchedOffElementsAddNothingEvenWhenDegenerate) {
  Membrane m = make_sphere_with_count(122, 3.3);
  const auto& topo = m.surface;
  const auto ne = static_cast<std::size_t>(topo->num_edges()), nt = static_cast<std::size_t>(topo->num_triangles());
  std::vector<double> ks(ne, 10.0), l0(ne, 0.9), kb(ne, 0.1), alpha0(ne, M_PI), ka(nt, 50.0), a0(nt, 0.4);
  // Collapse edge 0 (both ends at one point) and switch off every element touching it.
  const auto [v0, v1] = topo->edges()[0];
  m.positions.segment<3>(3 * v1) = m.positions.segment<3>(3 * v0);
  for (std::size_t e = 0; e < ne; ++e) {
    const Hinge& h = topo->hinges()[e];
    for (int p : {h.v0, h.v1, h.a, h.b})
      if (p == v0 || p == v1) ks[e] = kb[e] = 0.0;
  }
  for (std::size_t t = 0; t < nt; ++t)
    for (int p : topo->triangles()[t])
      if (p == v0 || p == v1) ka[t] = 0.0;
  const SurfaceStretch stretch(topo, ks, l0);
  const SurfaceBending bending(topo, kb, alpha0, 0.9);
  const SurfaceLocalArea area(topo, ka, a0);
  const SurfaceVolume volume(topo, 100.0, 300.0, 0.9);
  Eigen::VectorXd g = Eigen::VectorXd::Zero(m.positions.size());
  std::array<double, 2> e{};
  SurfaceEdgePass(stretch, bending).evaluate(cs(m.positions), ms(g), e);
  EXPECT_TRUE(std::isfinite(e[0]) && std::isfinite(e[1]));
  EXPECT_EQ(e[0], stretch.evaluate(cs(m.positions), {}));
  EXPECT_EQ(e[1], bending.evaluate(cs(m.positions), {}));
  SurfaceTrianglePass(area, volume).evaluate(cs(m.positions), ms(g), e);
  EXPECT_EQ(e[0], area.evaluate(cs(m.positions), {}));
  EXPECT_EQ(e[1], volume.evaluate(cs(m.positions), {}));
  EXPECT_TRUE(g.allFinite());
}

// On the coloured schedules (7682 particles) the passes give the same bits for any thread count.
TEST(SurfacePasses, BitIdenticalForAnyThreadCount) {
  const Membrane m = rough(7682, 5);
  const EnergyModel model = model_of(m, "T3.3");
  const int before = num_threads();
  set_num_threads(1);
  Eigen::VectorXd g1 = Eigen::VectorXd::Zero(m.positions.size());
  const double e1 = model.evaluate(cs(m.positions), ms(g1));
  for (int threads : {2, 3}) {
    set_num_threads(threads);
    Eigen::VectorXd g = Eigen::VectorXd::Zero(m.positions.size());
    EXPECT_EQ(model.evaluate(cs(m.positions), ms(g)), e1) << threads;
    EXPECT_TRUE(g == g1) << threads << " threads: largest difference " << (g - g1).cwiseAbs().maxCoeff();
  }
  set_num_threads(before);
}

TEST(SurfacePasses, RefuseTermsOfAnotherTopologyOrModel) {
  const Membrane a = make_sphere_with_count(122, 3.3), b = make_sphere_with_count(122, 3.3);
  const auto ne = static_cast<std::size_t>(a.surface->num_edges());
  const SurfaceStretch stretch(a.surface, std::vector<double>(ne, 1.0), std::vector<double>(ne, 1.0));
  const SurfaceBending bending(b.surface, std::vector<double>(ne, 1.0), std::vector<double>(ne, M_PI), 1.0);
  EXPECT_THROW(SurfaceEdgePass(stretch, bending), Error);
  EnergyModel model = model_of(a, "T3.3");
  const SurfaceBending own_bending(a.surface, std::vector<double>(ne, 1.0), std::vector<double>(ne, M_PI), 1.0);
  // A pass over terms that are not the model's, and over a term already in a pass.
  EXPECT_THROW(model.add_fused(std::make_unique<SurfaceEdgePass>(stretch, own_bending)), Error);
  const auto& s = dynamic_cast<const SurfaceStretch&>(model.term(0));
  const auto& k = dynamic_cast<const SurfaceBending&>(model.term(2));
  EXPECT_THROW(model.add_fused(std::make_unique<SurfaceEdgePass>(s, k)), Error);
}

}  // namespace
}  // namespace erythro
