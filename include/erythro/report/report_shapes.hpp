#pragma once
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "erythro/config/model_parameters.hpp"
#include "erythro/energy/energy_model.hpp"
#include "erythro/mesh/membrane.hpp"
#include "erythro/mesh/surface_topology.hpp"
#include "erythro/report/run_report.hpp"

namespace erythro {

// One shape to show in a report's 3D view.
struct ShapeFrameInput {
  std::string label;                                // e.g. "depth 100 nm"
  std::shared_ptr<const SurfaceTopology> surface;   // 3D: its mesh; null in 2D (a ring)
  Eigen::VectorXd positions;                        // um, size dim*N
  std::vector<ReportSphere> spheres;                // probe, beads
};

// The 3D view's frames and per-particle fields. Fields, for every frame:
// - "mean curvature" (1/um): vertex_mean_curvature (analysis/spicule_metrics.hpp);
// - "height z" (um, 3D) or "y" (um, 2D): the coordinate along the axis of symmetry.
// When `base` is given (size dim*N, the state loading starts from, e.g. the adhered cell) and every
// frame has its N particles and mesh, also, relative to it:
// - "displacement" (um): |x_i - base_i|;
// - "area strain" (3D, dimensionless): A_i / A_i(base) - 1, A_i = one third of the area of the
//   triangles around particle i; "link strain" (2D): L_i / L_i(base) - 1, L_i = half the length of
//   particle i's two links.
// When `model` is given (the membrane's energy, built for `model_particles` particles), also, for
// each of its terms that attributes its energy to particles (EnergyTerm::energy_per_particle:
// stretch, bending), "<term> energy" (J): each particle's share; NaN (shown grey) in frames of
// another particle count.
// The view lists them in this order (the first is shown first): displacement, strain, mean
// curvature, the energies, height. Frames with different meshes (rest refinement) carry their own
// triangles.
ReportShapes report_shapes(int dim, const std::vector<ShapeFrameInput>& frames, const Eigen::VectorXd* base = nullptr,
                           std::string title = {}, const EnergyModel* model = nullptr, int model_particles = 0);

// The same with the membrane's own energy: build_energy_model(membrane, params) with params.n set
// to the membrane's particle count (as the scenarios minimise it: the k/N switch follows it).
// membrane: the shape with its reference (any frame of its mesh; its positions are not used).
ReportShapes report_shapes(int dim, const std::vector<ShapeFrameInput>& frames, const Eigen::VectorXd* base, std::string title,
                           const Membrane& membrane, const ModelParameters& params);

}  // namespace erythro
