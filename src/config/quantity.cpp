#include "erythro/config/quantity.hpp"

#include <charconv>
#include <cmath>
#include <numbers>
#include <span>
#include <string>
#include <system_error>

#include <fmt/format.h>

#include "erythro/core/error.hpp"
#include "erythro/core/units.hpp"

namespace erythro {
namespace {

// One accepted spelling: internal value = number * multiply / divide. Factors below one are
// written as a division by a power of ten so that e.g. "10 nm" gives 10 / 1000 (correctly
// rounded) rather than 10 * 0.001.
struct UnitSpelling {
  std::string_view spelling;  // normalised form (see normalise_unit)
  double multiply;
  double divide;
};

// Boltzmann constant times body temperature (310 K), in pN*um.
constexpr double kBT_310 = 1.380649e-23 * 310.0 * units::J;

// Combined factors are written out so each conversion is a single correctly rounded operation:
// 1 N/m = 1e12 pN / 1e6 um = 1e6 pN/um; 1 J/m^4 = 1e18 pN*um / 1e24 um^4 = 1e-6 pN/um^3;
// 1 N/m^3 = 1e12 pN / 1e18 um^3 = 1e-6 pN/um^3.
constexpr UnitSpelling kLength[] = {
    {"m", units::m, 1.0},
    {"mm", units::mm, 1.0},
    {"um", units::um, 1.0},
    {"nm", 1.0, 1e3},
};
constexpr UnitSpelling kForce[] = {
    {"N", units::N, 1.0},
    {"nN", units::nN, 1.0},
    {"pN", units::pN, 1.0},
};
constexpr UnitSpelling kEnergy[] = {
    {"J", units::J, 1.0},
    {"pN*um", units::pN_um, 1.0},
    {"kBT", kBT_310, 1.0},
};
constexpr UnitSpelling kBending[] = {
    {"J/rad", units::J, 1.0},
    {"J", units::J, 1.0},
    {"pN*um/rad", units::pN_um, 1.0},
    {"pN*um", units::pN_um, 1.0},
};
constexpr UnitSpelling kStretch[] = {
    {"N/m", 1e6, 1.0},
    {"mN/m", 1e3, 1.0},
    {"uN/m", 1.0, 1.0},
    {"pN/um", 1.0, 1.0},
    {"pN/nm", 1e3, 1.0},
};
constexpr UnitSpelling kArea[] = {
    {"J/m^4", 1.0, 1e6},
    {"N/m^3", 1.0, 1e6},
    {"pN/um^3", 1.0, 1.0},
};
// 1 Pa = 1 pN/um^2; 1 J*m = 1e18 pN*um * 1e6 um = 1e24 pN*um^2 (= 1 N*m^2).
constexpr UnitSpelling kPressure[] = {
    {"Pa", 1.0, 1.0},
    {"kPa", 1e3, 1.0},
    {"MPa", 1e6, 1.0},
    {"pN/um^2", 1.0, 1.0},
};
constexpr UnitSpelling kLineBending[] = {
    {"J*m", 1e24, 1.0},
    {"N*m^2", 1e24, 1.0},
    {"pN*um^2", 1.0, 1.0},
};
constexpr UnitSpelling kAngle[] = {
    {"deg", 1.0, 1.0},
    {"rad", 180.0, std::numbers::pi},
};
constexpr UnitSpelling kTime[] = {
    {"s", units::s, 1.0},
    {"ms", 1.0, 1e3},
    {"us", 1.0, 1e6},
};

std::span<const UnitSpelling> spellings(QuantityKind kind) {
  switch (kind) {
    case QuantityKind::Length: return kLength;
    case QuantityKind::Force: return kForce;
    case QuantityKind::Energy: return kEnergy;
    case QuantityKind::BendingStiffness: return kBending;
    case QuantityKind::StretchStiffness: return kStretch;
    case QuantityKind::AreaStiffness: return kArea;
    case QuantityKind::Pressure: return kPressure;
    case QuantityKind::LineBending: return kLineBending;
    case QuantityKind::Angle: return kAngle;
    case QuantityKind::Time: return kTime;
    case QuantityKind::Dimensionless: return {};
  }
  return {};
}

constexpr QuantityKind kAllKinds[] = {
    QuantityKind::Length,           QuantityKind::Force,           QuantityKind::Energy,
    QuantityKind::BendingStiffness, QuantityKind::StretchStiffness, QuantityKind::AreaStiffness,
    QuantityKind::Pressure,         QuantityKind::LineBending,      QuantityKind::Angle,
    QuantityKind::Time,
};

std::string_view kind_name(QuantityKind kind) {
  switch (kind) {
    case QuantityKind::Length: return "length";
    case QuantityKind::Force: return "force";
    case QuantityKind::Energy: return "energy";
    case QuantityKind::BendingStiffness: return "bending stiffness";
    case QuantityKind::StretchStiffness: return "stretch stiffness";
    case QuantityKind::AreaStiffness: return "area stiffness";
    case QuantityKind::Pressure: return "pressure";
    case QuantityKind::LineBending: return "line bending modulus";
    case QuantityKind::Angle: return "angle";
    case QuantityKind::Time: return "time";
    case QuantityKind::Dimensionless: return "dimensionless number";
  }
  return "quantity";
}

// "a length", "an energy", ...
std::string with_article(std::string_view noun) {
  const bool vowel = !noun.empty() && std::string_view("aeiou").find(noun.front()) != std::string_view::npos;
  return fmt::format("{} {}", vowel ? "an" : "a", noun);
}

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

std::string_view trim(std::string_view s) {
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

// Maps the accepted variants onto one spelling: "µm"/"μm" -> "um"; "pN um", "pN.um", "pN·um",
// "pN * um" -> "pN*um"; spaces around '/' and '^' dropped.
std::string normalise_unit(std::string_view unit) {
  std::string mapped;
  for (std::size_t i = 0; i < unit.size(); ++i) {
    const std::string_view rest = unit.substr(i);
    if (rest.starts_with("\xC2\xB5") || rest.starts_with("\xCE\xBC")) {  // micro sign, Greek mu
      mapped += 'u';
      ++i;
    } else if (rest.starts_with("\xC2\xB7")) {  // middle dot
      mapped += '*';
      ++i;
    } else if (unit[i] == '.') {
      mapped += '*';
    } else if (is_space(unit[i])) {
      mapped += ' ';
    } else {
      mapped += unit[i];
    }
  }
  std::string out;
  for (std::size_t i = 0; i < mapped.size(); ++i) {
    if (mapped[i] != ' ') {
      out += mapped[i];
      continue;
    }
    std::size_t j = i;
    while (j < mapped.size() && mapped[j] == ' ') ++j;
    const bool after_operator = !out.empty() && (out.back() == '*' || out.back() == '/' || out.back() == '^');
    const bool before_operator = j < mapped.size() && (mapped[j] == '*' || mapped[j] == '/' || mapped[j] == '^');
    if (!after_operator && !before_operator) out += '*';
    i = j - 1;
  }
  return out;
}

const UnitSpelling* find_spelling(QuantityKind kind, std::string_view unit) {
  for (const UnitSpelling& u : spellings(kind))
    if (u.spelling == unit) return &u;
  return nullptr;
}

}  // namespace

std::string allowed_units(QuantityKind kind) {
  if (kind == QuantityKind::Dimensionless) return "a bare number (no unit)";
  std::string out;
  for (const UnitSpelling& u : spellings(kind)) {
    if (!out.empty()) out += ", ";
    out += u.spelling;
  }
  return out;
}

std::string_view internal_unit(QuantityKind kind) {
  switch (kind) {
    case QuantityKind::Length: return "um";
    case QuantityKind::Force: return "pN";
    case QuantityKind::Energy: return "pN*um";
    case QuantityKind::BendingStiffness: return "pN*um/rad";
    case QuantityKind::StretchStiffness: return "pN/um";
    case QuantityKind::AreaStiffness: return "pN/um^3";
    case QuantityKind::Pressure: return "pN/um^2";
    case QuantityKind::LineBending: return "pN*um^2";
    case QuantityKind::Angle: return "deg";
    case QuantityKind::Time: return "s";
    case QuantityKind::Dimensionless: return "";
  }
  return "";
}

double parse_quantity(std::string_view text, QuantityKind kind, std::string_view field) {
  const std::string field_name(field);
  const std::string value(text);
  const bool dimensionless = kind == QuantityKind::Dimensionless;
  const std::string expected =
      dimensionless ? std::string("a finite bare number (no unit)")
                    : fmt::format("a finite number followed by {} unit ({})", with_article(kind_name(kind)),
                                  allowed_units(kind));

  std::string_view s = trim(text);
  if (s.starts_with('+')) s.remove_prefix(1);
  double number = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), number);
  if (ec == std::errc::result_out_of_range)
    throw InputError(field_name, value, "the number is out of range (not finite); expected " + expected);
  if (ec != std::errc() || end == s.data()) throw InputError(field_name, value, "not a number; expected " + expected);
  if (!std::isfinite(number)) throw InputError(field_name, value, "the number is not finite; expected " + expected);

  const std::string_view unit_text = trim(s.substr(static_cast<std::size_t>(end - s.data())));
  if (dimensionless) {
    if (!unit_text.empty()) throw InputError(field_name, value, "expected a bare number without a unit");
    return number;
  }
  if (unit_text.empty())
    throw InputError(field_name, value, fmt::format("missing unit; allowed: {}", allowed_units(kind)));

  const std::string unit = normalise_unit(unit_text);
  if (const UnitSpelling* u = find_spelling(kind, unit)) {
    const double internal = number * u->multiply / u->divide;
    if (!std::isfinite(internal))
      throw InputError(field_name, value, fmt::format("out of range: not finite in {}", internal_unit(kind)));
    return internal;
  }

  if (kind == QuantityKind::AreaStiffness && (unit == "N/m^2" || unit == "Pa")) {
    throw InputError(field_name, value,
                     "the thesis prints k_A in N/m^2, but with E_A = k_A/2 (A - A0)^2 an energy "
                     "needs k_A in J/m^4 (= N/m^3); erythro reads the printed number as J/m^4, so write e.g. "
                     "\"1.4e11 J/m^4\" (allowed: " + allowed_units(kind) + ")");
  }
  for (QuantityKind other : kAllKinds) {
    if (other != kind && find_spelling(other, unit) != nullptr) {
      throw InputError(field_name, value,
                       fmt::format("'{}' is a unit of {}, but {} is expected; allowed: {}", unit_text,
                                   kind_name(other), with_article(kind_name(kind)), allowed_units(kind)));
    }
  }
  throw InputError(field_name, value,
                   fmt::format("unknown unit '{}' for {}; allowed: {}", unit_text, with_article(kind_name(kind)),
                               allowed_units(kind)));
}

namespace {

// The kind and spelling of a unit text (normalised), or nullptr.
const UnitSpelling* any_spelling(std::string_view unit, QuantityKind* kind) {
  for (QuantityKind k : kAllKinds)
    if (const UnitSpelling* u = find_spelling(k, unit)) {
      if (kind) *kind = k;
      return u;
    }
  return nullptr;
}

}  // namespace

std::string column_unit(std::string_view column) {
  const std::string_view c = trim(column);
  if (!c.empty() && (c.back() == ')' || c.back() == ']')) {
    const char open = c.back() == ')' ? '(' : '[';
    const std::size_t at = c.rfind(open);
    if (at != std::string_view::npos) {
      const std::string unit = normalise_unit(trim(c.substr(at + 1, c.size() - at - 2)));
      if (any_spelling(unit, nullptr)) return unit;
    }
    return "";
  }
  const std::size_t per = c.rfind("_per_");
  if (per != std::string_view::npos) {
    const std::size_t start = c.rfind('_', per == 0 ? 0 : per - 1);
    const std::string_view num = c.substr(start == std::string_view::npos ? 0 : start + 1,
                                          per - (start == std::string_view::npos ? 0 : start + 1));
    const std::string unit = std::string(num) + "/" + std::string(c.substr(per + 5));
    if (any_spelling(unit, nullptr)) return unit;
  }
  const std::size_t us = c.rfind('_');
  if (us == std::string_view::npos) return "";
  const std::string unit = normalise_unit(c.substr(us + 1));
  return any_spelling(unit, nullptr) ? unit : "";
}

double column_conversion(std::string_view from, std::string_view to, std::string_view field) {
  const std::string uf = column_unit(from), ut = column_unit(to);
  const std::string fname(field), fvalue(from);
  if (uf.empty() && ut.empty()) return 1.0;
  if (uf.empty() || ut.empty())
    throw InputError(fname, fvalue,
                     uf.empty() ? fmt::format("a column whose name ends in its unit, as {} does (e.g. \"depth_nm\", "
                                              "\"force (pN)\")",
                                              std::string(to))
                                : fmt::format("a dimensionless column, as {} is", std::string(to)));
  // Both in one kind (a unit may be spelt in two, e.g. J: energy and bending stiffness).
  for (QuantityKind k : kAllKinds) {
    const UnitSpelling* a = find_spelling(k, uf);
    const UnitSpelling* b = find_spelling(k, ut);
    if (a && b) return (a->multiply / a->divide) / (b->multiply / b->divide);
  }
  QuantityKind kf = QuantityKind::Dimensionless, kt = QuantityKind::Dimensionless;
  any_spelling(uf, &kf);
  any_spelling(ut, &kt);
  throw InputError(fname, fvalue,
                   fmt::format("a column of {} (as {}, in {}), not {} ({})", with_article(kind_name(kt)), std::string(to), ut,
                               with_article(kind_name(kf)), uf));
}

}  // namespace erythro
