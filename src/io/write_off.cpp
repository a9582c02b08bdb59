// OFF writer (3D surfaces only).
#include <string>

#include <fmt/format.h>

#include "erythro/core/error.hpp"
#include "erythro/io/atomic_file.hpp"
#include "erythro/io/mesh_io.hpp"
#include "text_parsing.hpp"

namespace erythro {

void write_off(const std::filesystem::path& path, const SurfaceTopology& surface,
               const Eigen::VectorXd& positions) {
  const int nv = surface.num_vertices();
  if (positions.size() != 3 * static_cast<Eigen::Index>(nv))
    throw Error(fmt::format("cannot write {}: {} position values for {} vertices (need 3 per vertex)",
                            path.string(), positions.size(), nv));
  fmt::memory_buffer out;
  fmt::format_to(std::back_inserter(out), "OFF\n{} {} {}\n", nv, surface.num_triangles(),
                 surface.num_edges());
  for (int v = 0; v < nv; ++v) {
    for (int k = 0; k < 3; ++k) {
      if (k > 0) out.push_back(' ');
      io_detail::append_double(out, positions[3 * v + k]);
    }
    out.push_back('\n');
  }
  for (const auto& t : surface.triangles())
    fmt::format_to(std::back_inserter(out), "3 {} {} {}\n", t[0], t[1], t[2]);
  write_file_atomic(path, std::string_view(out.data(), out.size()));
}

}  // namespace erythro
