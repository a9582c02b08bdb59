// libFuzzer target: a calibration file (`erythro calibrate FILE`).
// parse_calibration_toml is what load_calibration_file runs on the file's text, with the CLI's
// own option check (scenario_has_option). Nothing is run.
#include "erythro/study/calibration.hpp"
#include "fuzz_input.hpp"
#include "study_flags.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return erythro::fuzz::run_parser([&] {
    const erythro::CalibrationSpec spec = erythro::parse_calibration_toml(
        erythro::fuzz::as_text(data, size), "fuzz.toml", "/nonexistent", erythro::cli::scenario_has_option);
    (void)spec;
  });
}
