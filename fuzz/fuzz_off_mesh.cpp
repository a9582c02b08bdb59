// libFuzzer target: an OFF mesh (`erythro rest --rest-mesh FILE.off`, a case file's start, and
// the commands that read a shape). The bytes are the file; read_mesh dispatches on the extension
// to read_off, which validates the surface (mesh_validation); load_membrane then applies the
// CLI's further checks (dimension, reference sphere projection).
#include "erythro/io/mesh_io.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = erythro::fuzz::as_text(data, size);
  return erythro::fuzz::run_parser([&] {
    const auto path = erythro::fuzz::write_input_file(text, ".off");
    const erythro::MeshData mesh = erythro::read_mesh(path);
    (void)erythro::load_membrane(path, mesh.dim, 3.91);
  });
}
