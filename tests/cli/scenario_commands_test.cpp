// The CLI's scenario commands against the registry: one adder per scenario, registering the
// subcommand of that name with the registry's description.
#include "scenario_commands.hpp"

#include <gtest/gtest.h>

#include "erythro/config/scenario_registry.hpp"
#include "study_flags.hpp"

namespace erythro::cli {
namespace {

TEST(ScenarioCommands, EveryRegistryEntryHasAnAdderOfItsSubcommand) {
  ASSERT_EQ(scenario_commands().size(), scenario_registry().size());
  for (std::size_t i = 0; i < scenario_registry().size(); ++i) {
    const ScenarioInfo& s = scenario_registry()[i];
    EXPECT_EQ(scenario_commands()[i].name, s.name);
    const CommandAdder add = scenario_command_adder(s.name);
    ASSERT_NE(add, nullptr) << s.name;
    CLI::App app;
    add(app);
    ASSERT_EQ(app.get_subcommands({}).size(), 1u) << s.name;
    const CLI::App* sub = app.get_subcommands({}).front();
    EXPECT_EQ(sub->get_name(), s.name);
    EXPECT_EQ(sub->get_description(), s.description);
    // Every scenario command reads a preset and a case file, and writes a run directory.
    for (const char* option : {"preset", "case", "out"}) EXPECT_TRUE(scenario_has_option(s.name, option)) << s.name << " --" << option;
  }
  EXPECT_EQ(scenario_command_adder("moduli"), nullptr);
  EXPECT_FALSE(scenario_has_option("moduli", "preset"));
  EXPECT_FALSE(scenario_has_option("rest", "no-such-option"));
}

}  // namespace
}  // namespace erythro::cli
