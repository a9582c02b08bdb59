#pragma once
#include <string>

#include <Eigen/Core>

namespace erythro {

// Rigid AFM probe shapes (thesis Sec. 4.2.2, Fig. 5.2). Every probe has a vertical axis (the last
// coordinate: 3D z, 2D y), points downwards at the cell, and is placed by its tip: the lowest
// point of the probe. In 2D a probe is its section through the axis (a disc, a rounded wedge, a
// wedge).
enum class ProbeShape {
  Sphere,   // radius_um = sphere radius
  Cone,     // spherical tip of radius_um with the sides tangent to it; half_angle_deg between
            // the axis and the side (Fig. 5.2's theta_cone)
  Pyramid,  // four-sided, sharp apex; half_angle_deg between the axis and each face (the
            // face angle of Bilodeau 1992 / Rico 2005); faces normal to +-x and +-y (3D)
};
std::string to_string(ProbeShape shape);
// "sphere", "cone", "pyramid"; throws InputError(field, text, allowed).
ProbeShape parse_probe_shape(const std::string& text, const std::string& field = "probe");

struct ProbeGeometry {
  ProbeShape shape = ProbeShape::Sphere;
  double radius_um = 2.5;       // sphere radius / cone tip radius (um); unused for the pyramid
  double half_angle_deg = 20;   // cone side / pyramid face angle from the axis, deg, in (0, 90)
  // Throws InputError naming the field ("probe radius", "half-angle") and the allowed range.
  void validate() const;
};

// A probe with its tip at a given point. All lengths um.
class Probe {
 public:
  Probe(int dim, const ProbeGeometry& geometry);

  int dim() const { return dim_; }
  const ProbeGeometry& geometry() const { return geometry_; }

  // Tip (lowest point) position, size dim.
  void set_tip(const Eigen::VectorXd& tip);
  const Eigen::VectorXd& tip() const { return tip_; }

  // Penetration of point p (size dim) into the probe: the exact distance from p to the probe's
  // surface when p is inside (> 0), and 0 outside. When inside and grad != nullptr, *grad
  // (size dim) receives d(depth)/dp, the negated outward unit normal of the nearest surface point.
  // When hess != nullptr too, *hess (dim x dim, row-major) receives d2(depth)/dp2: the curvature
  // of the nearest surface (0 on a flat face).
  double penetration(const double* p, double* grad, double* hess = nullptr) const;

  // Height of the probe's lower surface above its tip at horizontal offset (dx, dy) from the axis
  // (2D: dy ignored): the probe first touches a point at that offset when the tip is this far
  // below it. +infinity where the lower surface does not reach (outside a sphere's footprint).
  double lower_surface_height(double dx, double dy) const;

 private:
  int dim_;
  ProbeGeometry geometry_;
  Eigen::VectorXd tip_;
  double sin_a_ = 0, cos_a_ = 0, tan_a_ = 0;
};

}  // namespace erythro
