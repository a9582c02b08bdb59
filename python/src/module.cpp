// The compiled part of the `erythro` Python package (python/erythro/__init__.py wraps it).
#include <signal.h>

#include <cmath>

#include <nlohmann/json.hpp>

#include "bindings.hpp"
#include "erythro/core/error.hpp"
#include "erythro/core/interrupt.hpp"
#include "erythro/core/parallel.hpp"

namespace erythro::python {

Eigen::VectorXd positions_from(const py::handle& value, int n, int dim, const std::string& field) {
  using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;
  const Array a = Array::ensure(value);
  if (!a) {
    PyErr_Clear();
    const std::string type = py::str(py::type::handle_of(value).attr("__name__")).cast<std::string>();
    throw InputError(field, "a " + type + " that is no array of numbers",
                     "positions in um: a float64 array of shape (N, dim) = (" + std::to_string(n) + ", " +
                         std::to_string(dim) + ")");
  }
  const bool ok = (a.ndim() == 2 && a.shape(0) == n && a.shape(1) == dim) || (a.ndim() == 1 && a.shape(0) == dim * n);
  if (!ok) {
    std::string shape = "(";
    for (py::ssize_t k = 0; k < a.ndim(); ++k) shape += (k ? ", " : "") + std::to_string(a.shape(k));
    shape += a.ndim() == 1 ? ",)" : ")";
    throw InputError(field, "an array of shape " + shape,
                     "an array of shape (N, dim) = (" + std::to_string(n) + ", " + std::to_string(dim) + ") or (" +
                         std::to_string(dim * n) + ",), in um");
  }
  Eigen::VectorXd x(dim * n);
  const double* p = a.data();
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    if (!std::isfinite(p[i]))
      throw InputError(field, "an array with " + std::string(std::isnan(p[i]) ? "NaN" : "an infinity") + " at particle " +
                                  std::to_string(i / dim),
                       "finite positions in um");
    x[i] = p[i];
  }
  return x;
}

py::array_t<double> to_array(const Eigen::VectorXd& v, int dim) {
  const auto n = static_cast<py::ssize_t>(v.size() / dim);
  py::array_t<double> out({n, static_cast<py::ssize_t>(dim)});
  std::copy(v.data(), v.data() + v.size(), out.mutable_data());
  return out;
}

py::object from_json(const std::string& text) { return py::module_::import("json").attr("loads")(text); }

struct InterruptGuard::Saved {
  struct sigaction previous {};
};

namespace {
extern "C" void on_sigint(int) { request_interrupt(); }
}  // namespace

InterruptGuard::InterruptGuard() {
  clear_interrupt();
  const py::object threading = py::module_::import("threading");
  if (!threading.attr("current_thread")().is(threading.attr("main_thread")())) return;
  saved_ = new Saved;
  struct sigaction sa {};
  sa.sa_handler = on_sigint;
  sa.sa_flags = SA_RESTART;  // the computation's file writes are not cut short by the signal
  sigemptyset(&sa.sa_mask);
  installed_ = sigaction(SIGINT, &sa, &saved_->previous) == 0;
}

InterruptGuard::~InterruptGuard() {
  if (installed_) sigaction(SIGINT, &saved_->previous, nullptr);
  delete saved_;
}

void InterruptGuard::throw_if_interrupted() const {
  if (!interrupt_requested()) return;
  clear_interrupt();
  PyErr_SetNone(PyExc_KeyboardInterrupt);
  throw py::error_already_set();
}

}  // namespace erythro::python

PYBIND11_MODULE(_erythro, m) {
  using namespace erythro::python;
  m.doc() = "erythro's compiled core (use the erythro package, which wraps it)";
  m.attr("__version__") = ERYTHRO_VERSION;
  bind_errors(m);
  bind_presets(m);
  bind_mesh(m);
  bind_model(m);
  bind_minimize(m);
  bind_analysis(m);
  bind_results(m);
  bind_commands(m);
  m.def("set_threads", &erythro::set_num_threads, py::arg("n"),
        "Threads of every later energy evaluation in this process (1..1024); results are identical for any number.");
  m.def("threads", &erythro::num_threads, "Threads an energy evaluation uses now.");
}
