#pragma once
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "erythro/scenario/adhesion.hpp"
#include "erythro/scenario/indent.hpp"
#include "erythro/scenario/rest.hpp"

namespace erythro {

// Everything an indentation run's files record.
struct IndentRecord {
  std::string preset;
  const ModelParameters& params;
  const RestResult& rest;
  const AdhesionOptions& adhesion;
  const AdheredState& cell;
  const IndentOptions& options;
  const IndentResult& result;
};

// The reference force curve of the experiment (thesis Sec. 4.2.4): Eq. 4.1 with E = 7.57 kPa,
// R = 2.5 um (the 5 um bead), h = 2.1 um (mean adhered height). Force pN at depth um.
double reference_indentation_force(double depth_um);

// The run's inputs (report.html's settings table).
nlohmann::ordered_json indent_settings_json(const IndentRecord& record);

// The summary as JSON (what summary.json holds).
std::string indent_summary_json(const IndentRecord& record);

// Writes curve.csv, summary.json, adhered_section.csv, the figures force_depth, adhered_section,
// energy_depth, rest_profile and rest_energy (.svg and .png), report.html, adhered.vtp,
// shapes/depth_<nm>.vtp and shapes.pvd into dir (created); atomically, summary.json last.
void write_indent_outputs(const IndentRecord& record, const std::filesystem::path& dir);

}  // namespace erythro
