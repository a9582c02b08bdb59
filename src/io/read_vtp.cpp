// VTK XML PolyData reader (ASCII only).
#include <algorithm>
#include <cmath>
#include <string>

#include <fmt/format.h>

#include "erythro/core/error.hpp"
#include "erythro/io/mesh_io.hpp"
#include "mesh_validation.hpp"
#include "read_text_file.hpp"
#include "text_parsing.hpp"
#include "xml_scanner.hpp"

namespace erythro {
namespace {

using io_detail::XmlElement;

constexpr const char* kAsciiOnly =
    "ASCII VTK XML data only (DataArray format=\"ascii\"); binary and appended data are not "
    "supported: save the file from ParaView with Data Mode = Ascii";

class VtpReader {
 public:
  explicit VtpReader(const std::filesystem::path& path) : path_(path) {}

  InputError error(const XmlElement& at, const std::string& value, const std::string& allowed) const {
    return InputError(fmt::format("{}:{}", path_.string(), at.line), value, allowed);
  }

  // The single child `name` of `parent`; nullptr when absent and optional.
  const XmlElement* single_child(const XmlElement& parent, std::string_view name, bool required) const {
    const auto found = parent.children_named(name);
    if (found.size() > 1)
      throw error(*found[1], fmt::format("a second <{}> in <{}>", name, parent.name),
                  fmt::format("one <{}> (single-piece PolyData)", name));
    if (found.empty()) {
      if (required)
        throw error(parent, fmt::format("<{}> without <{}>", parent.name, name),
                    fmt::format("a <{}> element inside <{}>", name, parent.name));
      return nullptr;
    }
    return found[0];
  }

  long long count_attribute(const XmlElement& e, std::string_view key) const {
    const std::optional<std::string> value = e.attribute(key);
    if (!value) return 0;
    const std::optional<long long> n = io_detail::parse_integer(io_detail::trim(*value));
    if (!n || *n < 0)
      throw error(e, fmt::format("{}=\"{}\"", key, *value), "a non-negative integer count");
    return *n;
  }

  // Whitespace-separated tokens of an ASCII DataArray.
  std::vector<std::string_view> tokens_of(const XmlElement& array) const {
    if (array.name != "DataArray")
      throw error(array, fmt::format("<{}>", array.name), "a <DataArray>");
    const std::string format = array.attribute("format").value_or("ascii");
    if (format != "ascii") throw error(array, fmt::format("format=\"{}\"", format), kAsciiOnly);
    return io_detail::split_whitespace(array.text);
  }

  std::string array_label(const XmlElement& array) const {
    return array.attribute("Name").value_or("(unnamed)");
  }

  std::vector<double> doubles(const XmlElement& array, std::size_t expected) const {
    const auto tokens = tokens_of(array);
    check_count(array, tokens.size(), expected);
    std::vector<double> out(tokens.size());
    for (std::size_t i = 0; i < tokens.size(); ++i) {
      const std::optional<double> v = io_detail::parse_double(tokens[i]);
      if (!v || !std::isfinite(*v))
        throw error(array, io_detail::quote(tokens[i]),
                    fmt::format("a finite number (value {} of DataArray {})", i, array_label(array)));
      out[i] = *v;
    }
    return out;
  }

  std::vector<long long> integers(const XmlElement& array) const {
    const auto tokens = tokens_of(array);
    std::vector<long long> out(tokens.size());
    for (std::size_t i = 0; i < tokens.size(); ++i) {
      const std::optional<long long> v = io_detail::parse_integer(tokens[i]);
      if (!v)
        throw error(array, io_detail::quote(tokens[i]),
                    fmt::format("an integer (value {} of DataArray {})", i, array_label(array)));
      out[i] = *v;
    }
    return out;
  }

  void check_count(const XmlElement& array, std::size_t got, std::size_t expected) const {
    if (got != expected)
      throw error(array, fmt::format("{} values in DataArray {}", got, array_label(array)),
                  fmt::format("{} values, as the Piece's counts say", expected));
  }

  // Cells of <Polys> or <Lines>: connectivity split by end offsets. Checks counts and ranges.
  std::vector<std::vector<long long>> cells(const XmlElement& section, long long num_cells,
                                            long long num_points) const {
    const XmlElement* conn_el = nullptr;
    const XmlElement* off_el = nullptr;
    for (const XmlElement& c : section.children) {
      if (c.name != "DataArray") continue;
      const std::string name = c.attribute("Name").value_or("");
      const XmlElement** slot = name == "connectivity" ? &conn_el : name == "offsets" ? &off_el : nullptr;
      if (slot == nullptr) continue;
      if (*slot != nullptr)
        throw error(c, fmt::format("a second DataArray {} in <{}>", name, section.name), "one of each");
      *slot = &c;
    }
    if (conn_el == nullptr || off_el == nullptr)
      throw error(section, fmt::format("<{}> without DataArray {}", section.name,
                                       conn_el == nullptr ? "connectivity" : "offsets"),
                  "DataArrays Name=\"connectivity\" and Name=\"offsets\"");
    const std::vector<long long> conn = integers(*conn_el);
    const std::vector<long long> offsets = integers(*off_el);
    check_count(*off_el, offsets.size(), static_cast<std::size_t>(num_cells));
    std::vector<std::vector<long long>> out;
    out.reserve(offsets.size());
    long long begin = 0;
    for (std::size_t c = 0; c < offsets.size(); ++c) {
      if (offsets[c] < begin || offsets[c] > static_cast<long long>(conn.size()))
        throw error(*off_el, fmt::format("offset {} of cell {}", offsets[c], c),
                    fmt::format("non-decreasing end offsets in {}..{} (the connectivity length)", begin,
                                conn.size()));
      std::vector<long long> cell(conn.begin() + begin, conn.begin() + offsets[c]);
      for (long long v : cell)
        if (v < 0 || v >= num_points)
          throw error(*conn_el, fmt::format("point index {} in cell {}", v, c),
                      fmt::format("a point index in 0..{}", num_points - 1));
      out.push_back(std::move(cell));
      begin = offsets[c];
    }
    if (begin != static_cast<long long>(conn.size()))
      throw error(*conn_el, fmt::format("{} connectivity values", conn.size()),
                  fmt::format("{} values, as the last offset says", begin));
    return out;
  }

  MeshData read() {
    std::string text = io_detail::read_text_file(path_, "VTP file");
    // A UTF-8 byte-order mark before the XML declaration (as some editors save), as in OFF, CSV
    // and TOML files: skipped.
    if (text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);
    const XmlElement root = io_detail::parse_xml(path_, text, {"AppendedData"}, kAsciiOnly);
    if (root.name != "VTKFile")
      throw error(root, fmt::format("root element <{}>", root.name), "a VTK XML file (<VTKFile>)");
    const std::string type = root.attribute("type").value_or("(none)");
    if (type != "PolyData")
      throw error(root, fmt::format("VTKFile type=\"{}\"", type), "type=\"PolyData\" (a .vtp file)");
    const XmlElement& poly = *single_child(root, "PolyData", true);
    const XmlElement& piece = *single_child(poly, "Piece", true);

    const long long num_points = count_attribute(piece, "NumberOfPoints");
    const long long num_polys = count_attribute(piece, "NumberOfPolys");
    const long long num_lines = count_attribute(piece, "NumberOfLines");
    const long long num_verts = count_attribute(piece, "NumberOfVerts");
    const long long num_strips = count_attribute(piece, "NumberOfStrips");
    if (num_strips > 0)
      throw error(piece, fmt::format("NumberOfStrips=\"{}\"", num_strips),
                  "triangles in <Polys> (triangle strips are not supported: apply ParaView's Triangulate)");
    if (num_verts > 0)
      throw error(piece, fmt::format("NumberOfVerts=\"{}\"", num_verts),
                  "no vertex cells: triangles in <Polys> (3D) or one closed polyline in <Lines> (2D)");
    constexpr long long kMaxCount = 1LL << 28;
    if (num_points > kMaxCount || num_polys > kMaxCount || num_lines > kMaxCount)
      throw error(piece, "a count above 2^28", "a mesh small enough to hold in memory");

    const XmlElement& points_el = *single_child(piece, "Points", true);
    const auto arrays = points_el.children_named("DataArray");
    if (arrays.size() != 1)
      throw error(points_el, fmt::format("<Points> with {} DataArrays", arrays.size()), "exactly one DataArray");
    const XmlElement& points_array = *arrays[0];
    const std::string components = points_array.attribute("NumberOfComponents").value_or("1");
    if (io_detail::trim(components) != "3")
      throw error(points_array, fmt::format("NumberOfComponents=\"{}\" for the points", components),
                  "3 (x y z)");
    const std::vector<double> xyz = doubles(points_array, 3 * static_cast<std::size_t>(num_points));

    std::vector<VtkField> fields = point_fields(piece, num_points);
    if (num_polys > 0) {
      MeshData mesh = read_surface(piece, num_points, num_polys, xyz);
      mesh.point_fields = std::move(fields);
      return mesh;
    }
    if (num_lines > 0) return read_ring(piece, num_points, num_lines, xyz, fields);
    throw error(piece, "a Piece with NumberOfPolys=\"0\" and NumberOfLines=\"0\"",
                "triangles in <Polys> (3D) or one closed polyline in <Lines> (2D)");
  }

 private:
  // The Piece's <PointData> arrays (none when absent), in point order.
  std::vector<VtkField> point_fields(const XmlElement& piece, long long num_points) const {
    std::vector<VtkField> out;
    const XmlElement* data = single_child(piece, "PointData", false);
    if (data == nullptr) return out;
    for (const XmlElement* array : data->children_named("DataArray")) {
      VtkField f;
      f.name = array_label(*array);
      const std::string comp = array->attribute("NumberOfComponents").value_or("1");
      const std::optional<long long> c = io_detail::parse_integer(io_detail::trim(comp));
      if (!c || *c < 1 || *c > 9)
        throw error(*array, fmt::format("NumberOfComponents=\"{}\"", comp), "an integer from 1 to 9");
      f.components = static_cast<int>(*c);
      f.values = doubles(*array, static_cast<std::size_t>(*c) * static_cast<std::size_t>(num_points));
      out.push_back(std::move(f));
    }
    return out;
  }

  MeshData read_surface(const XmlElement& piece, long long num_points, long long num_polys,
                        const std::vector<double>& xyz) const {
    const XmlElement& polys = *single_child(piece, "Polys", true);
    const auto polygons = cells(polys, num_polys, num_points);
    std::vector<std::array<int, 3>> triangles;
    triangles.reserve(polygons.size());
    for (std::size_t c = 0; c < polygons.size(); ++c) {
      if (polygons[c].size() != 3)
        throw error(polys, fmt::format("a polygon with {} vertices (cell {})", polygons[c].size(), c),
                    "triangles only (apply ParaView's Triangulate)");
      triangles.push_back({static_cast<int>(polygons[c][0]), static_cast<int>(polygons[c][1]),
                           static_cast<int>(polygons[c][2])});
    }
    Eigen::VectorXd positions = Eigen::Map<const Eigen::VectorXd>(xyz.data(), static_cast<Eigen::Index>(xyz.size()));
    return io_detail::make_surface_mesh(path_, static_cast<int>(num_points), std::move(triangles),
                                        std::move(positions));
  }

  MeshData read_ring(const XmlElement& piece, long long num_points, long long num_lines,
                     const std::vector<double>& xyz, const std::vector<VtkField>& fields) const {
    const XmlElement& lines = *single_child(piece, "Lines", true);
    if (num_lines != 1)
      throw error(piece, fmt::format("NumberOfLines=\"{}\"", num_lines), "one closed polyline (the 2D ring)");
    const std::vector<long long> line = cells(lines, num_lines, num_points)[0];
    const std::size_t n = static_cast<std::size_t>(num_points);
    if (line.size() != n + 1 || line.front() != line.back())
      throw error(lines, fmt::format("a polyline of {} indices over {} points", line.size(), n),
                  fmt::format("a closed polyline through every point once: {} indices, the last "
                              "repeating the first",
                              n + 1));
    std::vector<char> seen(n, 0);
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t p = static_cast<std::size_t>(line[k]);
      if (seen[p] != 0)
        throw error(lines, fmt::format("point {} visited twice by the polyline", p),
                    "a closed polyline through every point once");
      seen[p] = 1;
    }
    double scale = 0.0;
    for (std::size_t p = 0; p < n; ++p) scale = std::max({scale, std::abs(xyz[3 * p]), std::abs(xyz[3 * p + 1])});
    Eigen::VectorXd positions(2 * static_cast<Eigen::Index>(n));
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t p = static_cast<std::size_t>(line[k]);
      if (std::abs(xyz[3 * p + 2]) > 1e-9 * scale)
        throw error(piece, fmt::format("z = {} at point {}", xyz[3 * p + 2], p),
                    "a 2D ring in the plane z = 0");
      positions[2 * static_cast<Eigen::Index>(k)] = xyz[3 * p];
      positions[2 * static_cast<Eigen::Index>(k) + 1] = xyz[3 * p + 1];
    }
    MeshData mesh = io_detail::make_ring_mesh(path_, std::move(positions));
    for (const VtkField& f : fields) {  // in ring order
      VtkField g{f.name, f.components, std::vector<double>(f.values.size())};
      const auto c = static_cast<std::size_t>(f.components);
      for (std::size_t k = 0; k < n; ++k)
        for (std::size_t j = 0; j < c; ++j) g.values[c * k + j] = f.values[c * static_cast<std::size_t>(line[k]) + j];
      mesh.point_fields.push_back(std::move(g));
    }
    return mesh;
  }

  const std::filesystem::path& path_;
};

}  // namespace

MeshData read_vtp(const std::filesystem::path& path) { return VtpReader(path).read(); }

}  // namespace erythro
