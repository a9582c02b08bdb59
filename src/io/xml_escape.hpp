#pragma once
// Private to the library (the io writers, report.html's title): escaping text for XML/HTML
// attribute values and text.
#include <string>
#include <string_view>

namespace erythro::io_detail {

inline std::string xml_escape(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace erythro::io_detail
