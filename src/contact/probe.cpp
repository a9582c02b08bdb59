#include "erythro/contact/probe.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "erythro/core/error.hpp"
#include "erythro/core/limits.hpp"

namespace erythro {
namespace {
constexpr double kPi = 3.14159265358979323846;
}

std::string to_string(ProbeShape shape) {
  switch (shape) {
    case ProbeShape::Sphere: return "sphere";
    case ProbeShape::Cone: return "cone";
    case ProbeShape::Pyramid: return "pyramid";
  }
  return "?";
}

ProbeShape parse_probe_shape(const std::string& text, const std::string& field) {
  if (text == "sphere") return ProbeShape::Sphere;
  if (text == "cone") return ProbeShape::Cone;
  if (text == "pyramid") return ProbeShape::Pyramid;
  throw InputError(field, text, "one of: sphere, cone, pyramid");
}

void ProbeGeometry::validate() const {
  if (shape == ProbeShape::Sphere && !(radius_um > 0 && std::isfinite(radius_um)))
    throw InputError("probe radius", fmt::format("{} um", radius_um), "a finite length > 0 (the sphere's diameter / 2)");
  if (shape == ProbeShape::Cone && !(radius_um >= 0 && std::isfinite(radius_um)))
    throw InputError("tip radius", fmt::format("{} um", radius_um), "a finite length >= 0");
  if (radius_um > limits::kMaxProbeLengthUm)
    throw InputError(shape == ProbeShape::Sphere ? "probe radius" : "tip radius", fmt::format("{} um", radius_um),
                     fmt::format("at most {} um (1 mm): a probe beyond it is no AFM probe", limits::kMaxProbeLengthUm));
  if (shape != ProbeShape::Sphere && !(half_angle_deg > 0 && half_angle_deg < 90))
    throw InputError("half-angle", fmt::format("{} deg", half_angle_deg),
                     "an angle between the probe axis and its side/face in (0, 90) deg");
}

Probe::Probe(int dim, const ProbeGeometry& geometry) : dim_(dim), geometry_(geometry), tip_(Eigen::VectorXd::Zero(dim)) {
  if (dim != 2 && dim != 3) throw Error("Probe: dim must be 2 or 3");
  geometry_.validate();
  const double a = geometry_.half_angle_deg * kPi / 180.0;
  sin_a_ = std::sin(a);
  cos_a_ = std::cos(a);
  tan_a_ = std::tan(a);
}

void Probe::set_tip(const Eigen::VectorXd& tip) {
  if (tip.size() != dim_) throw Error("Probe::set_tip: wrong dimension");
  tip_ = tip;
}

double Probe::penetration(const double* p, double* grad, double* hess) const {
  const int v = dim_ - 1;  // vertical axis
  double q[3] = {0, 0, 0};
  for (int d = 0; d < dim_; ++d) q[d] = p[d] - tip_[d];
  const double qx = q[0], qy = dim_ == 3 ? q[1] : 0.0, qv = q[v];
  const double rho = std::sqrt(qx * qx + qy * qy);
  // Radial unit vector in the horizontal plane (the axis itself: +x).
  const double ex = rho > 0 ? qx / rho : 1.0, ey = rho > 0 ? qy / rho : 0.0;
  auto set_grad = [&](double g_rho, double g_v) {
    if (grad == nullptr) return;
    grad[0] = g_rho * ex;
    if (dim_ == 3) grad[1] = g_rho * ey;
    grad[v] = g_v;
  };
  const int dd = dim_ * dim_;
  if (hess != nullptr) std::fill(hess, hess + dd, 0.0);
  auto sphere_part = [&](double r) -> double {
    const double h = qv - r;  // height above the sphere's centre
    const double len = std::sqrt(rho * rho + h * h);
    const double depth = r - len;
    if (depth <= 0) return 0.0;
    if (len > 0) set_grad(-rho / len, -h / len);
    else set_grad(0.0, -1.0);
    if (hess != nullptr && len > 0) {
      // depth = r - |w|, w = q - (0, .., r): d2 depth = -(I - w w^T / |w|^2) / |w|.
      double w[3] = {q[0], dim_ == 3 ? q[1] : 0.0, 0.0};
      w[v] = h;
      for (int a = 0; a < dim_; ++a)
        for (int b = 0; b < dim_; ++b) hess[a * dim_ + b] = -((a == b ? 1.0 : 0.0) - w[a] * w[b] / (len * len)) / len;
    }
    return depth;
  };
  switch (geometry_.shape) {
    case ProbeShape::Sphere: return sphere_part(geometry_.radius_um);
    case ProbeShape::Cone: {
      const double r = geometry_.radius_um;
      const double h = qv - r;
      // Along the side direction u = (sin a, cos a) in (rho, h): s < 0 -> nearest is the tip cap.
      const double s = rho * sin_a_ + h * cos_a_;
      if (s < 0) return sphere_part(r);
      const double depth = r - (rho * cos_a_ - h * sin_a_);
      if (depth <= 0) return 0.0;
      set_grad(-cos_a_, sin_a_);
      if (hess != nullptr && dim_ == 3 && rho > 0) {
        // depth = r - rho cos a + h sin a; d2 rho = (I_h - e e^T) / rho in the horizontal plane.
        const double e[2] = {ex, ey};
        for (int a = 0; a < 2; ++a)
          for (int b = 0; b < 2; ++b) hess[a * 3 + b] = -cos_a_ * ((a == b ? 1.0 : 0.0) - e[a] * e[b]) / rho;
      }
      return depth;
    }
    case ProbeShape::Pyramid: {
      // Faces through the apex with outward normals (cos a * e, -sin a), e = +-x, +-y; inside a
      // convex polyhedron the distance to the surface is the least distance to a face plane.
      const double ax = std::abs(qx), ay = std::abs(qy);
      const bool along_x = ax >= ay;
      const double depth = sin_a_ * qv - cos_a_ * (along_x ? ax : ay);
      if (depth <= 0) return 0.0;
      if (grad != nullptr) {
        grad[0] = along_x ? -cos_a_ * (qx >= 0 ? 1.0 : -1.0) : 0.0;
        if (dim_ == 3) grad[1] = along_x ? 0.0 : -cos_a_ * (qy >= 0 ? 1.0 : -1.0);
        grad[v] = sin_a_;
      }
      return depth;
    }
  }
  return 0.0;
}

double Probe::lower_surface_height(double dx, double dy) const {
  if (dim_ == 2) dy = 0;
  const double rho = std::sqrt(dx * dx + dy * dy);
  switch (geometry_.shape) {
    case ProbeShape::Sphere: {
      const double r = geometry_.radius_um;
      if (rho >= r) return std::numeric_limits<double>::infinity();
      return r - std::sqrt(r * r - rho * rho);
    }
    case ProbeShape::Cone: {
      const double r = geometry_.radius_um;
      if (rho <= r * cos_a_) return r - std::sqrt(std::max(0.0, r * r - rho * rho));
      return r * (1.0 - sin_a_) + (rho - r * cos_a_) / tan_a_;
    }
    case ProbeShape::Pyramid: return std::max(std::abs(dx), std::abs(dy)) / tan_a_;
  }
  return std::numeric_limits<double>::infinity();
}

}  // namespace erythro
