// VTK XML PolyData writer (ASCII).
#include <string>

#include <fmt/format.h>

#include "erythro/core/error.hpp"
#include "erythro/io/atomic_file.hpp"
#include "erythro/io/mesh_io.hpp"
#include "text_parsing.hpp"
#include "xml_escape.hpp"

namespace erythro {
namespace {

using Buffer = fmt::memory_buffer;

void append(Buffer& out, std::string_view s) { out.append(s); }

// One Float64 DataArray, `components` values per line.
void append_float_array(Buffer& out, std::string_view indent, std::string_view name, int components,
                        const double* values, std::size_t count) {
  fmt::format_to(std::back_inserter(out),
                 "{}<DataArray type=\"Float64\" Name=\"{}\" NumberOfComponents=\"{}\" format=\"ascii\">\n",
                 indent, io_detail::xml_escape(name), components);
  const std::size_t per_line = static_cast<std::size_t>(components);
  for (std::size_t i = 0; i < count; i += per_line) {
    append(out, indent);
    append(out, "  ");
    for (std::size_t k = 0; k < per_line && i + k < count; ++k) {
      if (k > 0) out.push_back(' ');
      io_detail::append_double(out, values[i + k]);
    }
    out.push_back('\n');
  }
  fmt::format_to(std::back_inserter(out), "{}</DataArray>\n", indent);
}

void append_int_array(Buffer& out, std::string_view indent, std::string_view name,
                      const std::vector<long long>& values, std::size_t per_line) {
  fmt::format_to(std::back_inserter(out), "{}<DataArray type=\"Int64\" Name=\"{}\" format=\"ascii\">\n",
                 indent, name);
  for (std::size_t i = 0; i < values.size(); i += per_line) {
    append(out, indent);
    append(out, "  ");
    for (std::size_t k = 0; k < per_line && i + k < values.size(); ++k) {
      if (k > 0) out.push_back(' ');
      fmt::format_to(std::back_inserter(out), "{}", values[i + k]);
    }
    out.push_back('\n');
  }
  fmt::format_to(std::back_inserter(out), "{}</DataArray>\n", indent);
}

void check_fields(const std::filesystem::path& path, const std::vector<VtkField>& fields,
                  std::size_t count, std::string_view kind) {
  for (const VtkField& f : fields) {
    if (f.name.empty())
      throw Error(fmt::format("cannot write {}: a {} data array has no name", path.string(), kind));
    if (f.components < 1)
      throw Error(fmt::format("cannot write {}: {} data array {} has {} components (need >= 1)",
                              path.string(), kind, f.name, f.components));
    const std::size_t expected = static_cast<std::size_t>(f.components) * count;
    if (f.values.size() != expected)
      throw Error(fmt::format("cannot write {}: {} data array {} has {} values; {} {}s x {} components "
                              "need {}",
                              path.string(), kind, f.name, f.values.size(), count, kind, f.components,
                              expected));
  }
}

void append_fields(Buffer& out, std::string_view tag, const std::vector<VtkField>& fields) {
  if (fields.empty()) return;
  fmt::format_to(std::back_inserter(out), "      <{}>\n", tag);
  for (const VtkField& f : fields)
    append_float_array(out, "        ", f.name, f.components, f.values.data(), f.values.size());
  fmt::format_to(std::back_inserter(out), "      </{}>\n", tag);
}

}  // namespace

void write_vtp(const std::filesystem::path& path, int dim, const SurfaceTopology* surface,
               const Eigen::VectorXd& positions, const std::vector<VtkField>& point_fields,
               const std::vector<VtkField>& cell_fields) {
  if (dim != 2 && dim != 3)
    throw Error(fmt::format("cannot write {}: dim = {}, allowed 2 (ring) or 3 (surface)", path.string(), dim));
  if (dim == 3 && surface == nullptr)
    throw Error(fmt::format("cannot write {}: a 3D mesh needs its surface connectivity", path.string()));
  if (positions.size() % dim != 0)
    throw Error(fmt::format("cannot write {}: {} position values is not a multiple of dim = {}",
                            path.string(), positions.size(), dim));
  const Eigen::Index n = positions.size() / dim;
  if (dim == 3 && n != surface->num_vertices())
    throw Error(fmt::format("cannot write {}: {} positions for a surface of {} vertices", path.string(), n,
                            surface->num_vertices()));
  if (dim == 2 && n < 3)
    throw Error(fmt::format("cannot write {}: a ring needs at least 3 particles, got {}", path.string(), n));
  const std::size_t num_points = static_cast<std::size_t>(n);
  const std::size_t num_cells = dim == 3 ? static_cast<std::size_t>(surface->num_triangles()) : 1;
  check_fields(path, point_fields, num_points, "point");
  check_fields(path, cell_fields, num_cells, "cell");

  Buffer out;
  append(out, "<?xml version=\"1.0\"?>\n");
  append(out, "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n");
  append(out, "  <PolyData>\n");
  fmt::format_to(std::back_inserter(out),
                 "    <Piece NumberOfPoints=\"{}\" NumberOfVerts=\"0\" NumberOfLines=\"{}\" "
                 "NumberOfStrips=\"0\" NumberOfPolys=\"{}\">\n",
                 num_points, dim == 2 ? 1 : 0, dim == 3 ? num_cells : 0);
  append_fields(out, "PointData", point_fields);
  append_fields(out, "CellData", cell_fields);

  // Points: always 3 components (um); the 2D ring lies in the plane z = 0.
  std::vector<double> xyz(3 * num_points, 0.0);
  for (std::size_t i = 0; i < num_points; ++i)
    for (int k = 0; k < dim; ++k)
      xyz[3 * i + static_cast<std::size_t>(k)] = positions[dim * static_cast<Eigen::Index>(i) + k];
  append(out, "      <Points>\n");
  append_float_array(out, "        ", "Points", 3, xyz.data(), xyz.size());
  append(out, "      </Points>\n");

  std::vector<long long> connectivity, offsets;
  if (dim == 3) {
    connectivity.reserve(3 * num_cells);
    offsets.reserve(num_cells);
    for (const auto& t : surface->triangles()) {
      for (int v : t) connectivity.push_back(v);
      offsets.push_back(static_cast<long long>(connectivity.size()));
    }
    append(out, "      <Polys>\n");
    append_int_array(out, "        ", "connectivity", connectivity, 3);
    append_int_array(out, "        ", "offsets", offsets, 12);
    append(out, "      </Polys>\n");
  } else {
    // One closed polyline in ring order: 0 1 ... N-1 0.
    for (std::size_t i = 0; i < num_points; ++i) connectivity.push_back(static_cast<long long>(i));
    connectivity.push_back(0);
    offsets.push_back(static_cast<long long>(connectivity.size()));
    append(out, "      <Lines>\n");
    append_int_array(out, "        ", "connectivity", connectivity, 12);
    append_int_array(out, "        ", "offsets", offsets, 12);
    append(out, "      </Lines>\n");
  }
  append(out, "    </Piece>\n");
  append(out, "  </PolyData>\n");
  append(out, "</VTKFile>\n");
  write_file_atomic(path, std::string_view(out.data(), out.size()));
}

}  // namespace erythro
