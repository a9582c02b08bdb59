#pragma once
// How a resting shape starts, and the class of shape a preset's case is expected to rest as.
// A preset names its default start (data/presets.toml `start`), a case file may give `[run] start`
// and the rest commands `--start`; scenario/rest_branches.hpp runs them.
#include <optional>
#include <string>
#include <string_view>

namespace erythro {

// "sphere": the perturbed circle/sphere (2D: "circle" is read the same); "preset:NAME": minimise
// first with preset NAME's coefficients, then with the run's (a continuation to another branch);
// a mesh file (a path ending in .vtp or .off): start from that shape.
struct StartSpec {
  enum class Kind { Sphere, Preset, File };
  Kind kind = Kind::Sphere;
  std::string value;           // the preset's name or the file's path; empty for the sphere
  std::string label() const;   // "sphere", "preset:T3.3", the path
  bool operator==(const StartSpec&) const = default;
};

// Parses the forms above. Anything else throws InputError(field, text, what is allowed). Does not
// check that the preset exists or that the file can be read (that is the caller's, with the
// preset list and the model at hand).
StartSpec parse_start(std::string_view text, std::string_view field);

// The class of a resting shape as ShapeMetrics measures it (analysis/shape_metrics.hpp): its
// concavity ("biconcave", "convex", "cup") and branch (3D "oblate-axisymmetric", "triaxial",
// "prolate", "spherical"; 2D "oblate", "circular").
struct ShapeClass {
  std::string concavity, branch;
  std::string text() const;    // "biconcave oblate-axisymmetric"
  bool operator==(const ShapeClass&) const = default;
};

// "CONCAVITY BRANCH", e.g. "biconcave oblate-axisymmetric" (3D) or "biconcave oblate" (2D), with
// the words of that dimension; anything else throws InputError(field, text, the words allowed).
ShapeClass parse_shape_class(std::string_view text, int dim, std::string_view field);

}  // namespace erythro
