// The energy model of a mesh (energy, gradient, per-term energies at any positions) and the
// minimisers (options, summary, a per-iteration callback that can stop them).
#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include <optional>

#include "bindings.hpp"
#include "erythro/config/presets.hpp"
#include "erythro/core/error.hpp"
#include "erythro/core/units.hpp"
#include "erythro/energy/build_energy_model.hpp"
#include "erythro/io/run_json.hpp"
#include "erythro/mesh/generators.hpp"
#include "erythro/minimize/minimizer.hpp"

namespace erythro::python {
namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

struct Model {
  std::string preset;
  ModelParameters params;
  std::shared_ptr<Membrane> mesh;
  EnergyModel energy;

  Eigen::VectorXd positions(const std::optional<Array>& x) const {
    return x ? positions_from(*x, mesh->num_particles(), mesh->dim, "x") : mesh->positions;
  }
};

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

std::span<const double> cspan(const Eigen::VectorXd& v) { return {v.data(), static_cast<std::size_t>(v.size())}; }
std::span<double> mspan(Eigen::VectorXd& v) { return {v.data(), static_cast<std::size_t>(v.size())}; }

py::dict summary_dict(const MinimizerSummary& s, const EnergyModel& e) {
  py::dict d = from_json(minimizer_summary_json(s).dump());
  d["minimizer"] = to_string(s.kind);
  d["converged"] = s.converged();
  d["factorisations"] = s.factorisations;
  py::dict terms;
  for (std::size_t t = 0; t < e.num_terms() && t < s.term_energy.size(); ++t)
    terms[py::str(std::string(e.term(t).name()))] = s.term_energy[t] / units::J;
  d["term_energy_J"] = terms;
  return d;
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
          [](const Model& a, const std::optional<Array>& x) {
            const Eigen::VectorXd p = a.positions(x);
            py::gil_scoped_release release;
            return a.energy.evaluate(cspan(p), {});
          },
          py::arg("x") = py::none(), "Total energy at x (default: the mesh's positions), pN*um.")
      .def(
          "gradient",
          [](const Model& a, const std::optional<Array>& x) {
            const Eigen::VectorXd p = a.positions(x);
            Eigen::VectorXd g(p.size());
            {
              py::gil_scoped_release release;
              a.energy.evaluate(cspan(p), mspan(g));
            }
            return to_array(g, a.mesh->dim);
          },
          py::arg("x") = py::none(), "dE/dx at x, pN, (N, dim) (minus the forces on the particles).")
      .def(
          "energy_and_gradient",
          [](const Model& a, const std::optional<Array>& x) {
            const Eigen::VectorXd p = a.positions(x);
            Eigen::VectorXd g(p.size());
            double e = 0;
            {
              py::gil_scoped_release release;
              e = a.energy.evaluate(cspan(p), mspan(g));
            }
            return py::make_tuple(e, to_array(g, a.mesh->dim));
          },
          py::arg("x") = py::none(), "(energy pN*um, gradient pN (N, dim)) in one evaluation.")
      .def(
          "term_energies",
          [](const Model& a, const std::optional<Array>& x) {
            const Eigen::VectorXd p = a.positions(x);
            std::vector<double> per(a.energy.num_terms());
            a.energy.evaluate(cspan(p), {}, per);
            py::dict d;
            for (std::size_t t = 0; t < per.size(); ++t) d[py::str(std::string(a.energy.term(t).name()))] = per[t];
            return d;
          },
          py::arg("x") = py::none(), "Each term's energy at x, pN*um, by term name.")
      .def(
          "max_force",
          [](const Model& a, const std::optional<Array>& x) {
            const Eigen::VectorXd p = a.positions(x);
            Eigen::VectorXd g(p.size());
            a.energy.evaluate(cspan(p), mspan(g));
            return a.energy.max_particle_force(cspan(g));
          },
          py::arg("x") = py::none(), "Largest particle force |dE/dx_i| at x, pN.")
      .def("__repr__", [](const Model& a) {
        return "<erythro.Model preset " + a.preset + ", " + std::to_string(a.mesh->dim) + "D, N=" +
               std::to_string(a.mesh->num_particles()) + ">";
      });

  m.def(
      "minimize",
      [](const Model& a, const std::optional<Array>& x, const std::string& minimizer, double force_tolerance,
         long max_iterations, long max_evaluations, double max_wall_s, const py::object& callback, long callback_every,
         int lbfgs_memory) {
        MinimizerOptions o;
        o.force_tolerance = force_tolerance;
        if (max_iterations > 0) o.max_iterations = max_iterations;
        if (max_evaluations > 0) o.max_evaluations = max_evaluations;
        o.max_wall_s = max_wall_s;
        o.callback_every = callback_every;
        if (lbfgs_memory > 0) o.lbfgs_memory = lbfgs_memory;
        const MinimizerKind kind = parse_minimizer(minimizer, "minimizer");
        std::optional<py::error_already_set> raised;
        const int dim = a.mesh->dim;
        if (!callback.is_none()) {
          if (!PyCallable_Check(callback.ptr()))
            throw InputError("callback", py::str(py::repr(callback)).cast<std::string>(), "a callable taking one dict, or None");
          o.callback = [&callback, &raised, dim](const MinimizerProgress& p) {
            py::gil_scoped_acquire acquire;
            try {
              py::dict d;
              d["iteration"] = p.iteration;
              d["evaluations"] = p.evaluations;
              d["energy"] = p.energy;
              d["max_force_pN"] = p.max_force;
              d["force_tolerance_pN"] = p.force_tolerance;
              Eigen::VectorXd xv = Eigen::Map<const Eigen::VectorXd>(p.x.data(), static_cast<Eigen::Index>(p.x.size()));
              d["x"] = to_array(xv, dim);
              const py::object r = callback(d);
              return r.is_none() || r.cast<bool>();
            } catch (py::error_already_set& e) {
              raised = std::move(e);
              return false;
            }
          };
        }
        o.validate();
        Eigen::VectorXd p = a.positions(x);
        InterruptGuard guard;
        MinimizerSummary s;
        {
          py::gil_scoped_release release;
          s = erythro::minimize(kind, a.energy, p, o);
        }
        if (raised) throw std::move(*raised);
        guard.throw_if_interrupted();
        return py::make_tuple(to_array(p, dim), summary_dict(s, a.energy));
      },
      py::arg("model"), py::arg("x") = py::none(), py::arg("minimizer") = "lbfgs", py::arg("force_tolerance") = 1e-6,
      py::arg("max_iterations") = 0, py::arg("max_evaluations") = 0, py::arg("max_wall_s") = 0.0,
      py::arg("callback") = py::none(), py::arg("callback_every") = 200, py::arg("lbfgs_memory") = 0,
      "Minimises the model's energy from x (default: the mesh's positions); returns (x, summary). The callback gets a "
      "dict (iteration, evaluations, energy [pN*um], max_force_pN, force_tolerance_pN, x) every callback_every "
      "iterations and stops the run by returning False. Ctrl-C stops it too (KeyboardInterrupt).");
}

}  // namespace erythro::python
