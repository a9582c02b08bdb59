#include "erythro/config/rest_start.hpp"

#include <algorithm>
#include <array>
#include <cctype>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "erythro/core/error.hpp"

namespace erythro {
namespace {

constexpr std::array<std::string_view, 3> kConcavities = {"biconcave", "convex", "cup"};
constexpr std::array<std::string_view, 4> kBranches3 = {"oblate-axisymmetric", "triaxial", "prolate", "spherical"};
constexpr std::array<std::string_view, 2> kBranches2 = {"oblate", "circular"};

bool ends_with_ci(std::string_view s, std::string_view suffix) {
  if (s.size() < suffix.size()) return false;
  return std::equal(suffix.begin(), suffix.end(), s.end() - static_cast<std::ptrdiff_t>(suffix.size()),
                    [](char a, char b) { return a == std::tolower(static_cast<unsigned char>(b)); });
}

template <std::size_t N>
bool contains(const std::array<std::string_view, N>& words, std::string_view w) {
  return std::find(words.begin(), words.end(), w) != words.end();
}

template <std::size_t N>
std::string joined(const std::array<std::string_view, N>& words) {
  return fmt::format("{}", fmt::join(words, ", "));
}

}  // namespace

std::string StartSpec::label() const {
  switch (kind) {
    case Kind::Sphere: return "sphere";
    case Kind::Preset: return "preset:" + value;
    case Kind::File: return value;
  }
  return value;
}

StartSpec parse_start(std::string_view text, std::string_view field) {
  const std::string allowed =
      "sphere (the perturbed circle/sphere), preset:NAME (minimise first with preset NAME's coefficients, e.g. "
      "preset:T3.3) or a mesh file ending in .vtp or .off (e.g. an earlier run's shape.vtp)";
  if (text == "sphere" || text == "circle") return {};
  if (text.starts_with("preset:")) {
    const std::string_view name = text.substr(7);
    if (name.empty()) throw InputError(std::string(field), std::string(text), "preset:NAME with a preset's name; " + allowed);
    return {StartSpec::Kind::Preset, std::string(name)};
  }
  if (ends_with_ci(text, ".vtp") || ends_with_ci(text, ".off")) return {StartSpec::Kind::File, std::string(text)};
  throw InputError(std::string(field), text.empty() ? std::string("(empty)") : std::string(text), allowed);
}

std::string ShapeClass::text() const { return concavity + " " + branch; }

ShapeClass parse_shape_class(std::string_view text, int dim, std::string_view field) {
  const std::string allowed =
      dim == 2 ? fmt::format("\"CONCAVITY BRANCH\" with CONCAVITY one of {} and a 2D BRANCH, one of {} (e.g. \"biconcave oblate\")",
                             joined(kConcavities), joined(kBranches2))
               : fmt::format("\"CONCAVITY BRANCH\" with CONCAVITY one of {} and a 3D BRANCH, one of {} (e.g. \"biconcave "
                             "oblate-axisymmetric\")",
                             joined(kConcavities), joined(kBranches3));
  const auto space = text.find(' ');
  if (space == std::string_view::npos) throw InputError(std::string(field), std::string(text), allowed);
  ShapeClass c{std::string(text.substr(0, space)), std::string(text.substr(space + 1))};
  const bool branch_ok = dim == 2 ? contains(kBranches2, c.branch) : contains(kBranches3, c.branch);
  if (!contains(kConcavities, c.concavity) || !branch_ok) throw InputError(std::string(field), std::string(text), allowed);
  return c;
}

}  // namespace erythro
