#include "console.hpp"

#include <cstdarg>
#include <cstdio>
#include <optional>
#include <string>
#include <unistd.h>

namespace erythro::cli {
namespace {

std::optional<Console>& routed() {
  static std::optional<Console> c;
  return c;
}

}  // namespace

ConsoleScope::ConsoleScope(Console console) { routed() = std::move(console); }
ConsoleScope::~ConsoleScope() { routed().reset(); }

void say(const char* format, ...) {
  std::va_list args;
  va_start(args, format);
  if (!routed() || !routed()->err) {
    std::vfprintf(stderr, format, args);
    va_end(args);
    return;
  }
  std::va_list copy;
  va_copy(copy, args);
  const int size = std::vsnprintf(nullptr, 0, format, copy);
  va_end(copy);
  std::string text(size > 0 ? static_cast<std::size_t>(size) : 0, '\0');
  if (size > 0) std::vsnprintf(text.data(), text.size() + 1, format, args);
  va_end(args);
  routed()->err(text);
}

void say_flush() {
  if (!routed() || !routed()->err) std::fflush(stderr);
}

void print_out(std::string_view text) {
  if (routed() && routed()->out) {
    routed()->out(text);
    return;
  }
  std::fwrite(text.data(), 1, text.size(), stdout);
}

bool progress_lines(bool quiet) {
  if (quiet) return false;
  return routed() ? routed()->progress : isatty(STDERR_FILENO) != 0;
}

}  // namespace erythro::cli
