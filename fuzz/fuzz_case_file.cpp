// libFuzzer target: a case file (`erythro rest --case FILE`, `erythro shape --case FILE`).
// parse_case_toml is what load_case_file runs on the file's text; then, as rest_setup_from
// (apps/rest_flags.cpp) does, the overrides and the morphology are applied to the case's preset
// and validated. No mesh is built (that is the scenario's work, not the parser's).
#include "erythro/config/case_file.hpp"
#include "erythro/config/presets.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return erythro::fuzz::run_parser([&] {
        const erythro::CaseFile cf = erythro::parse_case_toml(erythro::fuzz::as_text(data, size), "fuzz.toml");
        const erythro::Preset& preset = erythro::find_preset(cf.preset);
        erythro::ModelParameters params = erythro::apply_overrides(preset.params, cf.model);
        const bool file_start = cf.run.start && cf.run.start->kind == erythro::StartSpec::Kind::File;
        params = erythro::apply_morphology(params, cf.morphology, !file_start);
  });
}
