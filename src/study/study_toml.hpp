#pragma once
// Private to src/study: the study file's readers of parameters, shared with the calibration file.
#include <string>
#include <utility>
#include <vector>

#include "../config/toml_document.hpp"
#include "erythro/study/study_spec.hpp"

namespace erythro::study_detail {

// Refuses (InputError naming field) a parameter that is not an option of scenario's command.
void check_parameter(const std::string& scenario, const std::string& key, const std::string& field,
                     const OptionValidator& validator);
// One value of parameter `key` from a TOML scalar, boolean (flag) or array (multi-value option).
StudyValue value_of(const config_detail::TomlNode& node, const std::string& key, const std::string& field);
// A number with an optional unit: a TOML number, or a string "1e-6 N/m" -> (1e-6, "N/m").
std::pair<double, std::string> number_and_unit(const config_detail::TomlNode& node, const std::string& field);
// The values of a range table {from, to, count, spacing} or {values = [...]}.
std::vector<StudyValue> range_values(const config_detail::TomlNode& table, const std::string& field);

}  // namespace erythro::study_detail
