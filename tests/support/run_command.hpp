#pragma once
// Test helper: runs a shell command (or the built erythro, ERYTHRO_CLI_PATH) and returns its exit
// code and its stdout + stderr.
#include <array>
#include <cstdio>
#include <string>
#include <sys/wait.h>

namespace erythro::test {

struct RunResult {
  int exit_code = -1;
  std::string output;  // stdout + stderr
};

inline RunResult run_shell(const std::string& cmd) {
  RunResult r;
  FILE* pipe = popen((cmd + " 2>&1").c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf{};
  while (fgets(buf.data(), static_cast<int>(buf.size()), pipe)) r.output += buf.data();
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

#ifdef ERYTHRO_CLI_PATH
inline RunResult run_cli(const std::string& args) { return run_shell(std::string(ERYTHRO_CLI_PATH) + " " + args); }
#endif

}  // namespace erythro::test
