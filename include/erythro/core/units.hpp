#pragma once
// erythro's one unit system. Every quantity inside the library is expressed in these units;
// conversion happens only at the edges (configuration parsing and output writing).
//
//   length  : micrometre (um)
//   force   : piconewton (pN)
//   time    : second (s)
//   energy  : pN*um = 1e-18 J
//
// Derived units used by the CGPM coefficients:
//   stretch stiffness k_L, k_l      : pN/um      (1 N/m    = 1e6  pN/um)
//   bending coefficient k_B, k_b    : pN*um/rad  (1 J/rad  = 1e18 pN*um)
//   local area stiffness k_A        : pN/um^3    (1 J/m^4  = 1e-6 pN/um^3)
//   global penalties k_V, k_a       : pN*um      (1 J      = 1e18 pN*um)
//   pressure / 3D Young's modulus   : pN/um^2    (1 Pa     = 1 pN/um^2)
namespace erythro::units {

// Length
inline constexpr double um = 1.0;
inline constexpr double m = 1e6;
inline constexpr double mm = 1e3;
inline constexpr double nm = 1e-3;
// Force
inline constexpr double pN = 1.0;
inline constexpr double N = 1e12;
inline constexpr double nN = 1e3;
inline constexpr double uN = 1e6;
// Energy
inline constexpr double pN_um = 1.0;
inline constexpr double J = 1e18;
// Time
inline constexpr double s = 1.0;
// Pressure / Young's modulus (3D): pN/um^2
inline constexpr double Pa = 1.0;
inline constexpr double kPa = 1e3;

// Conversions to SI for output columns.
inline constexpr double to_joule(double e_pN_um) { return e_pN_um / J; }
inline constexpr double to_nanonewton(double f_pN) { return f_pN / nN; }
inline constexpr double to_kilopascal(double p_pN_per_um2) { return p_pN_per_um2 / kPa; }

}  // namespace erythro::units
