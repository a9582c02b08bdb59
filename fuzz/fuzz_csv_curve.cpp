// libFuzzer target: a CSV curve, as `erythro hertz-fit CURVE.csv` reads a user's (measured or
// simulated) force-depth curve: the bytes are the file, and the command itself runs on it (read_csv,
// the depth and force columns and their units, the Hertz-family fits) through its CLI11
// registration, with a sphere and a cone geometry so that every default model is fitted.
// The command prints its table and JSON: scripts/fuzz.sh runs this target with -close_fd_mask=3.
#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return erythro::fuzz::run_parser([&] {
    const std::string path = erythro::fuzz::write_input_file(erythro::fuzz::as_text(data, size), ".csv").string();
    CLI::App app("erythro");
    const erythro::cli::Runner run = erythro::cli::add_hertz_fit_command(app);
    const char* argv[] = {"erythro", "hertz-fit", path.c_str(), "--radius", "2.5um", "--height", "2.1um",
                          "--half-angle", "20deg"};
    app.parse(static_cast<int>(std::size(argv)), argv);
    (void)run();
  });
}
