#include "erythro/config/model_parameters.hpp"

#include <cmath>
#include <string>

#include <fmt/format.h>

#include "erythro/config/coefficient_table.hpp"
#include "erythro/core/error.hpp"
#include "erythro/mesh/generators.hpp"

namespace erythro {
namespace {

// The nearest geodesic sphere counts below and above n (0 when there is none below).
void nearest_sphere_counts(int n, int& below, int& above) {
  below = 0;
  above = n + 1;
  for (int c = n - 1; c > 2; --c) {
    if (is_geodesic_sphere_count(c)) {
      below = c;
      break;
    }
  }
  while (!is_geodesic_sphere_count(above)) ++above;
}

}  // namespace

std::string to_string(CoefficientScaling s) {
  switch (s) {
    case CoefficientScaling::None: return "none";
    case CoefficientScaling::MultiplyByN: return "multiply_by_n";
    case CoefficientScaling::DivideByN: return "divide_by_n";
  }
  return "unknown";
}

CoefficientScaling parse_coefficient_scaling(const std::string& text, const std::string& field) {
  if (text == "none") return CoefficientScaling::None;
  if (text == "multiply_by_n") return CoefficientScaling::MultiplyByN;
  if (text == "divide_by_n") return CoefficientScaling::DivideByN;
  throw InputError(field, text,
                   "one of: none (coefficients are per interaction), multiply_by_n (k = k_base * N), "
                   "divide_by_n (k = k / N)");
}

void ModelParameters::validate(bool check_count) const {
  if (dim != 2 && dim != 3) throw InputError("dim", std::to_string(dim), "2 (ring) or 3 (surface)");
  const bool two_d = dim == 2;

  if (two_d) {
    if (n < 3) throw InputError("n", std::to_string(n), "an integer >= 3 (a 2D ring needs at least 3 particles)");
  } else if (check_count && !is_geodesic_sphere_count(n)) {
    int below = 0, above = 0;
    if (n < 1'000'000'000) nearest_sphere_counts(n < 3 ? 3 : n, below, above);
    const std::string nearest =
        above > 0 ? (below > 0 ? fmt::format("; nearest: {} and {}", below, above) : fmt::format("; nearest: {}", above))
                  : std::string();
    throw InputError("n", std::to_string(n),
                     "a 3D particle count realised by a geodesic icosahedral sphere, 10k^2+2 (class I: 12, 42, "
                     "92, 162, ...) or 30k^2+2 (class II: 32, 122, 272, 482, ..., 1922, ..., 7682)" + nearest);
  }

  if (!std::isfinite(radius_um) || !(radius_um > 0.0))
    throw InputError("radius", fmt::format("{:g} um", radius_um), "a positive, finite length");

  const char* reduction_symbol = two_d ? "R_A" : "R_V";
  if (!(reduction > 0.0 && reduction <= 1.0))
    throw InputError(reduction_symbol, fmt::format("{:g}", reduction),
                     fmt::format("a ratio in (0, 1] (target {} over the initial {}'s)", two_d ? "area" : "volume",
                                 two_d ? "circle" : "sphere"));

  for (const CoefficientRow* row : coefficient_rows(dim)) check_coefficient(*row, *this);

  if (!(alpha0_deg > 0.0 && alpha0_deg < 360.0))
    throw InputError("alpha0", fmt::format("{:g} deg", alpha0_deg), "an angle in (0, 360) degrees; 180 = flat");

  if (scaling != CoefficientScaling::None && scaling != CoefficientScaling::MultiplyByN &&
      scaling != CoefficientScaling::DivideByN)
    throw InputError("scaling", std::to_string(static_cast<int>(scaling)), "none, multiply_by_n or divide_by_n");
  morphology.validate(dim);
}

double ModelParameters::local_factor() const {
  switch (scaling) {
    case CoefficientScaling::None: return 1.0;
    case CoefficientScaling::MultiplyByN: return static_cast<double>(n);
    case CoefficientScaling::DivideByN: return 1.0 / static_cast<double>(n);
  }
  return 1.0;
}

}  // namespace erythro
