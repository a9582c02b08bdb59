// A study's results database (erythro sweep / calibrate), read-only: its cases as rows.
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "erythro/study/results_database.hpp"
#include "erythro/study/results_export.hpp"

namespace erythro::python {

void bind_results(py::module_& m) {
  m.def(
      "read_cases",
      [](const std::string& path, bool with_curves) {
        const ResultsDatabase db(path, ResultsDatabase::Mode::ReadOnly);
        py::list rows;
        for (const CaseRecord& c : db.cases(with_curves)) {
          py::dict r;
          r["hash"] = c.hash;
          r["position"] = c.position;
          r["label"] = c.label;
          r["scenario"] = c.scenario;
          r["status"] = to_string(c.status);
          r["exit_code"] = c.exit_code;
          r["message"] = c.message;
          r["inputs"] = from_json(c.inputs_json.empty() ? "{}" : c.inputs_json);
          r["args"] = from_json(c.args_json.empty() ? "[]" : c.args_json);
          r["summary"] = c.summary_json.empty() ? py::object(py::none()) : from_json(c.summary_json);
          r["erythro_version"] = c.erythro_version;
          r["wall_s"] = c.wall_s;
          r["worker"] = c.worker;
          if (with_curves) r["curves"] = c.curves;
          rows.append(r);
        }
        return rows;
      },
      py::arg("path"), py::arg("with_curves") = false,
      "The stored cases of a study database, in the study's order (curves: file name -> CSV text).");
  m.def(
      "results_csv",
      [](const std::string& path, const std::vector<std::string>& columns) {
        const ResultsDatabase db(path, ResultsDatabase::Mode::ReadOnly);
        return results_csv(db, columns);
      },
      py::arg("path"), py::arg("columns") = std::vector<std::string>{},
      "The table `erythro results` prints: one CSV row per case (inputs, summary numbers, wall_s, worker, message).");
}

}  // namespace erythro::python
