#pragma once
// The Python module _erythro (pybind11): one bind_* function per part of the library, each in its
// own file. Conversions shared by them live here. Array conventions: positions are float64 numpy
// arrays of shape (N, dim) in um (a flat (dim*N,) array is accepted too); gradients (N, dim) in pN;
// energies in pN*um (1e-18 J); triangles int32 (T, 3).
#include <string>
#include <vector>

#include <Eigen/Core>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "erythro/config/model_parameters.hpp"

namespace erythro::python {

namespace py = pybind11;

void bind_errors(py::module_& m);
void bind_presets(py::module_& m);
void bind_mesh(py::module_& m);
void bind_model(py::module_& m);
void bind_minimize(py::module_& m);
void bind_analysis(py::module_& m);
void bind_results(py::module_& m);
void bind_commands(py::module_& m);

// Positions from a Python value (a numpy array, or anything numpy turns into float64): shape
// (n, dim) or (dim * n,), finite; InputError naming `field` otherwise (strings, None inside, a
// wrong shape, NaN).
Eigen::VectorXd positions_from(const py::handle& value, int n, int dim, const std::string& field);
// A flat size dim*n vector as a new (n, dim) float64 array.
py::array_t<double> to_array(const Eigen::VectorXd& v, int dim);
// A preset's parameters with the CLI's overrides applied, as `erythro rest --preset P --n N --set
// KEY=VALUE ... --scale KEY=FACTOR ... --coefficients MODE` reads them (n 0: the preset's).
ModelParameters model_parameters(const std::string& preset, int n, const std::vector<std::string>& sets,
                                 const std::vector<std::string>& scales, const std::string& coefficients);
// A length given as a number (um) or a string with its unit ("3.3um", "200 nm").
double length_um(const py::handle& value, const std::string& field);
// A JSON text as Python objects (json.loads).
py::object from_json(const std::string& text);

// While it lives, SIGINT (Ctrl-C, a notebook's interrupt) asks the computation to stop
// (core/interrupt.hpp) instead of waiting for Python's handler, which cannot run while C++ holds
// the thread; installed only on Python's main thread. After the computation, throw_if_interrupted()
// raises KeyboardInterrupt when that happened.
class InterruptGuard {
 public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;
  void throw_if_interrupted() const;

 private:
  bool installed_ = false;
  struct Saved;
  Saved* saved_ = nullptr;
};

}  // namespace erythro::python
