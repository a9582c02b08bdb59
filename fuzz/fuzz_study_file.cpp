// libFuzzer target: a study file (`erythro sweep FILE`, `erythro results FILE`).
// parse_study_toml is what load_study_file runs on the file's text, with the CLI's own option
// check (scenario_has_option); then the cases are expanded as `erythro sweep --list` does.
#include "erythro/study/study_spec.hpp"
#include "fuzz_input.hpp"
#include "study_flags.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return erythro::fuzz::run_parser([&] {
    const erythro::StudySpec spec = erythro::parse_study_toml(erythro::fuzz::as_text(data, size), "fuzz.toml", "/nonexistent",
                                                              erythro::cli::scenario_has_option);
    const auto cases = spec.expand();
    (void)cases;
  });
}
