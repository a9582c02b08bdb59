#pragma once
// Private to the io module: a small, tolerant XML scanner for VTK's ASCII XML files.
// Handles elements, attributes ('...' or "..."), the five predefined entities and numeric
// character references, comments, <?...?> and <!...> declarations, CDATA. It does not validate
// against any schema; callers check what they need.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace erythro::io_detail {

struct XmlElement {
  std::string name;
  std::vector<std::pair<std::string, std::string>> attributes;
  std::string text;  // the element's own character data (children's text excluded)
  std::vector<XmlElement> children;
  int line = 0;  // 1-based line of the start tag

  // Attribute value, or nullopt.
  std::optional<std::string> attribute(std::string_view key) const;
  // Direct children with this name.
  std::vector<const XmlElement*> children_named(std::string_view child_name) const;
};

// Parses `text` (the content of `path`, used in error messages) into its root element.
// Throws InputError("<file>:<line>", ...) on malformed XML. An element whose name is in
// `refused` makes it throw InputError with `refused_reason` as soon as its start tag is seen
// (used for <AppendedData>, whose raw bytes are no XML).
XmlElement parse_xml(const std::filesystem::path& path, std::string_view text,
                     const std::vector<std::string>& refused = {},
                     const std::string& refused_reason = {});

}  // namespace erythro::io_detail
