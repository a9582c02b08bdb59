#include "erythro/energy/element_schedule.hpp"

#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "erythro/core/parallel.hpp"
#include "erythro/energy/area_difference_terms.hpp"
#include "erythro/energy/surface_terms.hpp"
#include "erythro/mesh/generators.hpp"
#include "support/gradient_check.hpp"

namespace erythro {
namespace {

using testing_support::cs;
using testing_support::ms;

// A 7682-particle sphere squashed and roughened (convex and concave hinges), large enough that
// every surface term runs its coloured parallel schedule (12000 elements or more).
Membrane rough_sphere() {
  Membrane m = make_sphere_with_count(7682, 3.3);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-0.03, 0.03);
  for (int i = 0; i < m.num_particles(); ++i) {
    m.positions[3 * i + 2] *= 0.5 + 0.5 * m.positions[3 * i] * m.positions[3 * i] / (3.3 * 3.3);
    for (int d = 0; d < 3; ++d) m.positions[3 * i + d] += u(rng);
  }
  return m;
}

// Every surface term, with per-interaction coefficients that vary (and some switched off).
std::vector<std::unique_ptr<EnergyTerm>> surface_terms(const Membrane& m) {
  const auto& topo = m.surface;
  const int ne = topo->num_edges(), nt = topo->num_triangles();
  std::vector<double> ks(static_cast<std::size_t>(ne)), l0(static_cast<std::size_t>(ne)),
      kb(static_cast<std::size_t>(ne)), a0(static_cast<std::size_t>(ne));
  for (int e = 0; e < ne; ++e) {
    const auto [a, b] = topo->edges()[static_cast<std::size_t>(e)];
    l0[static_cast<std::size_t>(e)] = (m.reference.segment<3>(3 * a) - m.reference.segment<3>(3 * b)).norm();
    ks[static_cast<std::size_t>(e)] = e % 97 == 0 ? 0.0 : 10.0 + e % 7;
    kb[static_cast<std::size_t>(e)] = e % 89 == 0 ? 0.0 : 0.05 * (1 + e % 5);
    a0[static_cast<std::size_t>(e)] = M_PI * (0.95 + 0.002 * (e % 11));
  }
  std::vector<double> ka(static_cast<std::size_t>(nt)), area0(static_cast<std::size_t>(nt));
  for (int t = 0; t < nt; ++t) {
    ka[static_cast<std::size_t>(t)] = t % 83 == 0 ? 0.0 : 50.0 + t % 3;
    area0[static_cast<std::size_t>(t)] = 0.9 * SurfaceLocalArea::surface_area(cs(m.reference), *topo) / nt;
  }
  std::vector<std::unique_ptr<EnergyTerm>> terms;
  terms.push_back(std::make_unique<SurfaceStretch>(topo, ks, l0));
  terms.push_back(std::make_unique<SurfaceBending>(topo, kb, a0, 0.14));
  terms.push_back(std::make_unique<SurfaceLocalArea>(topo, ka, area0));
  terms.push_back(std::make_unique<SurfaceVolume>(topo, 1e3, 0.8 * SurfaceVolume::enclosed_volume(cs(m.reference), *topo), 0.14));
  terms.push_back(std::make_unique<SurfaceAreaDifference>(topo, 0.2, 1.1, SurfaceLocalArea::surface_area(cs(m.reference), *topo), 0.14));
  return terms;
}

TEST(ElementSchedule, ColoursPartitionTheChunksAndNoTwoChunksOfAColourShareAParticle) {
  const Membrane m = make_sphere_with_count(7682, 3.3);
  const auto& topo = *m.surface;
  auto vertices = [&](int i) {
    const Hinge& h = topo.hinges()[static_cast<std::size_t>(i)];
    return std::array<int, 4>{h.v0, h.v1, h.a, h.b};
  };
  const auto hinges = detail::ElementSchedule::build<4>(topo.num_edges(), topo.num_vertices(), vertices);
  ASSERT_TRUE(hinges.parallel());
  EXPECT_GE(hinges.colours(), 2);
  EXPECT_LE(hinges.colours(), 64);
  const int block = detail::ElementSchedule::kBlock;
  const int chunks = (topo.num_edges() + block - 1) / block;
  std::vector<int> seen(static_cast<std::size_t>(chunks), 0);
  for (int c = 0; c < hinges.colours(); ++c) {
    std::vector<int> owner(static_cast<std::size_t>(topo.num_vertices()), -1);
    int previous = -1;
    for (int chunk : hinges.colour_chunks(c)) {
      EXPECT_GT(chunk, previous) << "colour " << c << " not in chunk order";
      previous = chunk;
      ++seen[static_cast<std::size_t>(chunk)];
      for (int i = chunk * block; i < std::min(topo.num_edges(), (chunk + 1) * block); ++i)
        for (int v : vertices(i)) {
          const int o = owner[static_cast<std::size_t>(v)];
          EXPECT_TRUE(o == -1 || o == chunk) << "colour " << c << ": particle " << v << " in chunks " << o << " and " << chunk;
          owner[static_cast<std::size_t>(v)] = chunk;
        }
    }
  }
  for (int s : seen) EXPECT_EQ(s, 1);
  // Colours of like sizes, so that the threads share each colour evenly: a greedy colouring alone
  // gave this mesh's hinges 10 10 10 6 3 4 2 chunks (a last colour of 2 chunks: one per thread of
  // two, none for a third).
  int smallest = chunks, largest = 0;
  for (int c = 0; c < hinges.colours(); ++c) {
    const int size = static_cast<int>(hinges.colour_chunks(c).size());
    smallest = std::min(smallest, size);
    largest = std::max(largest, size);
  }
  EXPECT_LE(largest - smallest, 2) << "colour sizes " << smallest << " to " << largest;
  // Below the threshold: the natural order, serial, no colours.
  const Membrane small = make_sphere_with_count(482, 3.3);
  const auto edges = detail::ElementSchedule::build<2>(small.surface->num_edges(), small.surface->num_vertices(),
                                                       [&](int i) { return small.surface->edges()[static_cast<std::size_t>(i)]; });
  EXPECT_FALSE(edges.parallel());
  EXPECT_EQ(edges.colours(), 0);
}

TEST(ElementSchedule, EveryTermGivesBitIdenticalEnergyAndGradientForAnyThreadCount) {
  const Membrane m = rough_sphere();
  const auto terms = surface_terms(m);
  const int before = num_threads();
  for (const auto& t : terms) {
    set_num_threads(1);
    Eigen::VectorXd g1 = Eigen::VectorXd::Zero(m.positions.size());
    const double e1 = t->evaluate(cs(m.positions), ms(g1));
    const double e1_only = t->evaluate(cs(m.positions), {});
    EXPECT_EQ(e1, e1_only) << t->name() << ": the energy without the gradient";
    for (int threads : {2, 3, 4}) {
      set_num_threads(threads);
      Eigen::VectorXd g = Eigen::VectorXd::Zero(m.positions.size());
      const double e = t->evaluate(cs(m.positions), ms(g));
      EXPECT_EQ(e, e1) << t->name() << " with " << threads << " threads";
      EXPECT_TRUE(g == g1) << t->name() << " with " << threads << " threads: largest difference "
                           << (g - g1).cwiseAbs().maxCoeff();
    }
  }
  set_num_threads(before);
}

TEST(ElementSchedule, ParallelTermsAgreeWithTheSerialSumsAndFiniteDifferences) {
  const Membrane m = rough_sphere();
  const auto terms = surface_terms(m);
  const auto& topo = *m.surface;
  std::mt19937_64 rng(11);
  std::uniform_int_distribution<int> coord(0, static_cast<int>(m.positions.size()) - 1);
  for (const auto& t : terms) {
    Eigen::VectorXd g = Eigen::VectorXd::Zero(m.positions.size());
    const double e = t->evaluate(cs(m.positions), ms(g));
    // The energy against a natural-order (serial) sum of the same interactions.
    Eigen::VectorXd per = Eigen::VectorXd::Zero(m.num_particles());
    double serial = 0;
    if (t->energy_per_particle(cs(m.positions), ms(per))) {
      serial = per.sum();
    } else if (t->name() == "local_area") {
      continue;  // covered by the finite differences below and surface_terms_test
    } else if (t->name() == "volume") {
      // Its energy from the serial enclosed_volume (a target 20% off, so E does not cancel):
      const double v = SurfaceVolume::enclosed_volume(cs(m.positions), topo);
      const double v_ref = 0.8 * SurfaceVolume::enclosed_volume(cs(m.reference), topo);
      serial = 0.5 * 1e3 * (v - v_ref) / v_ref * (v - v_ref) / v_ref;
    } else if (t->name() == "area_difference") {
      const double area = SurfaceLocalArea::surface_area(cs(m.reference), topo);
      const double m0 = 4.0 * M_PI * std::sqrt(area / (4.0 * M_PI)) * 1.1;
      const double dm = SurfaceAreaDifference::integrated_mean_curvature(cs(m.positions), topo) - m0;
      serial = 0.5 * (4.0 * M_PI * 0.2 / area) * dm * dm;
    }
    if (serial != 0) {
      EXPECT_NEAR(e, serial, 1e-11 * std::abs(serial)) << t->name();
    }
    // The gradient against central differences at 40 random coordinates.
    const double scale = g.cwiseAbs().maxCoeff();
    ASSERT_GT(scale, 0) << t->name();
    Eigen::VectorXd x = m.positions;
    for (int k = 0; k < 40; ++k) {
      const int i = coord(rng);
      const double h = 1e-6, x0 = x[i];
      x[i] = x0 + h;
      const double ep = t->evaluate(cs(x), {});
      x[i] = x0 - h;
      const double em = t->evaluate(cs(x), {});
      x[i] = x0;
      EXPECT_NEAR(g[i], (ep - em) / (2 * h), 1e-6 * scale + 1e-6 * std::abs(g[i])) << t->name() << ", coordinate " << i;
    }
  }
}

// A sum that only reads (the enclosed volume) in one parallel loop over the chunks: the same bits
// as the coloured sum and for any thread count.
TEST(ElementSchedule, ReadOnlySumIsTheColouredSumBitForBit) {
  const Membrane m = rough_sphere();
  const auto& topo = *m.surface;
  const auto s = detail::ElementSchedule::build<3>(topo.num_triangles(), topo.num_vertices(),
                                                   [&](int t) { return topo.triangles()[static_cast<std::size_t>(t)]; });
  ASSERT_TRUE(s.parallel());
  auto f = [&](int begin, int end) {
    double v = 0;
    for (int t = begin; t < end; ++t) {
      const auto& [a, b, c] = topo.triangles()[static_cast<std::size_t>(t)];
      v += m.positions.segment<3>(3 * a).dot(m.positions.segment<3>(3 * b).cross(m.positions.segment<3>(3 * c)));
    }
    return v;
  };
  const int before = num_threads();
  set_num_threads(1);
  const double coloured = s.sum(f);
  for (int threads : {1, 2, 3}) {
    set_num_threads(threads);
    EXPECT_EQ(s.sum_read_only(f), coloured) << threads;
  }
  set_num_threads(before);
}

}  // namespace
}  // namespace erythro
