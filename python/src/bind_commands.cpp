// The CLI's commands run in-process (apps/run_cli.hpp): the Python scenarios' keyword arguments
// are the command's flags, so they mean exactly what the flags do.
#include <pybind11/stl.h>

#include <mutex>
#include <optional>

#include "bindings.hpp"
#include "run_cli.hpp"

namespace erythro::python {

void bind_commands(py::module_& m) {
  m.def(
      "run_command",
      [](const std::vector<std::string>& args, const py::object& on_message, bool progress) {
        static std::mutex one_at_a_time;  // the routed console is the process's
        std::optional<py::error_already_set> raised;
        std::string out;
        cli::Console console;
        console.progress = progress;
        console.out = [&out](std::string_view text) { out.append(text); };
        if (!on_message.is_none())
          console.err = [&on_message, &raised](std::string_view text) {
            py::gil_scoped_acquire acquire;
            if (raised) return;
            try {
              on_message(py::str(text.data(), text.size()));
            } catch (py::error_already_set& e) {
              raised = std::move(e);
            }
          };
        else
          console.err = [](std::string_view) {};
        InterruptGuard guard;
        int rc = 0;
        {
          py::gil_scoped_release release;
          const std::lock_guard<std::mutex> lock(one_at_a_time);
          rc = cli::run_command(args, console);
        }
        if (raised) throw std::move(*raised);
        guard.throw_if_interrupted();
        return py::make_tuple(rc, out);
      },
      py::arg("args"), py::arg("on_message") = py::none(), py::arg("progress") = false,
      "Runs one erythro command in-process (args without the program name); returns (exit code, stdout text). "
      "on_message(text) receives what the command writes to stderr.");
  m.def(
      "command_options",
      [](const std::string& command) {
        py::list out;
        for (const cli::CommandOption& o : cli::command_options(command)) {
          py::dict d;
          d["name"] = o.name;
          d["description"] = o.description;
          d["takes_value"] = o.takes_value;
          d["repeatable"] = o.repeatable;
          out.append(d);
        }
        return out;
      },
      py::arg("command"), "The options of a command: name (the long flag), description, takes_value, repeatable.");
  m.def("command_help", &cli::command_help, py::arg("command"), "The command's --help text.");
}

}  // namespace erythro::python
