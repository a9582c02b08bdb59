#include "erythro/study/results_export.hpp"

#include <set>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "erythro/config/scenario_registry.hpp"
#include "erythro/io/atomic_file.hpp"

namespace erythro {
namespace {

std::string cell(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string input_text(const nlohmann::json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  if (v.is_array()) {
    std::string s;
    for (const auto& x : v) {
      if (!s.empty()) s += ' ';
      s += input_text(x);
    }
    return s;
  }
  return v.dump();
}

}  // namespace

std::vector<std::string> headline_columns(const std::string& scenario) {
  const ScenarioInfo* s = find_scenario(scenario);
  return (s != nullptr ? *s : scenario_registry().front()).headline_columns;
}

std::string results_csv(const ResultsDatabase& db, const std::vector<std::string>& columns) {
  const std::vector<CaseRecord> cases = db.cases();
  const auto scalars = db.scalars();
  std::vector<std::string> inputs;
  std::set<std::string> seen_inputs;
  for (const CaseRecord& c : cases) {
    const nlohmann::json in = nlohmann::json::parse(c.inputs_json);  // kept alive while iterated
    for (const auto& [k, v] : in.items())
      if (seen_inputs.insert(k).second) inputs.push_back(k);
  }
  std::vector<std::string> keys = columns;
  if (keys.empty()) {
    std::set<std::string> all;
    for (const auto& [h, m] : scalars)
      for (const auto& [k, v] : m) all.insert(k);
    keys.assign(all.begin(), all.end());
  }
  std::string out = "position,hash,status,exit_code,label";
  for (const std::string& k : inputs) out += fmt::format(",{}", cell(fmt::format("in:{}", k)));
  for (const std::string& k : keys) out += fmt::format(",{}", cell(k));
  out += ",wall_s,worker,message\n";
  for (const CaseRecord& c : cases) {
    out += fmt::format("{},{},{},{},{}", c.position, c.hash, to_string(c.status), c.exit_code, cell(c.label));
    const nlohmann::json in = nlohmann::json::parse(c.inputs_json);
    for (const std::string& k : inputs) out += fmt::format(",{}", in.contains(k) ? cell(input_text(in[k])) : std::string());
    const auto it = scalars.find(c.hash);
    for (const std::string& k : keys) {
      out += ",";
      if (it != scalars.end())
        if (const auto v = it->second.find(k); v != it->second.end()) out += fmt::format("{:.17g}", v->second);
    }
    out += fmt::format(",{:.3f},{},{}\n", c.wall_s, cell(c.worker), cell(c.message));
  }
  return out;
}

int export_curves(const ResultsDatabase& db, const std::filesystem::path& dir) {
  int n = 0;
  for (const CaseRecord& c : db.cases(true))
    for (const auto& [name, csv] : c.curves) {
      write_file_atomic(dir / c.hash / name, csv);
      ++n;
    }
  return n;
}

}  // namespace erythro
