#include "erythro/study/study_spec.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "../config/model_keys.hpp"
#include "../io/read_text_file.hpp"
#include "erythro/config/case_file.hpp"
#include "erythro/config/scenario_registry.hpp"
#include "study_toml.hpp"
#include "erythro/core/error.hpp"
#include "erythro/core/limits.hpp"

namespace erythro {
namespace {

using config_detail::TomlNode;

// The scenarios a study may run: every scenario of the registry.
const std::vector<std::string> kScenarios = scenario_names();
// Options the sweep itself gives (or that would defeat it).
const std::vector<std::string> kReserved = {"out", "quiet", "help", "version"};
const std::vector<std::string> kFamilies = {"set", "scale", "morphology"};

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

// A scalar TOML value as an option argument: strings as written, numbers as TOML writes them.
std::string scalar_text(const TomlNode& node, const std::string& field) {
  switch (node.type) {
    case TomlNode::Type::String:
    case TomlNode::Type::Integer:
    case TomlNode::Type::Float:
      return node.text;
    default:
      throw InputError(field, node.text, fmt::format("a string or a number; {} was given", node.type_name()));
  }
}

// The KEY=VALUE families become one argument "KEY=VALUE" after their flag.
bool is_family(std::string_view key, std::string* family, std::string* sub) {
  const std::size_t dot = key.find('.');
  if (dot == std::string_view::npos) return false;
  *family = std::string(key.substr(0, dot));
  *sub = std::string(key.substr(dot + 1));
  return true;
}

}  // namespace

namespace study_detail {
// One value of a parameter from a TOML scalar, boolean (flags) or array (multi-value options).
StudyValue value_of(const TomlNode& node, const std::string& key, const std::string& field) {
  std::string family, sub;
  const bool fam = is_family(key, &family, &sub);
  if (node.type == TomlNode::Type::Boolean) {
    if (fam) throw InputError(field, node.text, "a value (string or number) for --" + family + " " + sub + "=VALUE");
    return node.text == "true" ? StudyValue{{""}} : StudyValue{};  // {""}: the flag alone; {}: left out
  }
  if (node.type == TomlNode::Type::Array) {
    if (fam) throw InputError(field, "(an array)", "one value for --" + family + " " + sub + "=VALUE");
    if (node.members.empty()) throw InputError(field, "[]", "at least one value for a multi-value option");
    StudyValue v;
    for (const TomlNode& m : node.members) v.args.push_back(scalar_text(m, field));
    return v;
  }
  return StudyValue{{scalar_text(node, field)}};
}

// A number with an optional unit, "1e-6 N/m" -> (1e-6, "N/m").
std::pair<double, std::string> number_and_unit(const TomlNode& node, const std::string& field) {
  if (node.type == TomlNode::Type::Integer || node.type == TomlNode::Type::Float) {
    if (!std::isfinite(node.number)) throw InputError(field, node.text, "a finite number (nan and inf are no range end)");
    return {node.number, ""};
  }
  if (node.type != TomlNode::Type::String)
    throw InputError(field, node.text, fmt::format("a number, or a string \"<number> <unit>\"; {} was given", node.type_name()));
  const std::string& s = node.text;
  const char* begin = s.c_str();
  char* end = nullptr;
  const double v = std::strtod(begin, &end);
  if (end == begin || !std::isfinite(v))
    throw InputError(field, s, "a finite number, optionally followed by a unit, e.g. \"1e-6 N/m\"");
  std::string unit(end);
  unit.erase(0, unit.find_first_not_of(' '));
  unit.erase(unit.find_last_not_of(' ') + 1);
  return {v, unit};
}

std::vector<StudyValue> range_values(const TomlNode& table, const std::string& field) {
  const TomlNode* from = table.find("from");
  const TomlNode* to = table.find("to");
  const TomlNode* count = table.find("count");
  const TomlNode* spacing = table.find("spacing");
  for (const TomlNode& m : table.members)
    if (m.key != "from" && m.key != "to" && m.key != "count" && m.key != "spacing" && m.key != "values")
      throw InputError(field + "." + m.key, m.text, "unknown key of a range; allowed: from, to, count, spacing (or values = [...])");
  if (const TomlNode* values = table.find("values")) {
    if (from || to || count || spacing)
      throw InputError(field, "(values and a range)", "either values = [...] or from/to/count/spacing, not both");
    if (values->type != TomlNode::Type::Array) throw InputError(field + ".values", values->text, "an array of values");
    if (values->members.empty()) throw InputError(field + ".values", "[]", "a non-empty list: an empty list gives no cases");
    std::vector<StudyValue> out;
    for (const TomlNode& m : values->members) out.push_back(StudyValue{{scalar_text(m, field + ".values")}});
    return out;
  }
  if (!from || !to || !count)
    throw InputError(field, "(a table)", "a range needs from, to and count (and optionally spacing = \"linear\" | \"log\")");
  const auto [a, unit_a] = number_and_unit(*from, field + ".from");
  const auto [b, unit_b] = number_and_unit(*to, field + ".to");
  if (unit_a != unit_b)
    throw InputError(field + ".to", to->text, fmt::format("the unit of from (\"{}\"): one range, one unit", unit_a));
  if (count->type != TomlNode::Type::Integer)
    throw InputError(field + ".count", count->text, "a TOML integer >= 1");
  if (count->integer < 1)
    throw InputError(field + ".count", count->text, "at least 1: an empty range gives no cases");
  if (count->integer > 100000) throw InputError(field + ".count", count->text, "at most 100000 values per range");
  if (count->integer > 1 && a == b)
    throw InputError(field, fmt::format("from = to = {}", from->text), "distinct ends for count > 1 (the range is empty)");
  bool log = false;
  if (spacing) {
    const std::string s = config_detail::read_string(*spacing, field + ".spacing");
    if (s == "log") log = true;
    else if (s != "linear") throw InputError(field + ".spacing", s, "\"linear\" or \"log\"");
  }
  if (log && (a == 0 || b == 0 || (a < 0) != (b < 0)))
    throw InputError(field, fmt::format("from = {}, to = {}", from->text, to->text),
                     "a log range needs both ends of one sign and neither zero (it cannot pass through zero)");
  const auto n = static_cast<int>(count->integer);
  std::vector<StudyValue> out;
  for (int i = 0; i < n; ++i) {
    const double t = n == 1 ? 0.0 : static_cast<double>(i) / (n - 1);
    double v = log ? std::copysign(std::exp(std::log(std::abs(a)) + t * (std::log(std::abs(b)) - std::log(std::abs(a)))), a)
                   : a + t * (b - a);
    if (i == n - 1) v = b;  // the end exactly as written
    if (i == 0) v = a;
    const std::string num = fmt::format("{:.10g}", v);
    out.push_back(StudyValue{{unit_a.empty() ? num : num + " " + unit_a}});
  }
  return out;
}

// A set.KEY / scale.KEY / morphology.KEY value is read as the case will read it, so that a bad
// one (a bare number for a quantity with a unit, a factor that is no number) is refused with the
// study file, not as a failed case after the sweep began.
void check_family_value(const std::string& key, const StudyValue& value, const std::string& field) {
  std::string family, sub;
  if (!is_family(key, &family, &sub) || value.args.size() != 1) return;
  const std::string assignment = sub + "=" + value.args[0];
  auto refuse = [&](const InputError& e) {
    throw InputError(field, value.args[0], fmt::format("a value the case can read: {}", e.what()));
  };
  if (family == "set") {
    std::optional<InputError> last;
    for (int dim : {2, 3}) {
      const auto keys = config_detail::model_keys(dim);
      if (std::find(keys.begin(), keys.end(), sub) == keys.end()) continue;
      try {
        ModelOverrides ov;
        parse_model_setting(assignment, dim, ov);
        return;
      } catch (const InputError& e) {
        last = e;
      }
    }
    if (last) refuse(*last);
  } else if (family == "morphology") {
    try {
      MorphologySettings ms;
      parse_morphology_setting(assignment, ms);
    } catch (const InputError& e) {
      refuse(e);
    }
  } else if (family == "scale") {
    const char* begin = value.args[0].c_str();
    char* end = nullptr;
    const double f = std::strtod(begin, &end);
    if (end == begin || *end != '\0' || !std::isfinite(f) || !(f > 0))
      throw InputError(field, value.args[0], "a factor: a finite number > 0 (no unit), e.g. 0.5");
  }
}

void check_parameter(const std::string& scenario, const std::string& key, const std::string& field,
                     const OptionValidator& validator) {
  std::string family, sub;
  if (is_family(key, &family, &sub)) {
    if (std::find(kFamilies.begin(), kFamilies.end(), family) == kFamilies.end())
      throw InputError(field, key, "a parameter \"OPTION\" or \"FAMILY.KEY\" with FAMILY one of: " + join(kFamilies));
    if (sub.empty() || sub.find_first_of("= ") != std::string::npos)
      throw InputError(field, key, "FAMILY.KEY with a key such as k_B (no '=' or spaces)");
    if (validator && !validator(scenario, family))
      throw InputError(field, key, fmt::format("a parameter of {}: it has no --{}", scenario, family));
    // The KEY itself: a model key (set), a stiffness key (scale) or a [morphology] key, of either
    // dimension (the preset decides which; a key of the other dimension is refused by the case).
    std::vector<std::string> allowed;
    for (int dim : {2, 3}) {
      const std::vector<std::string_view> keys = family == "set"     ? config_detail::model_keys(dim)
                                                 : family == "scale" ? stiffness_keys(dim)
                                                                     : morphology_key_names();
      for (std::string_view k : keys)
        if (std::find(allowed.begin(), allowed.end(), k) == allowed.end()) allowed.emplace_back(k);
    }
    if (std::find(allowed.begin(), allowed.end(), sub) == allowed.end())
      throw InputError(field, key, fmt::format("{}.KEY with KEY one of: {}", family, join(allowed)));
    return;
  }
  if (std::find(kFamilies.begin(), kFamilies.end(), key) != kFamilies.end())
    throw InputError(field, key,
                     fmt::format("one parameter per key: \"{0}.KEY\" = VALUE (e.g. \"{0}.k_b\"), so that [fixed] and "
                                 "[vary] cannot both set it", key));
  if (std::find(kReserved.begin(), kReserved.end(), key) != kReserved.end())
    throw InputError(field, key, "not a study parameter: the sweep sets --out and --quiet of every case itself");
  if (key.empty() || key.front() == '-')
    throw InputError(field, key, "an option's name without its dashes, e.g. \"probe-diameter\"");
  if (validator && !validator(scenario, key))
    throw InputError(field, key,
                     fmt::format("an option of `erythro {}` (see `erythro {} --help`), or set.KEY / scale.KEY / "
                                 "morphology.KEY; unknown parameter",
                                 scenario, scenario));
}

}  // namespace study_detail

namespace {
using study_detail::check_parameter;
using study_detail::value_of;

// The command-line arguments of one parameter value.
void append_args(const std::string& key, const StudyValue& v, std::vector<std::string>& args) {
  std::string family, sub;
  if (is_family(key, &family, &sub)) {
    args.push_back("--" + family);
    args.push_back(sub + "=" + v.args.at(0));
    return;
  }
  if (v.args.empty()) return;  // a flag set to false
  args.push_back("--" + key);
  for (const std::string& a : v.args)
    if (!a.empty()) args.push_back(a);
}

std::string value_text(const StudyValue& v) {
  if (v.args.empty()) return "false";
  if (v.args.size() == 1 && v.args[0].empty()) return "true";
  std::string s;
  for (const std::string& a : v.args) s += (s.empty() ? "" : " ") + a;
  return s;
}

}  // namespace

const std::vector<std::string>& study_scenarios() { return kScenarios; }

std::vector<std::string> case_arguments(std::string_view scenario,
                                        const std::vector<std::pair<std::string, StudyValue>>& parameters) {
  std::vector<std::string> args{std::string(scenario)};
  for (const auto& [k, v] : parameters) append_args(k, v, args);
  return args;
}

std::string case_hash(std::string_view scenario, const std::vector<std::pair<std::string, StudyValue>>& parameters) {
  std::vector<std::pair<std::string, StudyValue>> sorted = parameters;
  std::stable_sort(sorted.begin(), sorted.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  std::uint64_t h = 14695981039346656037ull;  // FNV-1a offset basis
  auto feed = [&h](std::string_view s) {
    for (unsigned char c : s) {
      h ^= c;
      h *= 1099511628211ull;  // FNV prime
    }
  };
  feed("erythro-case-v1\x1e");
  feed(scenario);
  for (const auto& [k, v] : sorted) {
    feed("\x1e");
    feed(k);
    feed("\x1d");
    feed(std::to_string(v.args.size()));
    for (const std::string& a : v.args) {
      feed("\x1f");
      feed(a);
    }
  }
  return fmt::format("{:016x}", h);
}

std::filesystem::path StudySpec::runs_directory() const { return directory / (name + ".runs"); }

std::filesystem::path StudySpec::database_path() const {
  return database.is_absolute() ? database : directory / database;
}

std::vector<StudyCase> StudySpec::expand() const {
  std::vector<std::vector<std::pair<std::string, StudyValue>>> combos;
  if (combine == StudyCombine::Grid) {
    combos.emplace_back();
    for (const StudyParameter& p : varied) {
      std::vector<std::vector<std::pair<std::string, StudyValue>>> next;
      for (const auto& c : combos)
        for (const StudyValue& v : p.values) {
          auto d = c;
          d.emplace_back(p.key, v);
          next.push_back(std::move(d));
        }
      combos = std::move(next);
    }
  } else if (combine == StudyCombine::Zip) {
    const std::size_t n = varied.empty() ? 0 : varied.front().values.size();
    for (std::size_t i = 0; i < n; ++i) {
      std::vector<std::pair<std::string, StudyValue>> c;
      for (const StudyParameter& p : varied) c.emplace_back(p.key, p.values.at(i));
      combos.push_back(std::move(c));
    }
  } else {
    if (include_base) combos.emplace_back();  // the [fixed] case alone
    for (const StudyParameter& p : varied)
      for (const StudyValue& v : p.values) combos.push_back({{p.key, v}});
  }
  std::vector<StudyCase> cases;
  std::set<std::string> seen;
  for (const auto& combo : combos) {
    StudyCase c;
    for (const StudyParameter& p : fixed) c.parameters.emplace_back(p.key, p.values.front());
    for (const auto& kv : combo) c.parameters.push_back(kv);
    // A one-at-a-time case where the varied value equals the fixed base is the base case.
    c.hash = case_hash(scenario, c.parameters);
    if (!seen.insert(c.hash).second) continue;
    c.args = case_arguments(scenario, c.parameters);
    for (const auto& [k, v] : combo) c.label += (c.label.empty() ? "" : ", ") + k + "=" + value_text(v);
    if (combo.empty()) c.label = "base";
    cases.push_back(std::move(c));
  }
  return cases;
}

StudySpec parse_study_toml(std::string_view text, std::string_view source_name, const std::filesystem::path& directory,
                           const OptionValidator& validator) {
  const std::string source(source_name);
  const TomlNode doc = config_detail::parse_toml_document(text, source_name);
  StudySpec spec;
  spec.directory = directory;
  spec.source_text = std::string(text);
  spec.name = std::filesystem::path(source).stem().string();
  for (const TomlNode& t : doc.members)
    if (t.key != "study" && t.key != "fixed" && t.key != "vary")
      throw InputError(source + ": " + t.key, t.text, "unknown table; allowed: [study], [fixed], [vary]");
  const TomlNode* study = doc.find("study");
  if (!study || study->type != TomlNode::Type::Table)
    throw InputError(source + ": study", "(missing)", "a [study] table with scenario = one of: " + join(kScenarios));
  bool have_scenario = false;
  for (const TomlNode& m : study->members) {
    const std::string field = source + ": study." + m.key;
    if (m.key == "scenario") {
      spec.scenario = config_detail::read_string(m, field);
      if (std::find(kScenarios.begin(), kScenarios.end(), spec.scenario) == kScenarios.end())
        throw InputError(field, spec.scenario, "one of: " + join(kScenarios));
      have_scenario = true;
    } else if (m.key == "name") {
      spec.name = config_detail::read_string(m, field);
      // The name makes the study's file names (NAME.sqlite, NAME.runs/) beside the study file:
      // one plain file name, never a path out of the study's folder.
      const bool plain = !spec.name.empty() && spec.name.size() <= 200 && spec.name.front() != '.' &&
                         spec.name.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789._-") ==
                             std::string::npos;
      if (!plain)
        throw InputError(field, "\"" + spec.name + "\"",
                         "a plain name of letters, digits, '.', '_' and '-' (at most 200, not starting with '.'): it "
                         "names the study's database and runs folder beside the study file");
    } else if (m.key == "combine") {
      const std::string c = config_detail::read_string(m, field);
      if (c == "grid") spec.combine = StudyCombine::Grid;
      else if (c == "zip") spec.combine = StudyCombine::Zip;
      else if (c == "one-at-a-time") spec.combine = StudyCombine::OneAtATime;
      else throw InputError(field, c, "\"grid\", \"zip\" or \"one-at-a-time\"");
    } else if (m.key == "database") {
      spec.database = config_detail::read_string(m, field);
      if (spec.database.empty()) throw InputError(field, "\"\"", "a file name, e.g. \"results.sqlite\"");
    } else if (m.key == "include_base") {
      if (m.type != TomlNode::Type::Boolean) throw InputError(field, m.text, "true or false");
      spec.include_base = m.text == "true";
    } else if (m.key == "keep_outputs") {
      if (m.type != TomlNode::Type::Boolean) throw InputError(field, m.text, "true or false");
      spec.keep_outputs = m.text == "true";
    } else if (m.key == "timeout") {
      spec.timeout_s = config_detail::read_quantity(m, QuantityKind::Time, field);
      if (!(spec.timeout_s > 0)) throw InputError(field, m.text, "a time > 0, e.g. \"900 s\"");
    } else {
      throw InputError(field, m.text, "unknown key in [study]; allowed: scenario, name, combine, include_base, database, timeout, keep_outputs");
    }
  }
  if (spec.database.empty()) spec.database = spec.name + ".sqlite";
  if (!have_scenario)
    throw InputError(source + ": study.scenario", "(missing)", "a required key; one of: " + join(kScenarios));

  std::set<std::string> keys;
  if (const TomlNode* fixed = doc.find("fixed")) {
    if (fixed->type != TomlNode::Type::Table) throw InputError(source + ": fixed", fixed->text, "a table");
    for (const TomlNode& m : fixed->members) {
      const std::string field = source + ": fixed." + m.key;
      check_parameter(spec.scenario, m.key, field, validator);
      keys.insert(m.key);
      spec.fixed.push_back({m.key, {value_of(m, m.key, field)}});
      study_detail::check_family_value(m.key, spec.fixed.back().values.front(), field);
    }
  }
  const TomlNode* vary = doc.find("vary");
  if (!vary || vary->type != TomlNode::Type::Table || vary->members.empty())
    throw InputError(source + ": vary", "(missing or empty)",
                     "a [vary] table with at least one parameter: a list [a, b, ...] or a range {from, to, count, spacing}");
  for (const TomlNode& m : vary->members) {
    const std::string field = source + ": vary." + m.key;
    check_parameter(spec.scenario, m.key, field, validator);
    StudyParameter p{m.key, {}};
    if (m.type == TomlNode::Type::Array) {
      if (m.members.empty()) throw InputError(field, "[]", "a non-empty list: an empty list gives no cases");
      for (const TomlNode& v : m.members) p.values.push_back(value_of(v, m.key, field));
    } else if (m.type == TomlNode::Type::Table) {
      p.values = study_detail::range_values(m, field);
    } else {
      throw InputError(field, m.text, "a list [a, b, ...] or a range {from, to, count, spacing}; a single value belongs in [fixed]");
    }
    for (std::size_t i = 0; i < p.values.size(); ++i)
      study_detail::check_family_value(m.key, p.values[i], fmt::format("{}[{}]", field, i + 1));
    if (spec.combine != StudyCombine::OneAtATime && keys.count(m.key))
      throw InputError(field, m.key, "a parameter in [fixed] or [vary], not both");
    spec.varied.push_back(std::move(p));
  }
  if (spec.combine == StudyCombine::Zip)
    for (const StudyParameter& p : spec.varied)
      if (p.values.size() != spec.varied.front().values.size())
        throw InputError(source + ": vary." + p.key, fmt::format("{} values", p.values.size()),
                         fmt::format("combine = \"zip\" needs lists of one length ({} has {})", spec.varied.front().key,
                                     spec.varied.front().values.size()));
  if (spec.combine == StudyCombine::OneAtATime) {
    // A varied key that is also fixed: the fixed value is the base, replaced in its own cases.
    for (const StudyParameter& p : spec.varied)
      if (keys.count(p.key))
        throw InputError(source + ": vary." + p.key, p.key,
                         "a parameter in [fixed] or [vary], not both (one-at-a-time: the others keep their [fixed] value or default)");
  }
  // The number of cases expand() makes, before it makes them: a grid multiplies its lists (two
  // ranges of 100000 values would be 10^10 cases, far beyond memory).
  constexpr auto kMaxCases = static_cast<double>(limits::kMaxStudyCases);
  double cases = spec.combine == StudyCombine::Grid ? 1 : 0;
  std::string sizes;
  for (const StudyParameter& p : spec.varied) {
    const auto n = static_cast<double>(p.values.size());
    if (spec.combine == StudyCombine::Grid) cases *= n;
    else if (spec.combine == StudyCombine::Zip) cases = n;
    else cases += n;
    sizes += fmt::format("{}{} {}", sizes.empty() ? "" : spec.combine == StudyCombine::Grid ? " x " : ", ", p.values.size(), p.key);
  }
  if (spec.combine == StudyCombine::OneAtATime && spec.include_base) cases += 1;
  if (cases > kMaxCases)
    throw InputError(source + ": vary", fmt::format("{:.0f} cases ({} values, combine = \"{}\")", cases, sizes,
                                                     spec.combine == StudyCombine::Grid  ? "grid"
                                                     : spec.combine == StudyCombine::Zip ? "zip"
                                                                                         : "one-at-a-time"),
                     fmt::format("at most {} cases in one study: vary fewer values, or split the study into several files",
                                 limits::kMaxStudyCases));
  return spec;
}

StudySpec load_study_file(const std::filesystem::path& path, const OptionValidator& validator) {
  const std::string text = io_detail::read_text_file(path, "study file");
  return parse_study_toml(text, path.string(), std::filesystem::absolute(path).parent_path(), validator);
}

}  // namespace erythro
