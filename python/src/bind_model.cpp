// The energy model of a mesh: energy, gradient and per-term energies at any positions.
#include <pybind11/stl.h>

#include <optional>

#include "bindings.hpp"
#include "model.hpp"
#include "erythro/config/presets.hpp"
#include "erythro/core/error.hpp"
#include "erythro/energy/build_energy_model.hpp"
#include "erythro/io/run_json.hpp"
#include "erythro/mesh/generators.hpp"

namespace erythro::python {
namespace {

std::shared_ptr<Model> make_model(const std::string& preset, const std::shared_ptr<Membrane>& mesh, int n,
                                  const std::vector<std::string>& sets, const std::vector<std::string>& scales,
                                  const std::string& coefficients) {
  const int preset_dim = find_preset(preset).params.dim;
  if (mesh && mesh->dim != preset_dim)
    throw InputError("mesh", std::to_string(mesh->dim) + "D",
                     "a " + std::to_string(preset_dim) + "D mesh, as preset " + preset + " is " + std::to_string(preset_dim) + "D");
  if (mesh && n != 0 && n != mesh->num_particles())
    throw InputError("n", std::to_string(n), "the mesh's own particle count (" + std::to_string(mesh->num_particles()) + ") or none");
  ModelParameters params = model_parameters(preset, mesh ? mesh->num_particles() : n, sets, scales, coefficients);
  std::shared_ptr<Membrane> m = mesh;
  if (!m)
    m = std::make_shared<Membrane>(params.dim == 3 ? make_sphere_with_count(params.n, params.radius_um)
                                                   : make_ring(params.n, params.radius_um));
  EnergyModel e = build_energy_model(*m, params);
  return std::make_shared<Model>(Model{preset, params, m, std::move(e)});
}

}  // namespace

void bind_model(py::module_& m) {
  py::class_<Model, std::shared_ptr<Model>>(
      m, "Model",
      "The CGPM energy of a mesh under a preset's parameters (with the CLI's overrides). Energies in pN*um "
      "(1e-18 J), gradients in pN, positions in um as (N, dim) arrays.")
      .def(py::init(&make_model), py::arg("preset"), py::arg("mesh") = nullptr, py::arg("n") = 0,
           py::arg("set") = std::vector<std::string>{}, py::arg("scale") = std::vector<std::string>{},
           py::arg("coefficients") = "")
      .def_property_readonly("preset", [](const Model& a) { return a.preset; })
      .def_property_readonly("mesh", [](const Model& a) { return a.mesh; }, "the mesh (its positions are the default x)")
      .def_property_readonly("dim", [](const Model& a) { return a.mesh->dim; })
      .def_property_readonly("n", [](const Model& a) { return a.mesh->num_particles(); })
      .def_property_readonly("parameters", [](const Model& a) { return from_json(model_parameters_json(a.params).dump()); },
                             "the parameters with units (summary.json's 'model' block)")
      .def_property_readonly(
          "terms",
          [](const Model& a) {
            std::vector<std::string> out;
            for (std::size_t t = 0; t < a.energy.num_terms(); ++t) out.emplace_back(a.energy.term(t).name());
            return out;
          },
          "names of the energy terms, in order")
      .def_property_readonly("force_scale_pN", [](const Model& a) { return a.energy.force_scale(); },
                             "the force scale of relative tolerances, pN")
      .def(
          "energy",
          [](const Model& a, const py::object& x) {
            const Eigen::VectorXd p = a.positions(x);
            py::gil_scoped_release release;
            return a.energy.evaluate(cspan(p), {});
          },
          py::arg("x") = py::none(), "Total energy at x (default: the mesh's positions), pN*um.")
      .def(
          "gradient",
          [](const Model& a, const py::object& x) {
            Eigen::VectorXd g;
            a.evaluate(x, g);
            return to_array(g, a.mesh->dim);
          },
          py::arg("x") = py::none(), "dE/dx at x, pN, (N, dim) (minus the forces on the particles).")
      .def(
          "energy_and_gradient",
          [](const Model& a, const py::object& x) {
            Eigen::VectorXd g;
            const double e = a.evaluate(x, g);
            return py::make_tuple(e, to_array(g, a.mesh->dim));
          },
          py::arg("x") = py::none(), "(energy pN*um, gradient pN (N, dim)) in one evaluation.")
      .def(
          "term_energies",
          [](const Model& a, const py::object& x) {
            const Eigen::VectorXd p = a.positions(x);
            std::vector<double> per(a.energy.num_terms());
            a.energy.evaluate(cspan(p), {}, per);
            return a.by_term(per);
          },
          py::arg("x") = py::none(), "Each term's energy at x, pN*um, by term name.")
      .def(
          "max_force",
          [](const Model& a, const py::object& x) {
            Eigen::VectorXd g;
            a.evaluate(x, g);
            return a.energy.max_particle_force(cspan(g));
          },
          py::arg("x") = py::none(), "Largest particle force |dE/dx_i| at x, pN.")
      .def("__repr__", [](const Model& a) {
        return "<erythro.Model preset " + a.preset + ", " + std::to_string(a.mesh->dim) + "D, N=" +
               std::to_string(a.mesh->num_particles()) + ">";
      });
}

}  // namespace erythro::python
