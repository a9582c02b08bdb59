#pragma once
// Test helper: a process's start time as /proc/<pid>/stat gives it (field 22, clock ticks since
// boot), read independently of the library's own reader; "" when it cannot be read.
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace erythro::test {

inline std::string process_start_ticks(long pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string text;
  if (!std::getline(in, text) || text.rfind(')') == std::string::npos) return "";
  std::istringstream f(text.substr(text.rfind(')') + 1));
  std::vector<std::string> w;
  for (std::string x; f >> x;) w.push_back(x);
  return w.size() >= 20 ? w[19] : "";
}

}  // namespace erythro::test
