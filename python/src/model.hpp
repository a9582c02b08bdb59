#pragma once
// The Python class Model: a preset's energy model on a mesh (bind_model.cpp), which the
// minimisers (bind_minimize.cpp) take.
#include <memory>
#include <optional>
#include <span>
#include <string>

#include "bindings.hpp"
#include "erythro/energy/energy_model.hpp"
#include "erythro/mesh/membrane.hpp"

namespace erythro::python {

// A preset's parameters (with the overrides), the mesh, and the energy model built on it.
struct Model {
  std::string preset;
  ModelParameters params;
  std::shared_ptr<Membrane> mesh;
  EnergyModel energy;

  Eigen::VectorXd positions(const py::object& x) const {
    return x.is_none() ? mesh->positions : positions_from(x, mesh->num_particles(), mesh->dim, "x");
  }
};

inline std::span<const double> cspan(const Eigen::VectorXd& v) { return {v.data(), static_cast<std::size_t>(v.size())}; }
inline std::span<double> mspan(Eigen::VectorXd& v) { return {v.data(), static_cast<std::size_t>(v.size())}; }

}  // namespace erythro::python
