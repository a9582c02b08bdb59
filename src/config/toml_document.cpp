#include "toml_document.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <vector>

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

// Tables and arrays nest at most this deep in a user's file: erythro's files use 3 levels; the
// limit keeps the conversion's recursion bounded (a key of 30 000 dotted parts once overflowed it).
constexpr int kMaxNesting = 32;

TomlNode convert(const toml::node& source, std::string key, int depth, std::string_view source_name) {
  if (depth > kMaxNesting) {
    const auto where = source.source().begin;
    throw InputError(std::string(source_name),
                     fmt::format("tables or arrays nested {} levels deep at line {}, column {}", depth, where.line,
                                 where.column),
                     fmt::format("at most {} levels of nested tables, dotted keys and arrays", kMaxNesting));
  }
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
        members.push_back({convert(member, std::string(member_key.str()), depth + 1, source_name), begin.line, begin.column});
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
        out.members.push_back(convert(element, "", depth + 1, source_name));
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

// The deepest nesting a TOML text asks for, found by a scan of its keys and brackets before toml++
// parses it: toml++ builds (and later destroys) nested tables recursively, so a header or key of
// 50 000 dotted parts overflows the stack inside the library. Strings and comments are skipped;
// a header [a.b.c] or a key a.b.c = counts its parts, arrays and inline tables count one level
// each. Invalid TOML is left to toml++'s own errors; this only measures depth.
struct NestingScan {
  int depth = 0;
  std::uint32_t line = 1;
};

NestingScan deepest_nesting(std::string_view text) {
  NestingScan worst;
  std::uint32_t line = 1;
  std::size_t i = 0;
  const std::size_t n = text.size();
  // Skips a string starting at i (basic, literal, or their multi-line forms); i ends past it.
  auto skip_string = [&] {
    const char q = text[i];
    const bool multi = i + 2 < n && text[i + 1] == q && text[i + 2] == q;
    i += multi ? 3 : 1;
    while (i < n) {
      if (q == '"' && text[i] == '\\') { i += 2; continue; }
      if (text[i] == '\n') {
        if (!multi) return;  // an unterminated one-line string: toml++ reports it
        ++line;
      }
      if (text[i] == q && (!multi || (i + 2 < n && text[i + 1] == q && text[i + 2] == q))) {
        i += multi ? 3 : 1;
        return;
      }
      ++i;
    }
  };
  // Counts the parts of a key (bare or quoted, dotted) from i up to `stop`; i ends at stop.
  auto key_parts = [&](char stop) {
    int parts = 1;
    while (i < n && text[i] != stop && text[i] != '\n') {
      if (text[i] == '"' || text[i] == '\'') { skip_string(); continue; }
      if (text[i] == '.') ++parts;
      ++i;
    }
    return parts;
  };
  auto note = [&](int depth) {  // the first level past the limit, else the deepest
    if (worst.depth <= kMaxNesting && depth > worst.depth) worst = {depth, line};
  };
  int table_depth = 0;           // the current [table]'s parts
  std::vector<int> open;         // the depth at each open [ or { of a value
  std::vector<char> brackets;    // which one
  bool expect_key = true;
  while (i < n) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      ++i;
      // A key = value ends at its line's end unless an array is still open (inline tables are
      // one line in TOML; an unclosed one is toml++'s error to report).
      if (std::find(brackets.begin(), brackets.end(), '[') == brackets.end()) {
        brackets.clear();
        open.clear();
        expect_key = true;
      }
      continue;
    }
    if (c == ' ' || c == '\t' || c == '\r') { ++i; continue; }
    if (c == '#') {
      while (i < n && text[i] != '\n') ++i;
      continue;
    }
    const int base = open.empty() ? table_depth : open.back();
    if (expect_key && brackets.empty() && c == '[') {  // a table header [a.b] or [[a.b]]
      while (i < n && text[i] == '[') ++i;
      table_depth = key_parts(']');
      note(table_depth);
      while (i < n && text[i] == ']') ++i;
      continue;
    }
    if (expect_key) {  // a key up to its '='
      const int depth = base + key_parts('=');
      note(depth);
      if (i < n && text[i] == '=') ++i;
      expect_key = false;
      open.push_back(depth);  // the value's own level, closed at the end of the value
      brackets.push_back('=');
      continue;
    }
    if (c == '"' || c == '\'') { skip_string(); continue; }
    if (c == '[' || c == '{') {
      open.push_back(base + 1);
      brackets.push_back(c);
      note(base + 1);
      if (c == '{') expect_key = true;
      ++i;
      continue;
    }
    if (c == ']' || c == '}') {
      // Close the bracket and the key=value pairs opened inside it.
      while (!brackets.empty() && brackets.back() == '=') { brackets.pop_back(); open.pop_back(); }
      if (!brackets.empty()) { brackets.pop_back(); open.pop_back(); }
      ++i;
      continue;
    }
    if (c == ',') {
      while (!brackets.empty() && brackets.back() == '=') { brackets.pop_back(); open.pop_back(); }
      if (!brackets.empty() && brackets.back() == '{') expect_key = true;
      ++i;
      continue;
    }
    ++i;
  }
  return worst;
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
  const NestingScan deepest = deepest_nesting(text);
  if (deepest.depth > kMaxNesting)
    throw InputError(std::string(source_name),
                     fmt::format("tables or arrays nested {} levels deep at line {}", deepest.depth, deepest.line),
                     fmt::format("at most {} levels of nested tables, dotted keys and arrays", kMaxNesting));
  try {
    const toml::table table = toml::parse(text, source_name);
    return convert(table, "", 0, source_name);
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
