#pragma once
// The Python class Model: a preset's energy model on a mesh (bind_model.cpp), which the
// minimisers (bind_minimize.cpp) take.
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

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
  // The energy (pN*um) and the gradient (pN, flat) at x, one evaluation with the GIL released.
  double evaluate(const py::object& x, Eigen::VectorXd& grad) const {
    const Eigen::VectorXd p = positions(x);
    grad.resize(p.size());
    py::gil_scoped_release release;
    return energy.evaluate({p.data(), static_cast<std::size_t>(p.size())}, {grad.data(), static_cast<std::size_t>(grad.size())});
  }
  // name -> value for per-term values in the model's term order.
  py::dict by_term(const std::vector<double>& values, double scale = 1.0) const {
    py::dict d;
    for (std::size_t t = 0; t < energy.num_terms() && t < values.size(); ++t)
      d[py::str(std::string(energy.term(t).name()))] = values[t] * scale;
    return d;
  }
};

inline std::span<const double> cspan(const Eigen::VectorXd& v) { return {v.data(), static_cast<std::size_t>(v.size())}; }
inline std::span<double> mspan(Eigen::VectorXd& v) { return {v.data(), static_cast<std::size_t>(v.size())}; }

}  // namespace erythro::python
