// libFuzzer target: a VTK PolyData mesh (`erythro rest --rest-mesh shape.vtp`, `erythro render`,
// `erythro measure`, ...). The bytes are the file; read_mesh dispatches on the extension to
// read_vtp (xml_scanner, then the Piece's arrays), which validates the surface or ring
// (mesh_validation); load_membrane then applies the CLI's further checks (dimension, the
// displacement_um reference or the projection).
#include "erythro/io/mesh_io.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return erythro::fuzz::run_parser([&] {
    const auto path = erythro::fuzz::write_input_file(erythro::fuzz::as_text(data, size), ".vtp");
    const erythro::MeshData mesh = erythro::read_mesh(path);
    (void)erythro::load_membrane(path, mesh.dim, 3.91);
  });
}
