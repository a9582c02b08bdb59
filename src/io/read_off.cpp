// OFF reader (3D surfaces only).
#include <algorithm>
#include <limits>
#include <string>

#include <fmt/format.h>

#include "erythro/core/error.hpp"
#include "erythro/io/mesh_io.hpp"
#include "mesh_validation.hpp"
#include "read_text_file.hpp"
#include "text_parsing.hpp"

namespace erythro {

MeshData read_off(const std::filesystem::path& path) {
  const std::string text = io_detail::read_text_file(path, "OFF file");
  const std::vector<std::string_view> lines = io_detail::split_lines(text);
  const auto input_error = [&](std::size_t line_index, const std::string& value, const std::string& allowed) {
    return InputError(fmt::format("{}:{}", path.string(), line_index + 1), value, allowed);
  };

  // Content tokens of line i: comments ('#' to the end of the line) removed.
  std::size_t i = 0;
  const auto next_tokens = [&](std::vector<std::string_view>& tokens) -> bool {
    for (; i < lines.size(); ++i) {
      std::string_view line = lines[i];
      const std::size_t hash = line.find('#');
      if (hash != std::string_view::npos) line = line.substr(0, hash);
      tokens = io_detail::split_whitespace(line);
      if (!tokens.empty()) return true;
    }
    return false;
  };
  std::vector<std::string_view> tokens;

  // Header: "OFF", with the counts either on the same line or on the next.
  if (!next_tokens(tokens)) throw input_error(lines.size() - 1, "(empty file)", "an OFF file starting with \"OFF\"");
  std::string_view first = tokens[0];
  if (first.size() >= 3 && first.substr(0, 3) == "\xEF\xBB\xBF") first.remove_prefix(3);
  if (first != "OFF")
    throw input_error(i, io_detail::quote(first),
         "the header \"OFF\" (plain OFF only: no COFF/NOFF/4OFF variants, no binary OFF)");
  tokens.erase(tokens.begin());
  if (tokens.empty()) {
    ++i;
    if (!next_tokens(tokens))
      throw input_error(lines.size() - 1, "end of file", "a counts line \"vertices faces edges\" after \"OFF\"");
  }
  const std::size_t counts_line = i;
  if (tokens.size() < 2 || tokens.size() > 3)
    throw input_error(counts_line, fmt::format("{} values", tokens.size()),
         "a counts line \"vertices faces edges\" (3 non-negative integers)");
  const std::optional<long long> nv_read = io_detail::parse_integer(tokens[0]);
  const std::optional<long long> nf_read = io_detail::parse_integer(tokens[1]);
  constexpr long long kMaxCount = std::numeric_limits<int>::max() / 3;
  if (!nv_read || *nv_read < 0 || *nv_read > kMaxCount)
    throw input_error(counts_line, io_detail::quote(tokens[0]), "a non-negative integer vertex count");
  if (!nf_read || *nf_read < 0 || *nf_read > kMaxCount)
    throw input_error(counts_line, io_detail::quote(tokens[1]), "a non-negative integer face count");
  const int nv = static_cast<int>(*nv_read);
  const int nf = static_cast<int>(*nf_read);
  ++i;
  // Every vertex and face takes a line: the arrays are sized by what the file can hold, not by
  // the counts alone (a header claiming 715 827 882 vertices once allocated gigabytes); a file
  // shorter than its counts ends in the reading loops' "end of file after ..." error.
  const std::size_t lines_left = lines.size() - std::min(lines.size(), i);
  const auto capacity = [lines_left](int count) { return std::min(static_cast<std::size_t>(count), lines_left); };

  // Vertices: exactly 3 finite coordinates (um) per line.
  Eigen::VectorXd positions(3 * static_cast<Eigen::Index>(capacity(nv)));
  for (int v = 0; v < nv; ++v, ++i) {
    if (!next_tokens(tokens))
      throw input_error(lines.size() - 1, fmt::format("end of file after {} of {} vertices", v, nv),
           fmt::format("{} vertex lines and {} face lines, as the counts on line {} say", nv, nf,
                       counts_line + 1));
    if (tokens.size() != 3)
      throw input_error(i, fmt::format("{} values for vertex {}", tokens.size(), v),
           fmt::format("3 coordinates x y z (vertex {} of {})", v, nv));
    for (int k = 0; k < 3; ++k) {
      const std::optional<double> x = io_detail::parse_double(tokens[k]);
      if (!x || !std::isfinite(*x))
        throw input_error(i, io_detail::quote(tokens[k]), fmt::format("a finite coordinate of vertex {}", v));
      positions[3 * v + k] = *x;
    }
  }

  // Faces: "3 a b c" with indices in 0..nv-1.
  std::vector<std::array<int, 3>> triangles;
  triangles.reserve(capacity(nf));
  for (int f = 0; f < nf; ++f, ++i) {
    if (!next_tokens(tokens))
      throw input_error(lines.size() - 1, fmt::format("end of file after {} of {} faces", f, nf),
           fmt::format("{} face lines, as the counts on line {} say", nf, counts_line + 1));
    const std::optional<long long> size = io_detail::parse_integer(tokens[0]);
    if (!size || *size < 1)
      throw input_error(i, io_detail::quote(tokens[0]), fmt::format("the vertex count of face {} (3)", f));
    if (*size != 3)
      throw input_error(i, fmt::format("a polygon with {} vertices (face {})", *size, f),
           "triangles only (faces \"3 a b c\")");
    if (tokens.size() != 4)
      throw input_error(i, fmt::format("{} values for face {}", tokens.size(), f),
           "\"3 a b c\": the count 3 and three vertex indices (no colours)");
    std::array<int, 3> tri{};
    for (int k = 0; k < 3; ++k) {
      const std::optional<long long> index = io_detail::parse_integer(tokens[k + 1]);
      if (!index || *index < 0 || *index >= nv)
        throw input_error(i, io_detail::quote(tokens[k + 1]),
             fmt::format("a vertex index in 0..{} (face {})", nv - 1, f));
      tri[k] = static_cast<int>(*index);
    }
    triangles.push_back(tri);
  }
  if (next_tokens(tokens))
    throw input_error(i, io_detail::quote(tokens[0]),
         fmt::format("nothing after the {} faces the counts on line {} announce", nf, counts_line + 1));

  return io_detail::make_surface_mesh(path, nv, std::move(triangles), std::move(positions));
}

}  // namespace erythro
