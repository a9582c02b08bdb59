#pragma once
// Private helpers of the io module: number formatting and strict number parsing.
#include <charconv>
#include <cmath>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include <fmt/format.h>

namespace erythro::io_detail {

// Full precision (%.17g: round-trips every double). NaN is always written "nan" (never "-nan").
inline void append_double(fmt::memory_buffer& out, double v) {
  if (std::isnan(v)) {
    out.append(std::string_view("nan"));
  } else {
    fmt::format_to(std::back_inserter(out), "{:.17g}", v);
  }
}

inline std::string format_double(double v) {
  fmt::memory_buffer out;
  append_double(out, v);
  return fmt::to_string(out);
}

inline bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }

inline std::string_view trim(std::string_view s) {
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

// Whitespace-separated tokens.
inline std::vector<std::string_view> split_whitespace(std::string_view s) {
  std::vector<std::string_view> tokens;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && is_space(s[i])) ++i;
    const std::size_t start = i;
    while (i < s.size() && !is_space(s[i])) ++i;
    if (i > start) tokens.push_back(s.substr(start, i - start));
  }
  return tokens;
}

// The whole token must be a number ("1", "-2.5e-3", "+4", "nan", "inf"); otherwise nullopt.
inline std::optional<double> parse_double(std::string_view s) {
  if (s.size() > 1 && s.front() == '+' && s[1] != '-' && s[1] != '+') s.remove_prefix(1);
  if (s.empty()) return std::nullopt;
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || ptr != s.data() + s.size()) return std::nullopt;
  return v;
}

// The whole token must be an integer; otherwise nullopt.
inline std::optional<long long> parse_integer(std::string_view s) {
  if (s.size() > 1 && s.front() == '+' && s[1] != '-' && s[1] != '+') s.remove_prefix(1);
  if (s.empty()) return std::nullopt;
  long long v = 0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || ptr != s.data() + s.size()) return std::nullopt;
  return v;
}

// Splits into lines at '\n', dropping a trailing '\r' from each (CRLF files).
inline std::vector<std::string_view> split_lines(std::string_view text) {
  std::vector<std::string_view> lines;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.push_back(line);
    if (end == text.size()) break;
    start = end + 1;
  }
  return lines;
}

// A short, printable rendering of a token for error messages.
inline std::string quote(std::string_view s) {
  constexpr std::size_t kMax = 40;
  std::string shown(s.substr(0, kMax));
  if (s.size() > kMax) shown += "...";
  return "\"" + shown + "\"";
}

}  // namespace erythro::io_detail
