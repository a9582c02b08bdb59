#include "toml_document.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "erythro/core/error.hpp"

namespace erythro::config_detail {
namespace {

struct Positioned {
  TomlNode node;
  std::uint32_t line = 0;
  std::uint32_t column = 0;
};

TomlNode convert(const toml::node& source, std::string key) {
  TomlNode out;
  out.key = std::move(key);
  switch (source.type()) {
    case toml::node_type::string:
      out.type = TomlNode::Type::String;
      out.text = source.as_string()->get();
      break;
    case toml::node_type::integer:
      out.type = TomlNode::Type::Integer;
      out.integer = source.as_integer()->get();
      out.number = static_cast<double>(out.integer);
      out.text = std::to_string(out.integer);
      break;
    case toml::node_type::floating_point:
      out.type = TomlNode::Type::Float;
      out.number = source.as_floating_point()->get();
      out.text = fmt::format("{}", out.number);
      break;
    case toml::node_type::boolean:
      out.type = TomlNode::Type::Boolean;
      out.text = source.as_boolean()->get() ? "true" : "false";
      break;
    case toml::node_type::table: {
      out.type = TomlNode::Type::Table;
      out.text = "(a table)";
      // toml++ keeps tables sorted by key; restore the order of the document.
      std::vector<Positioned> members;
      for (auto&& [member_key, member] : *source.as_table()) {
        const auto begin = member_key.source().begin;
        members.push_back({convert(member, std::string(member_key.str())), begin.line, begin.column});
      }
      std::stable_sort(members.begin(), members.end(), [](const Positioned& a, const Positioned& b) {
        return std::tie(a.line, a.column) < std::tie(b.line, b.column);
      });
      for (Positioned& m : members) out.members.push_back(std::move(m.node));
      break;
    }
    case toml::node_type::array: {
      out.type = TomlNode::Type::Array;
      std::string text = "[";
      for (auto&& element : *source.as_array()) {
        out.members.push_back(convert(element, ""));
        text += (out.members.size() > 1 ? ", " : "") + out.members.back().text;
      }
      out.text = out.members.empty() ? "[]" : text + "]";
      break;
    }
    default:
      out.type = TomlNode::Type::DateTime;
      out.text = "(a date/time)";
      break;
  }
  return out;
}

}  // namespace

std::string_view TomlNode::type_name() const {
  switch (type) {
    case Type::String: return "a string";
    case Type::Integer: return "an integer";
    case Type::Float: return "a float";
    case Type::Boolean: return "a boolean";
    case Type::Table: return "a table";
    case Type::Array: return "an array";
    case Type::DateTime: return "a date/time";
  }
  return "a value";
}

const TomlNode* TomlNode::find(std::string_view member_key) const {
  for (const TomlNode& m : members)
    if (m.key == member_key) return &m;
  return nullptr;
}

TomlNode parse_toml_document(std::string_view text, std::string_view source_name) {
  try {
    const toml::table table = toml::parse(text, source_name);
    return convert(table, "");
  } catch (const toml::parse_error& e) {
    throw InputError(std::string(source_name),
                     fmt::format("TOML syntax at line {}, column {}", e.source().begin.line, e.source().begin.column),
                     std::string(e.description()));
  }
}

const std::string& read_string(const TomlNode& node, const std::string& field) {
  if (node.type != TomlNode::Type::String)
    throw InputError(field, node.text, fmt::format("a TOML string (\"...\"); {} was given", node.type_name()));
  return node.text;
}

std::int64_t read_integer(const TomlNode& node, const std::string& field) {
  if (node.type != TomlNode::Type::Integer)
    throw InputError(field, node.text, fmt::format("a TOML integer (no decimal point, no quotes); {} was given",
                                                   node.type_name()));
  return node.integer;
}

double read_number(const TomlNode& node, const std::string& field) {
  if (node.type != TomlNode::Type::Integer && node.type != TomlNode::Type::Float)
    throw InputError(field, node.text, fmt::format("a TOML number (no quotes, no unit); {} was given",
                                                   node.type_name()));
  return node.number;
}

double read_quantity(const TomlNode& node, QuantityKind kind, const std::string& field) {
  if (node.type == TomlNode::Type::Integer || node.type == TomlNode::Type::Float)
    throw InputError(field, node.text,
                     fmt::format("missing unit: write a TOML string with a unit, e.g. \"{} {}\"; allowed units: {}",
                                 node.text, internal_unit(kind), allowed_units(kind)));
  if (node.type != TomlNode::Type::String)
    throw InputError(field, node.text,
                     fmt::format("a TOML string with a unit ({} was given); allowed units: {}", node.type_name(),
                                 allowed_units(kind)));
  return parse_quantity(node.text, kind, field);
}

}  // namespace erythro::config_detail
