#pragma once
#include <string>
#include <string_view>

namespace erythro {

// Physical kinds a configuration value can have. Each accepts a fixed set of unit spellings
// (listed by allowed_units) and is converted to erythro's internal units (core/units.hpp).
enum class QuantityKind {
  Length,            // internal um;        accepts m, mm, um, nm
  Force,             // internal pN;        accepts N, nN, pN
  Energy,            // internal pN*um;     accepts J, pN*um, pN um, kBT (at 310 K)
  BendingStiffness,  // internal pN*um/rad; accepts J/rad, J, pN*um/rad, pN*um
  StretchStiffness,  // internal pN/um;     accepts N/m, mN/m, uN/m, pN/um, pN/nm
  AreaStiffness,     // internal pN/um^3;   accepts J/m^4, N/m^3, pN/um^3. (The thesis prints
                     //                     k_A in "N/m^2"; that is refused with an explanation.)
  Pressure,          // internal pN/um^2;   accepts Pa, kPa, MPa, pN/um^2 (a volume stiffness, a 3D modulus)
  LineBending,       // internal pN*um^2;   accepts J*m, N*m^2, pN*um^2 (a 2D ring's bending modulus)
  Angle,             // internal degrees;   accepts deg, rad
  Time,              // internal s;         accepts s, ms, us
  Dimensionless,     // a bare number
};

// Human-readable list of accepted units for the kind, e.g. "N/m, mN/m, uN/m, pN/um, pN/nm".
std::string allowed_units(QuantityKind kind);
std::string_view internal_unit(QuantityKind kind);

// Parses "<number> <unit>" (space optional: "5um", "2.1e-4 N/m") into internal units.
// Dimensionless: a bare number. Throws InputError naming `field`, the text given, and the
// allowed units when the unit is missing, unknown or of the wrong kind, or the number is not
// finite.
double parse_quantity(std::string_view text, QuantityKind kind, std::string_view field);

// The unit a table column's name carries, as erythro's CSV files and a user's measured curve name
// them: the last '_'-separated part ("depth_nm" -> "nm", "force_pN" -> "pN"), "X_per_Y" for a
// quotient ("k_L_N_per_m" -> "N/m"), or a bracketed unit at the end ("force (pN)", "depth [nm]");
// "" when the name carries none that erythro knows (a dimensionless column, e.g. "reduced_volume").
std::string column_unit(std::string_view column);

// The factor that turns a value of column `from` into the unit of column `to` (both naming their
// units, column_unit): e.g. "force_pN" -> "resultant_force_nN" is 1e-3; 1 when neither names one.
// Throws InputError naming `field` and `from` when only one of them names a unit, or the two
// units measure different quantities.
double column_conversion(std::string_view from, std::string_view to, std::string_view field);

}  // namespace erythro
