#pragma once
// Private to src/config. A parsed TOML document reduced to what the configuration readers check,
// so that toml++ (linked PRIVATE) is included by toml_document.cpp alone.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "erythro/config/quantity.hpp"

namespace erythro::config_detail {

struct TomlNode {
  enum class Type { String, Integer, Float, Boolean, Table, Array, DateTime };
  Type type = Type::Table;
  std::string key;               // the key this node has in its parent table ("" for the document)
  std::string text;              // String: the string; otherwise the value as TOML writes it (for messages)
  std::int64_t integer = 0;      // Integer
  double number = 0.0;           // Integer or Float
  std::vector<TomlNode> members; // Table: its entries in document order; Array: its elements (key "")

  std::string_view type_name() const;           // "a string", "an integer", "a table", ...
  const TomlNode* find(std::string_view member_key) const;  // nullptr when absent
};

// Parses a TOML document; a syntax error throws InputError(source_name, "TOML syntax at line L,
// column C", what the parser said).
TomlNode parse_toml_document(std::string_view text, std::string_view source_name);

// Type checks. Each throws InputError(field, node.text, what was expected and what was given).
const std::string& read_string(const TomlNode& node, const std::string& field);
std::int64_t read_integer(const TomlNode& node, const std::string& field);  // a TOML integer only
double read_number(const TomlNode& node, const std::string& field);         // a TOML integer or float
// A string "<number> <unit>" converted to internal units (parse_quantity).
double read_quantity(const TomlNode& node, QuantityKind kind, const std::string& field);

}  // namespace erythro::config_detail
