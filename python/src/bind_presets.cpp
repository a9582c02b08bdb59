// Presets (the thesis's named parameter sets), model parameters and physical moduli.
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "erythro/analysis/physical_moduli.hpp"
#include "erythro/analysis/physical_moduli_json.hpp"
#include "erythro/config/case_file.hpp"
#include "erythro/config/presets.hpp"
#include "erythro/io/run_json.hpp"

namespace erythro::python {

ModelParameters model_parameters(const std::string& preset, int n, const std::vector<std::string>& sets,
                                 const std::vector<std::string>& scales, const std::string& coefficients) {
  const Preset& p = find_preset(preset);
  ModelOverrides ov;
  if (n != 0) ov.n = n;
  if (!coefficients.empty()) ov.mode = parse_coefficient_mode(coefficients, "coefficients");
  for (const std::string& s : sets) parse_model_setting(s, p.params.dim, ov);
  ModelParameters params = apply_overrides(p.params, ov);
  for (const std::string& s : scales) scale_coefficient(params, s);
  return params;
}

namespace {

py::dict preset_dict(const Preset& p) {
  py::dict d;
  d["name"] = p.name;
  d["title"] = p.title;
  d["provenance"] = p.provenance;
  d["notes"] = p.notes;
  d["dim"] = p.params.dim;
  d["n"] = p.params.n;
  d["start"] = p.start.label();
  d["expected_shape"] = p.expected_shape ? py::object(py::str(p.expected_shape->text())) : py::object(py::none());
  d["model"] = from_json(model_parameters_json(p.params).dump());
  d["physical_moduli"] = from_json(physical_moduli_json(physical_moduli(p.params)).dump());
  if (p.fit) {
    const PresetFit& f = *p.fit;
    py::dict fit;
    fit["calibration"] = f.calibration;
    fit["erythro_version"] = f.erythro_version;
    fit["n"] = f.n;
    fit["checked_at"] = f.checked_at;
    fit["chi2_per_dof"] = f.chi2_per_dof;
    fit["residuals"] = f.residuals;
    fit["held_back"] = f.held_back;
    fit["uncertainties"] = f.uncertainties;
    fit["correlation"] = f.correlation;
    fit["wall_s"] = f.wall_s;
    fit["machine"] = f.machine;
    d["fit"] = fit;
  } else {
    d["fit"] = py::none();
  }
  return d;
}

}  // namespace

void bind_presets(py::module_& m) {
  m.def(
      "preset_names",
      [] {
        std::vector<std::string> out;
        for (const Preset& p : builtin_presets()) out.push_back(p.name);
        return out;
      },
      "Names of the built-in parameter sets (the thesis's tables), in order.");
  m.def(
      "preset", [](const std::string& name) { return preset_dict(find_preset(name)); }, py::arg("name"),
      "One preset as a dict: name, title, provenance, notes, dim, n, start, expected_shape, model (its parameters "
      "with units, as summary.json's 'model' block), physical_moduli (at its table's N) and fit (erythro's fitted "
      "sets: the calibration file, erythro version, N, chi2/dof, residuals, held-back checks, uncertainties, "
      "correlation, wall time; None for a published set).");
  m.def(
      "model_parameters",
      [](const std::string& preset, int n, const std::vector<std::string>& sets, const std::vector<std::string>& scales,
         const std::string& coefficients) {
        return from_json(model_parameters_json(model_parameters(preset, n, sets, scales, coefficients)).dump());
      },
      py::arg("preset"), py::arg("n") = 0, py::arg("set") = std::vector<std::string>{},
      py::arg("scale") = std::vector<std::string>{}, py::arg("coefficients") = "",
      "A preset's parameters with overrides (set: 'KEY=VALUE' with units, scale: 'KEY=FACTOR'), as a dict with units.");
  m.def(
      "moduli",
      [](const std::string& preset, int n, const std::vector<std::string>& sets, const std::vector<std::string>& scales,
         const std::string& coefficients) {
        const ModelParameters p = model_parameters(preset, n, sets, scales, coefficients);
        return from_json(physical_moduli_json(physical_moduli(p)).dump());
      },
      py::arg("preset"), py::arg("n") = 0, py::arg("set") = std::vector<std::string>{},
      py::arg("scale") = std::vector<std::string>{}, py::arg("coefficients") = "",
      "The physical moduli (shear, area, bending, volume; with units) of a preset's parameters with overrides, on the "
      "initial sphere or circle of its N.");
}

}  // namespace erythro::python
