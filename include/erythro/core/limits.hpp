#pragma once
// erythro's explicit size and plausibility limits, in one place. Each is far beyond what a
// study of a red blood cell needs and far below what exhausts a machine; inputs past them are
// refused before any computation, with a message naming the limit.
namespace erythro::limits {

// Particles of one membrane (3D geodesic spheres: 30 722 is the largest mesh studied so far; the
// next geodesic counts, 122 882 and 491 522, are allowed).
inline constexpr long long kMaxParticles = 2'000'000;
// Load steps of one scenario (indentation depths, bead separations): one minimisation each.
inline constexpr long long kMaxLoadSteps = 10'000;
// Cases of one study (a grid's product of value counts).
inline constexpr long long kMaxStudyCases = 100'000;
// |coordinate| of a mesh read from a file, um: 10 cm (a red blood cell is ~8 um across; a vertex
// at 1e23 um made `measure` run for 15 s, at 1e100 um the energies overflowed).
inline constexpr double kMaxCoordinateUm = 1e5;
// Lengths of probes and beads, um: up to 1 mm (colloidal AFM probes reach ~100 um).
inline constexpr double kMaxProbeLengthUm = 1e3;
// Width of a rendered picture, px.
inline constexpr int kMaxRenderWidthPx = 20'000;

}  // namespace erythro::limits
