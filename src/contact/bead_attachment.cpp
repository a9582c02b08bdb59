#include "erythro/contact/bead_attachment.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "erythro/core/error.hpp"
#include "erythro/energy/block_hessian.hpp"

namespace erythro {

BeadAttachment::BeadAttachment(int num_particles, std::vector<double> radii_um, std::vector<int> bead_of, double k)
    : n_(num_particles), radii_(std::move(radii_um)), bead_of_(std::move(bead_of)), k_(k),
      centres_(radii_.size(), Eigen::Vector3d::Zero()) {
  if (!(k > 0) || !std::isfinite(k)) throw InputError("bead contact stiffness", fmt::format("{} pN/um", k), "a stiffness > 0");
  for (std::size_t b = 0; b < radii_.size(); ++b)
    if (!(radii_[b] > 0) || !std::isfinite(radii_[b]))
      throw InputError(fmt::format("bead {} radius", b + 1), fmt::format("{} um", radii_[b]), "a radius > 0");
  if (static_cast<int>(bead_of_.size()) != n_)
    throw InputError("bead attachment", fmt::format("{} entries", bead_of_.size()), fmt::format("one per particle ({})", n_));
  for (int b : bead_of_)
    if (b < -1 || b >= num_beads())
      throw InputError("bead attachment", fmt::format("bead {}", b), fmt::format("-1 (none) or 0..{}", num_beads() - 1));
}

double BeadAttachment::particle_energy(const double* p, int i, int b, double* g) const {
  const Eigen::Vector3d& c = centres_[static_cast<std::size_t>(b)];
  const double rb = radii_[static_cast<std::size_t>(b)];
  const double dx = p[0] - c[0], dy = p[1] - c[1], dz = p[2] - c[2];
  if (bead_of_[static_cast<std::size_t>(i)] == b && mode_ == Mode::Offset) {
    const double* o = offsets_.data() + 3 * static_cast<std::ptrdiff_t>(i);
    const double ex = dx - o[0], ey = dy - o[1], ez = dz - o[2];
    if (g) g[0] = k_ * ex, g[1] = k_ * ey, g[2] = k_ * ez;
    return 0.5 * k_ * (ex * ex + ey * ey + ez * ez);
  }
  const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
  double d = r - rb;  // distance outside the surface (< 0 inside)
  if (bead_of_[static_cast<std::size_t>(i)] != b) {
    if (d >= 0) {
      if (g) g[0] = g[1] = g[2] = 0.0;
      return 0.0;
    }
  }
  if (g) {
    // At the centre itself the direction is undefined: push along +x (never reached in practice).
    const double s = r > 0 ? k_ * d / r : 0.0;
    g[0] = r > 0 ? s * dx : -k_ * rb;
    g[1] = s * dy;
    g[2] = s * dz;
  }
  return 0.5 * k_ * d * d;
}

double BeadAttachment::evaluate(std::span<const double> x, std::span<double> grad) const {
  double e = 0.0;
  double g[3];
  const bool want = !grad.empty();
  for (int b = 0; b < num_beads(); ++b) {
    for (int i = 0; i < n_; ++i) {
      const double ei = particle_energy(x.data() + 3 * static_cast<std::ptrdiff_t>(i), i, b, want ? g : nullptr);
      if (ei == 0.0) continue;
      e += ei;
      if (want)
        for (int c = 0; c < 3; ++c) grad[static_cast<std::size_t>(3 * i + c)] += g[c];
    }
  }
  return e;
}

// Offset mode: k I. Otherwise E = k/2 (r - R)^2 with r = |p - c|: k [u u^T + (1 - R/r)(I - u u^T)].
bool BeadAttachment::add_hessian(std::span<const double> x, BlockHessian& h) const {
  double b[9];
  for (int bead = 0; bead < num_beads(); ++bead) {
    const Eigen::Vector3d& c = centres_[static_cast<std::size_t>(bead)];
    const double rb = radii_[static_cast<std::size_t>(bead)];
    for (int i = 0; i < n_; ++i) {
      const bool attached = bead_of_[static_cast<std::size_t>(i)] == bead;
      const Eigen::Vector3d d = Eigen::Map<const Eigen::Vector3d>(x.data() + 3 * static_cast<std::ptrdiff_t>(i)) - c;
      if (attached && mode_ == Mode::Offset) {
        std::fill(b, b + 9, 0.0);
        b[0] = b[4] = b[8] = k_;
        h.add(i, i, b);
        continue;
      }
      const double r = d.norm();
      if (!(r > 0) || (!attached && r >= rb)) continue;
      const Eigen::Vector3d u = d / r;
      const double s = 1.0 - rb / r;
      for (int p = 0; p < 3; ++p)
        for (int q = 0; q < 3; ++q) b[p * 3 + q] = k_ * ((1.0 - s) * u[p] * u[q] + (p == q ? s : 0.0));
      h.add(i, i, b);
    }
  }
  return true;
}

void BeadAttachment::attach_at_offsets(std::span<const double> x) {
  offsets_.assign(static_cast<std::size_t>(3 * n_), 0.0);
  for (int i = 0; i < n_; ++i) {
    const int b = bead_of_[static_cast<std::size_t>(i)];
    if (b < 0) continue;
    const Eigen::Vector3d c = centres_[static_cast<std::size_t>(b)];
    const Eigen::Vector3d d = Eigen::Map<const Eigen::Vector3d>(x.data() + 3 * static_cast<std::ptrdiff_t>(i)) - c;
    const double r = d.norm();
    // The nearest point of the bead surface (at the centre itself: +x).
    const Eigen::Vector3d o = r > 0 ? Eigen::Vector3d(radii_[static_cast<std::size_t>(b)] / r * d)
                                    : Eigen::Vector3d(radii_[static_cast<std::size_t>(b)], 0, 0);
    for (int k = 0; k < 3; ++k) offsets_[static_cast<std::size_t>(3 * i + k)] = o[k];
  }
  mode_ = Mode::Offset;
}

Eigen::Vector3d BeadAttachment::force_on_bead(std::span<const double> x, int b) const {
  Eigen::Vector3d f = Eigen::Vector3d::Zero();
  double g[3];
  for (int i = 0; i < n_; ++i) {
    if (particle_energy(x.data() + 3 * static_cast<std::ptrdiff_t>(i), i, b, g) == 0.0) continue;
    f += Eigen::Vector3d(g[0], g[1], g[2]);  // -dE/dc_b = +dE/dp_i
  }
  return f;
}

void BeadAttachment::attachment_offsets(std::span<const double> x, std::span<double> out) const {
  for (int i = 0; i < n_; ++i) {
    const int b = bead_of_[static_cast<std::size_t>(i)];
    const double e = b < 0 ? 0.0 : particle_energy(x.data() + 3 * static_cast<std::ptrdiff_t>(i), i, b, nullptr);
    out[static_cast<std::size_t>(i)] = std::sqrt(2.0 * e / k_);
  }
}

double BeadAttachment::max_penetration(std::span<const double> x) const {
  double worst = 0.0;
  for (int b = 0; b < num_beads(); ++b)
    for (int i = 0; i < n_; ++i) {
      if (bead_of_[static_cast<std::size_t>(i)] == b) continue;
      const double e = particle_energy(x.data() + 3 * static_cast<std::ptrdiff_t>(i), i, b, nullptr);
      worst = std::max(worst, std::sqrt(2.0 * e / k_));
    }
  return worst;
}

}  // namespace erythro
