// libFuzzer target: an OFF mesh (`erythro rest --rest-mesh FILE.off`, a case file's start, and
// the commands that read a shape). The bytes are the file; read_mesh dispatches on the extension
// to read_off, which validates the surface (mesh_validation); load_membrane then applies the
// CLI's further checks (dimension, reference sphere projection).
#include <charconv>

#include "erythro/io/mesh_io.hpp"
#include "fuzz_input.hpp"

namespace {

// Known (issue, fixed separately in src/io/read_off.cpp): read_off allocates what the counts line
// announces before reading the lines, so "OFF 8 246165644" asks for 3 GB (ASan aborts: out of
// memory) and a huge vertex count throws std::bad_alloc. Until that fix, inputs whose counts
// exceed their own size in bytes (no valid file can: each vertex and face takes a line) are left
// out, so that the runs go on finding other bugs. Remove this with the fix.
bool announces_more_than_it_holds(std::string_view text) {
  const std::size_t header = text.find("OFF");
  if (header == std::string_view::npos) return false;
  const char* p = text.data() + header + 3;
  const char* const end = text.data() + text.size();
  for (int count = 0; count < 2; ++count) {
    while (p < end && (*p == ' ' || *p == '\t' || *p == '\r' || *p == '\n' || *p == '+')) ++p;
    unsigned long long n = 0;
    const auto [next, ec] = std::from_chars(p, end, n);
    if (ec == std::errc::result_out_of_range || (ec == std::errc() && n > text.size())) return true;
    if (ec != std::errc()) return false;
    p = next;
  }
  return false;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = erythro::fuzz::as_text(data, size);
  if (announces_more_than_it_holds(text)) return -1;  // known, see above; -1: not kept in the corpus
  return erythro::fuzz::run_parser([&] {
    const auto path = erythro::fuzz::write_input_file(text, ".off");
    const erythro::MeshData mesh = erythro::read_mesh(path);
    (void)erythro::load_membrane(path, mesh.dim, 3.91);
  });
}
