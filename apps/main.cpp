// erythro command-line interface: parses arguments and calls the library. (Commands are added
// in apps/commands_*.cpp.)
#include <cstdio>
int main() {
  std::puts("erythro: under construction");
  return 0;
}
