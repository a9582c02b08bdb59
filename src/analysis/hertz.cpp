#include "erythro/analysis/hertz.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include <fmt/format.h>

#include "erythro/core/error.hpp"

namespace erythro {
namespace {

constexpr double kPi = std::numbers::pi;

struct NamedModel {
  HertzModel model;
  const char* name;
};
constexpr NamedModel kModels[] = {
    {HertzModel::Hertz, "hertz"},
    {HertzModel::DimitriadisThesis, "dimitriadis"},
    {HertzModel::DimitriadisBonded, "dimitriadis_bonded"},
    {HertzModel::DimitriadisNonBonded, "dimitriadis_nonbonded"},
    {HertzModel::Briscoe, "briscoe"},
    {HertzModel::Bilodeau, "bilodeau"},
    {HertzModel::Rico, "rico"},
    {HertzModel::RicoThesis, "rico_thesis"},
};

std::string model_names() {
  std::string s;
  for (const auto& m : kModels) s += (s.empty() ? "" : ", ") + std::string(m.name);
  return s;
}

// Dimitriadis et al., Biophys. J. 82 (2002) 2798, Eqs. 12-13: correction
// 1 - 2 a0/pi chi + 4 a0^2/pi^2 chi^2 - 8/pi^3 (a0^3 + 4 pi^2 b0 / 15) chi^3
//   + 16 a0/pi^4 (a0^3 + 3 pi^2 b0 / 5) chi^4,  chi = sqrt(R delta) / h,
// with, bonded:     a0 = -(1.2876 - 1.4678 nu + 1.3442 nu^2) / (1 - nu),
//                   b0 =  (0.6387 - 1.0277 nu + 1.5164 nu^2) / (1 - nu);
//       non-bonded: a0 = -0.347 (3 - 2 nu) / (1 - nu),  b0 = 0.056 (5 - 2 nu) / (1 - nu).
double dimitriadis_correction(bool bonded, double nu, double chi) {
  const double a0 = bonded ? -(1.2876 - 1.4678 * nu + 1.3442 * nu * nu) / (1 - nu) : -0.347 * (3 - 2 * nu) / (1 - nu);
  const double b0 = bonded ? (0.6387 - 1.0277 * nu + 1.5164 * nu * nu) / (1 - nu) : 0.056 * (5 - 2 * nu) / (1 - nu);
  const double pi2 = kPi * kPi, pi3 = pi2 * kPi, pi4 = pi2 * pi2;
  return 1 - 2 * a0 / kPi * chi + 4 * a0 * a0 / pi2 * chi * chi -
         8 / pi3 * (a0 * a0 * a0 + 4 * pi2 * b0 / 15) * chi * chi * chi +
         16 * a0 / pi4 * (a0 * a0 * a0 + 3 * pi2 * b0 / 5) * chi * chi * chi * chi;
}

}  // namespace

std::string to_string(HertzModel model) {
  for (const auto& m : kModels)
    if (m.model == model) return m.name;
  return "?";
}

HertzModel parse_hertz_model(const std::string& text, const std::string& field) {
  for (const auto& m : kModels)
    if (text == m.name) return m.model;
  throw InputError(field, text, "one of: " + model_names());
}

const std::vector<HertzModel>& all_hertz_models() {
  static const std::vector<HertzModel> all = [] {
    std::vector<HertzModel> v;
    for (const auto& m : kModels) v.push_back(m.model);
    return v;
  }();
  return all;
}

bool is_spherical(HertzModel model) {
  return model == HertzModel::Hertz || model == HertzModel::DimitriadisThesis ||
         model == HertzModel::DimitriadisBonded || model == HertzModel::DimitriadisNonBonded;
}

void HertzGeometry::validate(HertzModel model) const {
  const std::string m = to_string(model);
  if (!(nu >= 0 && nu <= 0.5)) throw InputError("nu", fmt::format("{}", nu), "Poisson's ratio in [0, 0.5]");
  if (model == HertzModel::DimitriadisThesis && nu != 0.5)
    throw InputError("nu", fmt::format("{}", nu),
                     "0.5 for model dimitriadis (thesis Eq. 4.1 is printed for nu = 0.5 only); use dimitriadis_bonded "
                     "for other values");
  if (is_spherical(model) && !(radius_um > 0 && std::isfinite(radius_um)))
    throw InputError("radius", fmt::format("{} um", radius_um), "a finite radius > 0 for model " + m);
  if ((model == HertzModel::DimitriadisThesis || model == HertzModel::DimitriadisBonded ||
       model == HertzModel::DimitriadisNonBonded) &&
      !(height_um > 0 && std::isfinite(height_um)))
    throw InputError("height", fmt::format("{} um", height_um), "a finite sample height > 0 for model " + m);
  if (!is_spherical(model) && !(half_angle_deg > 0 && half_angle_deg < 90))
    throw InputError("half-angle", fmt::format("{} deg", half_angle_deg), "an angle in (0, 90) deg for model " + m);
}

double hertz_shape_factor(HertzModel model, const HertzGeometry& g, double d) {
  if (d <= 0) return 0.0;
  const double e_star = 1.0 / (1.0 - g.nu * g.nu);  // E* / E, rigid probe (thesis Eq. 2.4)
  const double tan_a = std::tan(g.half_angle_deg * kPi / 180.0);
  const double hertz = 4.0 / 3.0 * e_star * std::sqrt(g.radius_um) * std::pow(d, 1.5);
  switch (model) {
    case HertzModel::Hertz: return hertz;  // thesis Eq. 2.2
    case HertzModel::DimitriadisThesis: {
      // Thesis Eq. 4.1 exactly as printed (its chi^4 coefficient is +0.0975; Dimitriadis's
      // general form gives -0.0975 at nu = 0.5, see DimitriadisBonded).
      const double chi = std::sqrt(g.radius_um * d) / g.height_um;
      return 16.0 / 9.0 * std::sqrt(g.radius_um) * std::pow(d, 1.5) *
             (1 + 1.133 * chi + 1.283 * chi * chi + 0.769 * chi * chi * chi + 0.0975 * chi * chi * chi * chi);
    }
    case HertzModel::DimitriadisBonded:
    case HertzModel::DimitriadisNonBonded: {
      const double chi = std::sqrt(g.radius_um * d) / g.height_um;
      return hertz * dimitriadis_correction(model == HertzModel::DimitriadisBonded, g.nu, chi);
    }
    // Briscoe, Fiori & Pelillo, J. Phys. D 27 (1994) 1156 (Sneddon's cone): thesis Eq. 2.6.
    case HertzModel::Briscoe: return 2.0 / kPi * tan_a * e_star * d * d;
    // Bilodeau, J. Appl. Mech. 59 (1992) 519: F = 1.4906 E tan(a) d^2 / (2 (1 - nu^2)) for a
    // four-sided pyramid (the thesis's Eq. 2.7 leaves its C0 unreadable).
    case HertzModel::Bilodeau: return 0.7453 * tan_a * e_star * d * d;
    // Rico et al., Phys. Rev. E 72 (2005) 021914: F = E tan(a) d^2 / (sqrt(2) (1 - nu^2)).
    case HertzModel::Rico: return tan_a / std::numbers::sqrt2 * e_star * d * d;
    // Thesis Eq. 2.8 as printed, citing Rico 2005: F = 3 E d^2 tan(a) / (4 (1 - nu^2)).
    case HertzModel::RicoThesis: return 0.75 * tan_a * e_star * d * d;
  }
  return 0.0;
}

HertzFit fit_hertz(HertzModel model, const HertzGeometry& geometry, const std::vector<double>& depths,
                   const std::vector<double>& forces, double depth_min, double depth_max) {
  geometry.validate(model);
  if (depths.size() != forces.size())
    throw InputError("force", fmt::format("{} values", forces.size()), fmt::format("one per depth ({})", depths.size()));
  for (std::size_t i = 0; i < depths.size(); ++i) {
    if (!std::isfinite(depths[i]) || depths[i] < 0)
      throw InputError(fmt::format("depth (point {})", i + 1), fmt::format("{} um", depths[i]), "a finite depth >= 0");
    if (i > 0 && !(depths[i] > depths[i - 1]))
      throw InputError(fmt::format("depth (point {})", i + 1), fmt::format("{} um after {} um", depths[i], depths[i - 1]),
                       "strictly increasing depths");
    if (!std::isfinite(forces[i]))
      throw InputError(fmt::format("force (point {})", i + 1), fmt::format("{} pN", forces[i]), "a finite force");
  }
  double sgf = 0, sgg = 0, sff = 0;
  HertzFit fit;
  fit.model = model;
  fit.geometry = geometry;
  fit.depth_min_um = std::numeric_limits<double>::infinity();
  fit.depth_max_um = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < depths.size(); ++i) {
    if (depths[i] < depth_min || depths[i] > depth_max) continue;
    const double gi = hertz_shape_factor(model, geometry, depths[i]);
    sgf += gi * forces[i];
    sgg += gi * gi;
    sff += forces[i] * forces[i];
    ++fit.points;
    fit.depth_min_um = std::min(fit.depth_min_um, depths[i]);
    fit.depth_max_um = std::max(fit.depth_max_um, depths[i]);
  }
  if (fit.points < 2 || !(sgg > 0))
    throw InputError("depth range", fmt::format("[{}, {}] um ({} points)", depth_min, depth_max, fit.points),
                     "a range holding at least 2 points, one with depth > 0");
  fit.youngs_modulus = sgf / sgg;
  const double sse = std::max(0.0, sff - sgf * sgf / sgg);  // residual of the least-squares fit
  fit.rms_pN = std::sqrt(sse / fit.points);
  fit.rms_relative = sff > 0 ? std::sqrt(sse / sff) : 0.0;
  return fit;
}

double circumradius(double x0, double z0, double x1, double z1, double x2, double z2) {
  const double a = std::hypot(x1 - x0, z1 - z0), b = std::hypot(x2 - x1, z2 - z1), c = std::hypot(x0 - x2, z0 - z2);
  const double cross = (x1 - x0) * (z2 - z0) - (z1 - z0) * (x2 - x0);
  if (cross == 0) return std::numeric_limits<double>::infinity();
  return a * b * c / (2.0 * std::abs(cross));
}

double effective_radius(double r1, double r2) {
  const double inv = 1.0 / r1 + 1.0 / r2;
  return inv > 0 ? 1.0 / inv : std::numeric_limits<double>::infinity();
}

}  // namespace erythro
