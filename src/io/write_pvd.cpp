// ParaView collection (.pvd) writer.
#include <cmath>

#include <fmt/format.h>

#include "erythro/core/error.hpp"
#include "erythro/io/atomic_file.hpp"
#include "erythro/io/mesh_io.hpp"
#include "text_parsing.hpp"
#include "xml_escape.hpp"

namespace erythro {

void write_pvd(const std::filesystem::path& path, const std::vector<PvdEntry>& entries) {
  fmt::memory_buffer out;
  out.append(std::string_view("<?xml version=\"1.0\"?>\n"
                              "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
                              "  <Collection>\n"));
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const PvdEntry& e = entries[i];
    if (!std::isfinite(e.time))
      throw Error(fmt::format("cannot write {}: entry {} ({}) has time {}; allowed: a finite number",
                              path.string(), i, e.file, e.time));
    if (e.file.empty())
      throw Error(fmt::format("cannot write {}: entry {} has an empty file name", path.string(), i));
    fmt::format_to(std::back_inserter(out), "    <DataSet timestep=\"{}\" group=\"\" part=\"{}\" file=\"{}\"/>\n",
                   io_detail::format_double(e.time), e.part, io_detail::xml_escape(e.file));
  }
  out.append(std::string_view("  </Collection>\n</VTKFile>\n"));
  write_file_atomic(path, std::string_view(out.data(), out.size()));
}

}  // namespace erythro
