#pragma once
// Where the commands write: their messages and progress lines (stderr) and their summary JSON
// (stdout). By default the process's stderr and stdout; a host that runs a command in-process
// (run_cli, the Python module) may route both elsewhere for the command's duration.
#include <functional>
#include <string_view>

namespace erythro::cli {

struct Console {
  std::function<void(std::string_view)> err;  // messages and progress lines ("\r..." when shown)
  std::function<void(std::string_view)> out;  // the summary JSON
  bool progress = false;                      // whether the commands draw progress lines
};

// Routes the commands' output to `console` while it lives (not nestable: one command at a time).
class ConsoleScope {
 public:
  explicit ConsoleScope(Console console);
  ~ConsoleScope();
  ConsoleScope(const ConsoleScope&) = delete;
  ConsoleScope& operator=(const ConsoleScope&) = delete;
};

// printf-style message to the command's stderr.
[[gnu::format(printf, 1, 2)]] void say(const char* format, ...);
void say_flush();
// Text to the command's stdout.
void print_out(std::string_view text);
// Whether a command draws its progress line: not with --quiet; else where stderr is a terminal
// (or the routed console asks for it).
bool progress_lines(bool quiet);

}  // namespace erythro::cli
