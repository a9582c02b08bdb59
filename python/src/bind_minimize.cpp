// The minimisers from Python: options, a summary, a per-iteration callback that can stop the run,
// Ctrl-C.
#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include <optional>

#include "bindings.hpp"
#include "model.hpp"
#include "erythro/core/error.hpp"
#include "erythro/core/units.hpp"
#include "erythro/io/run_json.hpp"
#include "erythro/minimize/minimizer.hpp"

namespace erythro::python {
namespace {

py::dict summary_dict(const MinimizerSummary& s, const Model& model) {
  py::dict d = from_json(minimizer_summary_json(s).dump());
  d["minimizer"] = to_string(s.kind);
  d["converged"] = s.converged();
  d["factorisations"] = s.factorisations;
  d["term_energy_J"] = model.by_term(s.term_energy, 1.0 / units::J);
  return d;
}

}  // namespace

void bind_minimize(py::module_& m) {
  m.def(
      "minimize",
      [](const Model& a, const py::object& x, const std::string& minimizer, double force_tolerance,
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
        return py::make_tuple(to_array(p, dim), summary_dict(s, a));
      },
      py::arg("model"), py::arg("x") = py::none(), py::arg("minimizer") = "lbfgs", py::arg("force_tolerance") = 1e-6,
      py::arg("max_iterations") = 0, py::arg("max_evaluations") = 0, py::arg("max_wall_s") = 0.0,
      py::arg("callback") = py::none(), py::arg("callback_every") = 200, py::arg("lbfgs_memory") = 0,
      "Minimises the model's energy from x (default: the mesh's positions); returns (x, summary). The callback gets a "
      "dict (iteration, evaluations, energy [pN*um], max_force_pN, force_tolerance_pN, x) every callback_every "
      "iterations and stops the run by returning False. Ctrl-C stops it too (KeyboardInterrupt).");
}

}  // namespace erythro::python
