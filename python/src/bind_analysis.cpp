// Hertz-family fits of force-depth curves given as arrays (a measured AFM curve or a run's).
#include <pybind11/stl.h>

#include <cmath>

#include "bindings.hpp"
#include "erythro/analysis/hertz.hpp"
#include "erythro/core/error.hpp"

namespace erythro::python {
namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

std::vector<double> vector_from(const Array& a, const std::string& field) {
  if (a.ndim() != 1) throw InputError(field, "an array of " + std::to_string(a.ndim()) + " dimensions", "a 1-D array");
  return {a.data(), a.data() + a.shape(0)};
}

HertzGeometry geometry(double radius_um, double height_um, double half_angle_deg, double nu) {
  HertzGeometry g;
  g.radius_um = radius_um;
  g.height_um = height_um;
  g.half_angle_deg = half_angle_deg;
  g.nu = nu;
  return g;
}

}  // namespace

void bind_analysis(py::module_& m) {
  m.def(
      "hertz_models",
      [] {
        std::vector<std::string> out;
        for (HertzModel h : all_hertz_models()) out.push_back(to_string(h));
        return out;
      },
      "Names of the Hertz-family models (thesis Table 2.3, Ch. 5).");
  m.def(
      "hertz_fit",
      [](const std::string& model, const Array& depth_um, const Array& force_pN, double radius_um, double height_um,
         double half_angle_deg, double nu, double depth_min_um, double depth_max_um) {
        const HertzModel h = parse_hertz_model(model, "model");
        const std::vector<double> d = vector_from(depth_um, "depth_um"), f = vector_from(force_pN, "force_pN");
        if (d.size() != f.size())
          throw InputError("force_pN", "an array of " + std::to_string(f.size()) + " values",
                           "as many forces as depths (" + std::to_string(d.size()) + ")");
        const HertzGeometry g = geometry(radius_um, height_um, half_angle_deg, nu);
        g.validate(h);
        const HertzFit r = fit_hertz(h, g, d, f, depth_min_um, depth_max_um);
        py::dict out;
        out["model"] = to_string(r.model);
        out["E_Pa"] = r.youngs_modulus;
        out["E_kPa"] = r.youngs_modulus / 1e3;
        out["rms_pN"] = r.rms_pN;
        out["rms_relative"] = r.rms_relative;
        out["points"] = r.points;
        out["depth_min_um"] = r.depth_min_um;
        out["depth_max_um"] = r.depth_max_um;
        out["radius_um"] = g.radius_um;
        out["height_um"] = g.height_um;
        out["half_angle_deg"] = g.half_angle_deg;
        out["nu"] = g.nu;
        return out;
      },
      py::arg("model"), py::arg("depth_um"), py::arg("force_pN"), py::arg("radius_um") = 0.0, py::arg("height_um") = 0.0,
      py::arg("half_angle_deg") = 0.0, py::arg("nu") = 0.5, py::arg("depth_min_um") = 0.0,
      py::arg("depth_max_um") = 1e300,
      "Least-squares Young's modulus of one Hertz-family model (E in Pa = pN/um^2) over the points with depth_min_um "
      "<= depth <= depth_max_um.");
  m.def(
      "hertz_force",
      [](const std::string& model, const Array& depth_um, double youngs_modulus_Pa, double radius_um, double height_um,
         double half_angle_deg, double nu) {
        const HertzModel h = parse_hertz_model(model, "model");
        const HertzGeometry g = geometry(radius_um, height_um, half_angle_deg, nu);
        g.validate(h);
        if (!std::isfinite(youngs_modulus_Pa)) throw InputError("E_Pa", std::to_string(youngs_modulus_Pa), "a finite modulus in Pa");
        const std::vector<double> d = vector_from(depth_um, "depth_um");
        py::array_t<double> out(static_cast<py::ssize_t>(d.size()));
        for (std::size_t i = 0; i < d.size(); ++i) {
          if (!(d[i] >= 0) || !std::isfinite(d[i]))
            throw InputError("depth_um", std::to_string(d[i]) + " um at row " + std::to_string(i), "finite depths >= 0");
          out.mutable_data()[i] = hertz_force(h, g, youngs_modulus_Pa, d[i]);
        }
        return out;
      },
      py::arg("model"), py::arg("depth_um"), py::arg("E_Pa"), py::arg("radius_um") = 0.0, py::arg("height_um") = 0.0,
      py::arg("half_angle_deg") = 0.0, py::arg("nu") = 0.5, "The model's force (pN) at the depths (um) for E in Pa.");
}

}  // namespace erythro::python
