// erythro's errors as Python exceptions: Error (RuntimeError), InputError (Error and ValueError,
// with .field, .value and .allowed) and MeshError (Error).
#include "bindings.hpp"
#include "erythro/core/error.hpp"

namespace erythro::python {

void bind_errors(py::module_& m) {
  static py::handle error = PyErr_NewExceptionWithDoc("erythro.Error", "An error erythro raises on purpose; the message is meant for a user.",
                                                      PyExc_RuntimeError, nullptr);
  py::tuple input_bases = py::make_tuple(error, py::handle(PyExc_ValueError));
  static py::handle input = PyErr_NewExceptionWithDoc(
      "erythro.InputError", "A bad input value: .field names it, .value is what was given, .allowed says what is allowed.",
      input_bases.ptr(), nullptr);
  static py::handle mesh = PyErr_NewExceptionWithDoc(
      "erythro.MeshError", "A mesh erythro cannot use (open, non-manifold, inconsistently oriented, ...).", error.ptr(), nullptr);
  m.attr("Error") = error;
  m.attr("InputError") = input;
  m.attr("MeshError") = mesh;
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      py::object exc = py::reinterpret_borrow<py::object>(input)(e.what());
      exc.attr("field") = e.field();
      exc.attr("value") = e.value();
      exc.attr("allowed") = e.allowed();
      PyErr_SetObject(input.ptr(), exc.ptr());
    } catch (const MeshError& e) {
      PyErr_SetString(mesh.ptr(), e.what());
    } catch (const Error& e) {
      PyErr_SetString(error.ptr(), e.what());
    }
  });
}

}  // namespace erythro::python
