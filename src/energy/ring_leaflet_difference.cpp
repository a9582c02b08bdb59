#include <cmath>
#include <string>

#include <fmt/format.h>

#include "erythro/core/error.hpp"
#include "erythro/energy/area_difference_terms.hpp"

namespace erythro {
namespace {

// tan(phi_i / 2) at particle i, phi_i the signed turning angle from link (i-1 -> i) to link
// (i -> i+1) (as RingBending); with `want_grad`, also dphi/dx of the neighbours p = i-1 and
// q = i+1 (dphi/dx_i = -(gp + gq), translation invariance).
struct Turn {
  double t;
  double gpx, gpy, gqx, gqy;
};

Turn turn(std::span<const double> x, int n, int i, bool want_grad) {
  const int p = (i == 0) ? n - 1 : i - 1, q = (i + 1 == n) ? 0 : i + 1;
  const double ax = x[2 * i] - x[2 * p], ay = x[2 * i + 1] - x[2 * p + 1];
  const double bx = x[2 * q] - x[2 * i], by = x[2 * q + 1] - x[2 * i + 1];
  const double phi = std::atan2(ax * by - ay * bx, ax * bx + ay * by);
  Turn r{std::tan(0.5 * phi), 0, 0, 0, 0};
  if (want_grad) {
    // dphi/dx_{i+1} = J b/|b|^2, dphi/dx_{i-1} = J a/|a|^2, J(v) = (-v_y, v_x) (ring_bending.cpp).
    const double a2 = ax * ax + ay * ay, b2 = bx * bx + by * by;
    r.gpx = -ay / a2;
    r.gpy = ax / a2;
    r.gqx = -by / b2;
    r.gqy = bx / b2;
  }
  return r;
}

int wrap(int i, int n) { return ((i % n) + n) % n; }

// Particle first + m of a section of `links` links appears in dP_s once at either end (m = 0,
// m = links) and twice inside (as t_{j+1} of link j - 1 and t_j of link j). For links == N both
// ends are the same particle, which so also counts twice.
double weight(int m, int links) { return (m == 0 || m == links) ? 1.0 : 2.0; }

}  // namespace

RingLeafletDifference::RingLeafletDifference(int num_particles, std::vector<Section> sections, double d0_um,
                                             double k_d_pNum, std::vector<double> dp_ref_um, double /*l0_mean_um*/)
    : n_(num_particles), sections_(std::move(sections)), d0_(d0_um), k_(k_d_pNum), dp_ref_(std::move(dp_ref_um)) {
  if (n_ < 3) throw InputError("n", std::to_string(n_), "a 2D ring needs at least 3 particles");
  if (!(d0_ > 0) || !std::isfinite(d0_))
    throw InputError("d0", fmt::format("{:g} um", d0_), "a positive, finite leaflet offset");
  if (!(k_ >= 0) || !std::isfinite(k_))
    throw InputError("k_d", fmt::format("{:g} pN*um", k_), "a finite energy >= 0");
  if (sections_.empty()) throw InputError("sections", "none", "at least one section of the ring");
  if (dp_ref_.size() != sections_.size())
    throw InputError("dp_ref", std::to_string(dp_ref_.size()) + " entries",
                     "one entry per section (" + std::to_string(sections_.size()) + ")");
  for (std::size_t s = 0; s < sections_.size(); ++s) {
    Section& sec = sections_[s];
    if (sec.links < 1 || sec.links > n_)
      throw InputError(fmt::format("section {} links", s), std::to_string(sec.links),
                       fmt::format("an integer in [1, {}] (the ring has {} links)", n_, n_));
    sec.first_link = wrap(sec.first_link, n_);
    if (!(dp_ref_[s] > 0) || !std::isfinite(dp_ref_[s]))
      throw InputError(fmt::format("dp_ref[{}]", s), fmt::format("{:g} um", dp_ref_[s]),
                       "a positive, finite perimeter difference");
  }
}

double RingLeafletDifference::section_difference(std::span<const double> x, int num_particles, const Section& s,
                                                 double d0_um) {
  const int n = num_particles, first = wrap(s.first_link, n);
  double sum = 0.0;
  for (int m = 0; m <= s.links; ++m) sum += weight(m, s.links) * turn(x, n, (first + m) % n, false).t;
  return 2.0 * d0_um * sum;
}

double RingLeafletDifference::evaluate(std::span<const double> x, std::span<double> grad) const {
  double e = 0.0;
  for (std::size_t s = 0; s < sections_.size(); ++s) {
    const Section& sec = sections_[s];
    const double ref = dp_ref_[s];
    const double dp = section_difference(x, n_, sec, d0_);
    const double rel = (dp - ref) / ref;
    e += 0.5 * k_ * rel * rel;
    if (grad.empty() || k_ == 0.0) continue;
    // dE/ddP = k_d rel / ref; ddP/dphi_i = 2 d0 w_i (1/2) sec^2(phi_i/2) = d0 w_i (1 + t_i^2).
    const double de_ddp = k_ * rel / ref;
    for (int m = 0; m <= sec.links; ++m) {
      const int i = (sec.first_link + m) % n_;
      const int p = (i == 0) ? n_ - 1 : i - 1, q = (i + 1 == n_) ? 0 : i + 1;
      const Turn tr = turn(x, n_, i, true);
      const double f = de_ddp * d0_ * weight(m, sec.links) * (1.0 + tr.t * tr.t);  // dE/dphi_i
      grad[2 * p] += f * tr.gpx;
      grad[2 * p + 1] += f * tr.gpy;
      grad[2 * q] += f * tr.gqx;
      grad[2 * q + 1] += f * tr.gqy;
      grad[2 * i] -= f * (tr.gpx + tr.gqx);
      grad[2 * i + 1] -= f * (tr.gpy + tr.gqy);
    }
  }
  return e;
}

std::vector<RingLeafletDifference::Section> evenly_spaced_sections(int num_particles, int count, int links_per_section) {
  if (num_particles < 3) throw InputError("n", std::to_string(num_particles), "a 2D ring needs at least 3 particles");
  if (count < 1) throw InputError("section count", std::to_string(count), "an integer >= 1");
  if (links_per_section < 1) throw InputError("section links", std::to_string(links_per_section), "an integer >= 1");
  const long long n = num_particles, c = count;
  if (c * links_per_section > n)
    throw InputError("section links", std::to_string(links_per_section),
                     fmt::format("at most {} links per section for {} sections on {} links (sections would overlap)",
                                 n / c, count, num_particles));
  std::vector<RingLeafletDifference::Section> out;
  out.reserve(static_cast<std::size_t>(count));
  // round(k N / count), halves up, in integers: floor((2 k N + count) / (2 count)).
  for (long long k = 0; k < c; ++k)
    out.push_back({static_cast<int>((2 * k * n + c) / (2 * c)), links_per_section});
  return out;
}

}  // namespace erythro
