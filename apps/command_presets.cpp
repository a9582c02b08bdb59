// erythro presets: list the named parameter sets.
#include <cstdio>

#include "commands.hpp"
#include "erythro/config/presets.hpp"

namespace erythro::cli {

Runner add_presets_command(CLI::App& app) {
  app.add_subcommand("presets", "List the named parameter sets (thesis tables) with their provenance");
  return [] {
    for (const Preset& p : builtin_presets())
      std::printf("%-14s %dD N=%-5d %s\n               %s\n               start %s, expected shape %s\n", p.name.c_str(),
                  p.params.dim, p.params.n, p.title.c_str(), p.provenance.c_str(), p.start.label().c_str(),
                  p.expected_shape ? p.expected_shape->text().c_str() : "(none)");
    return kExitOk;
  };
}

}  // namespace erythro::cli
