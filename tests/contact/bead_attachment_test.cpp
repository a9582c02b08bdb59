#include <cmath>
#include <random>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "erythro/contact/bead_attachment.hpp"
#include "erythro/core/error.hpp"
#include "erythro/mesh/generators.hpp"
#include "support/gradient_check.hpp"

namespace erythro {
namespace {

using testing_support::as_fn;
using testing_support::check_gradient;
using testing_support::cs;
using testing_support::ms;

constexpr double kBeadR = 1.5;

// A jittered 3 um sphere with two beads of 1.5 um pressed into it at +-x: the particles within
// 0.7 um of each pole are attached to that pole's bead; many others penetrate the beads.
struct BeadScene {
  Membrane m;
  std::vector<int> bead_of;
  BeadScene() : m(make_sphere_with_count(482, 3.0)) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-0.05, 0.05);
    for (Eigen::Index k = 0; k < m.positions.size(); ++k) m.positions[k] += u(rng);
    bead_of.assign(static_cast<std::size_t>(m.num_particles()), -1);
    for (int i = 0; i < m.num_particles(); ++i) {
      const Eigen::Vector3d p = m.positions.segment<3>(3 * i);
      if ((p - Eigen::Vector3d(3, 0, 0)).norm() < 0.7) bead_of[static_cast<std::size_t>(i)] = 0;
      if ((p - Eigen::Vector3d(-3, 0, 0)).norm() < 0.7) bead_of[static_cast<std::size_t>(i)] = 1;
    }
  }
  BeadAttachment beads(double centre_x = 3.8) const {
    BeadAttachment b(m.num_particles(), {kBeadR, kBeadR}, bead_of, 1e4);
    b.set_centre(0, Eigen::Vector3d(centre_x, 0.1, -0.05));
    b.set_centre(1, Eigen::Vector3d(-centre_x, -0.1, 0.05));
    return b;
  }
};

int count_penetrating(const BeadAttachment& b, const Eigen::VectorXd& x) {
  int k = 0;
  for (int i = 0; i < static_cast<int>(x.size()) / 3; ++i)
    for (int bead = 0; bead < 2; ++bead)
      if (b.bead_of()[static_cast<std::size_t>(i)] != bead && (x.segment<3>(3 * i) - b.centre(bead)).norm() < b.radius(bead)) ++k;
  return k;
}

TEST(BeadAttachment, SurfaceModeGradientMatchesFiniteDifferences) {
  const BeadScene s;
  const BeadAttachment b = s.beads();
  ASSERT_GE(count_penetrating(b, s.m.positions), 5);  // the repulsion of unattached particles is exercised
  EXPECT_LT(check_gradient(as_fn(b), s.m.positions, 1e-7).relative(), 1e-6);
}

TEST(BeadAttachment, OffsetModeGradientMatchesFiniteDifferences) {
  const BeadScene s;
  BeadAttachment b = s.beads();
  b.attach_at_offsets(cs(s.m.positions));
  Eigen::VectorXd x = s.m.positions;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-0.03, 0.03);
  for (Eigen::Index k = 0; k < x.size(); ++k) x[k] += u(rng);
  b.set_centre(0, b.centre(0) + Eigen::Vector3d(0.2, 0, 0));
  EXPECT_LT(check_gradient(as_fn(b), x, 1e-7).relative(), 1e-6);
}

// Exact Hessians in both modes (attached: k [u u^T + (1 - R/r)(I - u u^T)] or k I; a particle
// inside a bead it is not attached to: the same as Surface mode) against central differences.
TEST(BeadAttachment, HessianMatchesFiniteDifferencesOfTheGradientInBothModes) {
  const BeadScene s;
  BeadAttachment b = s.beads();
  const std::vector<std::vector<int>> diagonal(static_cast<std::size_t>(s.m.num_particles()));
  const auto surface = testing_support::check_hessian(b, 3, diagonal, s.m.positions, 1e-7);
  EXPECT_TRUE(surface.supplied);
  EXPECT_LT(surface.relative(), 1e-5) << surface.max_abs_error << " of " << surface.max_abs;
  b.attach_at_offsets(cs(s.m.positions));
  const auto offset = testing_support::check_hessian(b, 3, diagonal, s.m.positions, 1e-7);
  EXPECT_LT(offset.relative(), 1e-5) << offset.max_abs_error << " of " << offset.max_abs;
}

// Offsets taken at a state keep its energy and forces (the same k d_i along the same normals),
// and move with the bead: moving bead 0 and its particles by d changes nothing; moving the bead
// alone by d adds exactly k/2 |d|^2 per attached particle at the surface.
TEST(BeadAttachment, OffsetsTakenNowKeepTheStateAndMoveWithTheBead) {
  const BeadScene s;
  BeadAttachment surface = s.beads(5.0);  // beads clear of the unattached particles
  ASSERT_EQ(count_penetrating(surface, s.m.positions), 0);
  BeadAttachment b = s.beads(5.0);
  b.attach_at_offsets(cs(s.m.positions));
  EXPECT_EQ(b.mode(), BeadAttachment::Mode::Offset);
  Eigen::VectorXd g_s = Eigen::VectorXd::Zero(s.m.positions.size()), g_o = g_s;
  const double e_s = surface.evaluate(cs(s.m.positions), ms(g_s));
  ASSERT_GT(e_s, 0);
  EXPECT_NEAR(b.evaluate(cs(s.m.positions), ms(g_o)), e_s, 1e-9 * e_s);
  EXPECT_LT((g_o - g_s).cwiseAbs().maxCoeff(), 1e-9 * g_s.cwiseAbs().maxCoeff());

  // Particles placed on their surface points: zero energy; then bead 0 moved with or without them.
  Eigen::VectorXd x = s.m.positions;
  int attached = 0;
  for (int i = 0; i < s.m.num_particles(); ++i) {
    const int bead = s.bead_of[static_cast<std::size_t>(i)];
    if (bead < 0) continue;
    const Eigen::Vector3d dv = x.segment<3>(3 * i) - b.centre(bead);
    x.segment<3>(3 * i) = b.centre(bead) + kBeadR * dv.normalized();
    attached += bead == 0 ? 1 : 0;
  }
  EXPECT_NEAR(b.evaluate(cs(x), {}), 0.0, 1e-12);
  const Eigen::Vector3d d(0.3, -0.2, 0.1);
  Eigen::VectorXd moved = x;
  for (int i = 0; i < s.m.num_particles(); ++i)
    if (s.bead_of[static_cast<std::size_t>(i)] == 0) moved.segment<3>(3 * i) += d;
  b.set_centre(0, b.centre(0) + d);
  EXPECT_NEAR(b.evaluate(cs(moved), {}), 0.0, 1e-9);
  EXPECT_NEAR(b.evaluate(cs(x), {}), 0.5 * 1e4 * d.squaredNorm() * attached, 1e-6);
  Eigen::VectorXd off(s.m.num_particles());
  b.attachment_offsets(cs(x), ms(off));
  for (int i = 0; i < s.m.num_particles(); ++i)
    EXPECT_NEAR(off[i], s.bead_of[static_cast<std::size_t>(i)] == 0 ? d.norm() : 0.0, 1e-9) << i;
}

// Action and reaction: the forces on the beads balance the total force on the membrane, and in
// Surface mode every force is central, so the torque on the membrane about the bead centres
// balances too (zero net torque of the bead forces about each bead's own centre).
TEST(BeadAttachment, ForcesOnBeadsBalanceTheMembraneAndAreCentral) {
  const BeadScene s;
  const BeadAttachment b = s.beads();
  Eigen::VectorXd g = Eigen::VectorXd::Zero(s.m.positions.size());
  b.evaluate(cs(s.m.positions), ms(g));
  Eigen::Vector3d total_grad = Eigen::Vector3d::Zero();
  for (int i = 0; i < s.m.num_particles(); ++i) total_grad += g.segment<3>(3 * i);
  const Eigen::Vector3d f0 = b.force_on_bead(cs(s.m.positions), 0), f1 = b.force_on_bead(cs(s.m.positions), 1);
  EXPECT_LT((f0 + f1 - total_grad).norm(), 1e-9 * total_grad.norm() + 1e-9);
  EXPECT_GT(f0.norm(), 1.0);
  // Central forces: torque about the bead centre from a single-bead model vanishes.
  std::vector<int> only0 = s.bead_of;
  for (int& v : only0) v = v == 0 ? 0 : -1;
  BeadAttachment single(s.m.num_particles(), {kBeadR}, only0, 1e4);
  single.set_centre(0, b.centre(0));
  Eigen::VectorXd g0 = Eigen::VectorXd::Zero(s.m.positions.size());
  single.evaluate(cs(s.m.positions), ms(g0));
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  for (int i = 0; i < s.m.num_particles(); ++i) t += (s.m.positions.segment<3>(3 * i) - single.centre(0)).cross(g0.segment<3>(3 * i));
  EXPECT_LT(t.norm(), 1e-9 * g0.cwiseAbs().maxCoeff());
}

// Rigid motions of membrane and beads together leave the energy unchanged (Surface mode; in
// Offset mode for translations, the offsets being lab-frame vectors).
TEST(BeadAttachment, RigidMotionOfEverythingKeepsTheEnergy) {
  const BeadScene s;
  BeadAttachment b = s.beads();
  const double e0 = b.evaluate(cs(s.m.positions), {});
  ASSERT_GT(e0, 0);
  const Eigen::Matrix3d rot = Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.3, -0.5, 0.8).normalized()).toRotationMatrix();
  const Eigen::Vector3d shift(0.4, -1.1, 2.3);
  Eigen::VectorXd x = s.m.positions;
  for (int i = 0; i < s.m.num_particles(); ++i) x.segment<3>(3 * i) = rot * x.segment<3>(3 * i) + shift;
  BeadAttachment moved = s.beads();
  for (int bead = 0; bead < 2; ++bead) moved.set_centre(bead, rot * b.centre(bead) + shift);
  EXPECT_NEAR(moved.evaluate(cs(x), {}), e0, 1e-9 * e0);

  b.attach_at_offsets(cs(s.m.positions));
  Eigen::VectorXd y = s.m.positions;
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-0.02, 0.02);
  for (Eigen::Index k = 0; k < y.size(); ++k) y[k] += u(rng);
  const double e1 = b.evaluate(cs(y), {});
  for (int i = 0; i < s.m.num_particles(); ++i) y.segment<3>(3 * i) += shift;
  for (int bead = 0; bead < 2; ++bead) b.set_centre(bead, b.centre(bead) + shift);
  EXPECT_NEAR(b.evaluate(cs(y), {}), e1, 1e-9 * e1);
}

TEST(BeadAttachment, RefusesBadSettings) {
  EXPECT_THROW(BeadAttachment(3, {1.0}, {-1, 0, -1}, 0.0), InputError);
  EXPECT_THROW(BeadAttachment(3, {-1.0}, {-1, 0, -1}, 1.0), InputError);
  EXPECT_THROW(BeadAttachment(3, {1.0}, {-1, 1, -1}, 1.0), InputError);   // bead 1 of 1
  EXPECT_THROW(BeadAttachment(3, {1.0}, {-1, 0}, 1.0), InputError);       // one entry per particle
}

}  // namespace
}  // namespace erythro
