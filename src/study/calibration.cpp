#include "erythro/study/calibration.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>
#include <tuple>

#include <Eigen/Dense>
#include <ceres/ceres.h>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "erythro/config/quantity.hpp"
#include "erythro/core/error.hpp"
#include "erythro/io/csv_table.hpp"
#include "../io/read_text_file.hpp"
#include "erythro/study/case_runner.hpp"
#include "study_toml.hpp"

namespace erythro {
namespace {

using config_detail::TomlNode;

constexpr double kMissingResidual = 10.0;  // a curve point the model did not reach

double number_in(const TomlNode& t, const char* key, const std::string& field, double fallback, bool required) {
  const TomlNode* n = t.find(key);
  if (!n) {
    if (required) throw InputError(field + "." + key, "(missing)", "a required number");
    return fallback;
  }
  return config_detail::read_number(*n, field + "." + key);
}

std::string string_in(const TomlNode& t, const char* key, const std::string& field) {
  const TomlNode* n = t.find(key);
  return n ? config_detail::read_string(*n, field + "." + key) : std::string();
}

// A stored CSV text as columns.
struct Table {
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;
  int column(const std::string& name) const {
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i] == name) return static_cast<int>(i);
    return -1;
  }
};

Table parse_csv(const std::string& text) {
  Table t;
  std::istringstream in(text);
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<std::string> cells;
    std::stringstream ls(line);
    std::string c;
    while (std::getline(ls, c, ',')) cells.push_back(c);
    if (header) {
      t.names = cells;
      header = false;
      continue;
    }
    std::vector<double> row;
    for (const std::string& x : cells) {
      char* e = nullptr;
      const double v = std::strtod(x.c_str(), &e);
      row.push_back(e == x.c_str() ? std::numeric_limits<double>::quiet_NaN() : v);
    }
    t.rows.push_back(std::move(row));
  }
  return t;
}

double interpolate(const std::vector<std::pair<double, double>>& pts, double x) {
  if (x <= pts.front().first) return pts.front().second;
  if (x >= pts.back().first) return pts.back().second;
  for (std::size_t i = 1; i < pts.size(); ++i)
    if (x <= pts[i].first) {
      const double t = (x - pts[i - 1].first) / (pts[i].first - pts[i - 1].first);
      return pts[i - 1].second + t * (pts[i].second - pts[i - 1].second);
    }
  return pts.back().second;
}

// The model curve (x, y in the case's row order) at x, by linear interpolation on the first segment
// holding x; a point beyond the curve's first or last x by at most kCurveEndSlack of the curve's x
// span takes that end's y (a measured point at 0 pN against a run whose unloaded state carries a
// residual 3e-4 pN); NaN where no segment holds x (the model's curve did not reach it).
constexpr double kCurveEndSlack = 1e-4;
double model_at(const std::vector<std::pair<double, double>>& curve, double x) {
  for (std::size_t i = 1; i < curve.size(); ++i) {
    const auto [x0, y0] = curve[i - 1];
    const auto [x1, y1] = curve[i];
    if (!std::isfinite(x0) || !std::isfinite(x1)) continue;
    if ((x >= x0 && x <= x1) || (x >= x1 && x <= x0)) return x1 == x0 ? y0 : y0 + (x - x0) / (x1 - x0) * (y1 - y0);
  }
  if (curve.size() == 1 && curve[0].first == x) return curve[0].second;
  if (curve.size() >= 2 && std::isfinite(curve.front().first) && std::isfinite(curve.back().first)) {
    const double span = std::abs(curve.back().first - curve.front().first);
    for (const auto& end : {curve.front(), curve.back()})
      if (span > 0 && std::abs(x - end.first) <= kCurveEndSlack * span) return end.second;
  }
  return std::nan("");
}

const nlohmann::json* json_path(const nlohmann::json& j, const std::string& dotted) {
  const nlohmann::json* cur = &j;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = dotted.find('.', start);
    const std::string part = dotted.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (!cur->is_object() || !cur->contains(part)) return nullptr;
    cur = &(*cur)[part];
    if (dot == std::string::npos) return cur;
    start = dot + 1;
  }
}

// The model evaluations of a calibration: a coefficient vector (log space) -> the loadings'
// cases -> residuals, through the database (a case computed before is read back).
class Evaluator {
 public:
  Evaluator(const CalibrationSpec& spec, CaseRunner& runner, ResultsDatabase& db) : spec_(spec), runner_(runner), db_(db) {}

  std::vector<double> to_values(const double* theta) const {
    std::vector<double> v;
    for (std::size_t i = 0; i < spec_.coefficients.size(); ++i) v.push_back(std::exp(theta[i]));
    return v;
  }

  // Residuals of each point (values in the coefficients' units). Runs what the database lacks,
  // all points' cases as one batch. A point whose case of a fitted target's loading failed gets an
  // empty vector; a failed case of a loading only held-back targets read leaves their residuals
  // missing (far off), so held-back data never steer the fit.
  std::vector<std::vector<TargetResidual>> evaluate(const std::vector<std::vector<double>>& points) {
    std::vector<std::vector<StudyCase>> cases(points.size());
    std::vector<BatchCase> batch;
    std::set<std::string> queued;
    for (std::size_t p = 0; p < points.size(); ++p)
      for (std::size_t l = 0; l < spec_.loadings.size(); ++l) {
        cases[p].push_back(calibration_case(spec_, l, points[p]));
        const StudyCase& c = cases[p].back();
        if (db_.find(c.hash)) {
          if (queued.insert(c.hash).second) ++reused_;
          continue;
        }
        if (queued.insert(c.hash).second) batch.push_back(BatchCase{&spec_.loadings[l], c, static_cast<long>(next_position_++)});
      }
    runner_.run(batch, db_, [this](const CaseRecord&, long) { ++run_; });
    std::vector<std::vector<TargetResidual>> out;
    for (std::size_t p = 0; p < points.size(); ++p) {
      std::vector<std::optional<CaseRecord>> recs;
      bool ok = true;
      for (std::size_t l = 0; l < cases[p].size(); ++l) {
        recs.push_back(db_.find(cases[p][l].hash));
        const bool usable = recs.back() && !recs.back()->summary_json.empty() &&
                            (recs.back()->status == CaseStatus::Ok || recs.back()->status == CaseStatus::NotConverged);
        if (usable) continue;
        recs.back().reset();
        if (fitted_loading(l)) ok = false;
      }
      if (!ok) {
        out.emplace_back();
        continue;
      }
      out.push_back(residuals(recs));
    }
    return out;
  }

  long run() const { return run_; }
  long reused() const { return reused_; }
  // Whether a fitted (not held-back) target reads loading l.
  bool fitted_loading(std::size_t l) const {
    return std::any_of(spec_.targets.begin(), spec_.targets.end(),
                       [&](const CalibrationTarget& t) { return !t.held_back && t.loading == spec_.loading_names[l]; });
  }
  // The number of residuals (from the start point's curves); set once.
  std::vector<std::size_t> counts;  // per target

 private:
  std::vector<TargetResidual> residuals(const std::vector<std::optional<CaseRecord>>& recs) {
    std::vector<TargetResidual> out;
    for (std::size_t t = 0; t < spec_.targets.size(); ++t) {
      const CalibrationTarget& tg = spec_.targets[t];
      const auto li = static_cast<std::size_t>(
          std::find(spec_.loading_names.begin(), spec_.loading_names.end(), tg.loading) - spec_.loading_names.begin());
      std::vector<TargetResidual> part;
      if (!recs[li]) {  // a held-back target's loading failed here: its points count as missing
        const std::size_t n = t < counts.size() && counts[t] > 0 ? counts[t] : 1;
        for (std::size_t k = 0; k < n; ++k)
          part.push_back(TargetResidual{tg.name, std::nan(""), std::nan(""), std::nan(""), 0, kMissingResidual, tg.held_back});
        out.insert(out.end(), part.begin(), part.end());
        continue;
      } else if (const CaseRecord& r = *recs[li]; !tg.key.empty()) {
        const nlohmann::json j = nlohmann::json::parse(r.summary_json);
        const nlohmann::json* v = json_path(j, tg.key);
        TargetResidual res{tg.name, std::nan(""), std::nan(""), tg.value, tg.sigma, kMissingResidual, tg.held_back};
        if (v && v->is_number()) {
          res.model = v->get<double>();
          res.residual = (res.model - tg.value) / tg.sigma;
        }
        part.push_back(res);
      } else {
        const auto f = r.curves.find(tg.file);
        if (f != r.curves.end()) {
          const Table table = parse_csv(f->second);
          const int cx = table.column(tg.x), cy = table.column(tg.y), cr = tg.reference.empty() ? -1 : table.column(tg.reference);
          if (cx < 0 || cy < 0 || (!tg.reference.empty() && cr < 0))
            throw InputError("target " + tg.name, tg.file,
                             fmt::format("a table with columns {}, {}{} (it has: {})", tg.x, tg.y,
                                         tg.reference.empty() ? "" : ", " + tg.reference, fmt::join(table.names, ", ")));
          if (!tg.data.empty()) {  // a measured curve: the model at each measured point
            std::vector<std::pair<double, double>> curve;
            for (const auto& row : table.rows) curve.emplace_back(row[static_cast<std::size_t>(cx)], row[static_cast<std::size_t>(cy)]);
            for (const CalibrationTarget::DataPoint& d : tg.data_points) {
              if (!(d.x >= tg.x_min && d.x <= tg.x_max)) continue;
              const double y = model_at(curve, d.x);
              TargetResidual res{tg.name, d.x, y, d.y, d.sigma, (y - d.y) / d.sigma, tg.held_back};
              if (!std::isfinite(res.residual)) res.residual = kMissingResidual;
              part.push_back(res);
            }
          }
          for (const auto& row : table.rows) {
            if (!tg.data.empty()) break;
            const double x = row[static_cast<std::size_t>(cx)];
            if (!(x >= tg.x_min && x <= tg.x_max)) continue;
            const double ref = cr >= 0 ? row[static_cast<std::size_t>(cr)] : interpolate(tg.points, x);
            const double sigma = tg.sigma > 0 ? tg.sigma : tg.relative_sigma * std::abs(ref);
            const double y = row[static_cast<std::size_t>(cy)];
            TargetResidual res{tg.name, x, y, ref, sigma, (y - ref) / sigma, tg.held_back};
            if (!std::isfinite(res.residual)) res.residual = kMissingResidual;
            part.push_back(res);
          }
        }
      }
      if (counts.size() < spec_.targets.size()) counts.resize(spec_.targets.size(), 0);
      if (counts[t] == 0) counts[t] = part.size();
      // a run that stopped early: its missing points count as far off; extra points are dropped
      while (part.size() < counts[t]) part.push_back(TargetResidual{tg.name, std::nan(""), std::nan(""), std::nan(""), 0, kMissingResidual, tg.held_back});
      part.resize(counts[t]);
      out.insert(out.end(), part.begin(), part.end());
    }
    return out;
  }

  const CalibrationSpec& spec_;
  CaseRunner& runner_;
  ResultsDatabase& db_;
  long run_ = 0, reused_ = 0;
  long next_position_ = 0;
};

// The residuals of the fitted targets (held-back ones dropped), in order.
std::vector<TargetResidual> fitted_only(std::vector<TargetResidual> v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](const TargetResidual& t) { return t.held_back; }), v.end());
  return v;
}

// The finite-difference step of coefficient i at log value theta_i: forward, or backward where a
// forward step would leave the upper bound.
double fd_step(const CalibrationSpec& spec, std::size_t i, double theta_i) {
  return theta_i + spec.fd_step <= std::log(spec.coefficients[i].upper) + 1e-12 ? spec.fd_step : -spec.fd_step;
}

class CalibrationCost final : public ceres::CostFunction {
 public:
  CalibrationCost(Evaluator& ev, const CalibrationSpec& spec, int residuals) : ev_(ev), spec_(spec) {
    set_num_residuals(residuals);
    mutable_parameter_block_sizes()->push_back(static_cast<int>(spec.coefficients.size()));
  }
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const double* theta = parameters[0];
    const std::size_t p = spec_.coefficients.size();
    std::vector<std::vector<double>> points{ev_.to_values(theta)};
    std::vector<double> steps(p, 0.0);
    const bool jac = jacobians && jacobians[0];
    if (jac)
      for (std::size_t i = 0; i < p; ++i) {
        std::vector<double> t(theta, theta + p);
        steps[i] = fd_step(spec_, i, t[i]);
        t[i] += steps[i];
        points.push_back(ev_.to_values(t.data()));
      }
    auto res = ev_.evaluate(points);
    if (res[0].empty()) return false;
    for (auto& r : res) r = fitted_only(std::move(r));
    const int m = num_residuals();
    for (int k = 0; k < m; ++k) residuals[k] = res[0][static_cast<std::size_t>(k)].residual;
    if (jac) {
      for (std::size_t i = 0; i < p; ++i) {
        if (res[i + 1].empty()) return false;
        for (int k = 0; k < m; ++k)
          jacobians[0][static_cast<std::size_t>(k) * p + i] =
              (res[i + 1][static_cast<std::size_t>(k)].residual - residuals[k]) / steps[i];
      }
    }
    return true;
  }

 private:
  Evaluator& ev_;
  const CalibrationSpec& spec_;
};

class StepLogger final : public ceres::IterationCallback {
 public:
  // theta: the log coefficients Ceres updates every iteration (the current accepted set)
  StepLogger(const CalibrationOptions& o, const Evaluator& ev, const CalibrationSpec& spec, const std::vector<double>& theta)
      : o_(o), ev_(ev), spec_(spec), theta_(theta) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override {
    if (!o_.log) return ceres::SOLVER_CONTINUE;
    std::vector<double> values(theta_.size());
    for (std::size_t i = 0; i < values.size(); ++i) values[i] = std::exp(theta_[i]);
    o_.log(fmt::format("iteration {:3d}: cost {:.6g} (change {:.3g}), step {}, trust radius {:.3g}; cases run {}, reused {}; at {}",
                       s.iteration, s.cost, s.cost_change, s.step_is_successful ? "accepted" : "rejected",
                       s.trust_region_radius, ev_.run(), ev_.reused(), coefficient_list(spec_, values)));
    return ceres::SOLVER_CONTINUE;
  }

 private:
  const CalibrationOptions& o_;
  const Evaluator& ev_;
  const CalibrationSpec& spec_;
  const std::vector<double>& theta_;
};

}  // namespace

std::string coefficient_list(const CalibrationSpec& spec, const std::vector<double>& values) {
  std::string out;
  for (std::size_t i = 0; i < spec.coefficients.size() && i < values.size(); ++i)
    out += fmt::format("{}{} = {:.4g} {}", i ? ", " : "", spec.coefficients[i].key, values[i], spec.coefficients[i].unit);
  return out;
}

StudyCase calibration_case(const CalibrationSpec& spec, std::size_t loading, const std::vector<double>& values) {
  const StudySpec& l = spec.loadings.at(loading);
  StudyCase c;
  for (const StudyParameter& p : l.fixed) c.parameters.emplace_back(p.key, p.values.front());
  std::string label;
  for (std::size_t i = 0; i < values.size(); ++i) {
    const CalibrationCoefficient& k = spec.coefficients.at(i);
    const std::string v = k.unit.empty() ? fmt::format("{:.6g}", values[i]) : fmt::format("{:.6g} {}", values[i], k.unit);
    c.parameters.emplace_back("set." + k.key, StudyValue{{v}});
    label += (label.empty() ? "" : ", ") + k.key + "=" + v;
  }
  c.label = spec.loading_names.at(loading) + ": " + label;
  c.hash = case_hash(l.scenario, c.parameters);
  c.args = case_arguments(l.scenario, c.parameters);
  return c;
}

std::filesystem::path CalibrationSpec::database_path() const {
  return database.is_absolute() ? database : directory / database;
}

namespace {

// A measured curve's points (target.data, relative to the calibration file's directory) in the
// case columns' units: columns data_x / data_y (default: the first two), each name carrying its
// unit; errors from the data_sigma column, or sigma (in data_y's unit) / relative_sigma.
void read_measured_curve(const std::filesystem::path& directory, const TomlNode& t, const std::string& field,
                         const std::string& data_sigma, CalibrationTarget& g) {
  const std::filesystem::path path = std::filesystem::path(g.data).is_absolute() ? std::filesystem::path(g.data) : directory / g.data;
  std::error_code ec;
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec))
    throw InputError(field + ".data", g.data, "a regular file (a CSV of the measured curve), not a device or a directory");
  const CsvTable table = read_csv(path);
  const std::vector<std::string>& cols = table.columns();
  auto column = [&](const char* key, std::string name, std::size_t fallback) {
    if (name.empty()) {
      if (fallback >= cols.size())
        throw InputError(field + "." + key, "(default: column " + std::to_string(fallback + 1) + ")",
                         "a column of " + path.string() + " (it has " + std::to_string(cols.size()) + ")");
      name = cols[fallback];
    }
    for (std::size_t i = 0; i < cols.size(); ++i)
      if (cols[i] == name) return std::pair{i, name};
    throw InputError(field + "." + key, name, "a column of " + path.string() + "; it has: " + fmt::format("{}", fmt::join(cols, ", ")));
  };
  const auto [ix, nx] = column("data_x", string_in(t, "data_x", field), 0);
  const auto [iy, ny] = column("data_y", string_in(t, "data_y", field), 1);
  const double fx = column_conversion(nx, g.x, field + ".data_x"), fy = column_conversion(ny, g.y, field + ".data_y");
  std::size_t is = 0;
  double fs = 0;
  if (!data_sigma.empty()) {
    std::tie(is, std::ignore) = column("data_sigma", data_sigma, 0);
    fs = column_conversion(data_sigma, g.y, field + ".data_sigma");
  }
  for (std::size_t r = 0; r < table.num_rows(); ++r) {
    const std::vector<double>& row = table.row(r);
    const std::string where = fmt::format("{} row {}", path.string(), r + 2);  // the header is line 1
    CalibrationTarget::DataPoint d{row[ix] * fx, row[iy] * fy, 0};
    if (!std::isfinite(d.x) || !std::isfinite(d.y))
      throw InputError(field + ".data", where, "finite numbers in " + nx + " and " + ny);
    if (!g.data_points.empty() && !(d.x > g.data_points.back().x))
      throw InputError(field + ".data", where, fmt::format("{} strictly increasing (a curve, one value per x)", nx));
    d.sigma = !data_sigma.empty() ? row[is] * fs : g.sigma > 0 ? g.sigma * fy : g.relative_sigma * std::abs(d.y);
    if (!(d.sigma > 0) || !std::isfinite(d.sigma))
      throw InputError(field + ".data", where,
                       fmt::format("an error > 0 at every point ({}: {:g}); with relative_sigma a measured value of 0 has "
                                   "none, use data_sigma or sigma",
                                   data_sigma.empty() ? "sigma" : data_sigma, d.sigma));
    g.data_points.push_back(d);
  }
  if (g.data_points.size() < 2) throw InputError(field + ".data", path.string(), "a measured curve of at least two points");
}

}  // namespace

CalibrationSpec parse_calibration_toml(std::string_view text, std::string_view source_name,
                                       const std::filesystem::path& directory, const OptionValidator& validator) {
  const std::string source(source_name);
  const TomlNode doc = config_detail::parse_toml_document(text, source_name);
  CalibrationSpec spec;
  spec.directory = directory;
  spec.source_text = std::string(text);
  spec.name = std::filesystem::path(source).stem().string();
  for (const TomlNode& t : doc.members)
    if (t.key != "calibration" && t.key != "coefficients" && t.key != "loading" && t.key != "target")
      throw InputError(source + ": " + t.key, t.text, "unknown table; allowed: [calibration], [coefficients], [loading.NAME], [[target]]");
  if (const TomlNode* c = doc.find("calibration")) {
    for (const TomlNode& m : c->members) {
      const std::string field = source + ": calibration." + m.key;
      if (m.key == "name") spec.name = config_detail::read_string(m, field);
      else if (m.key == "database") spec.database = config_detail::read_string(m, field);
      else if (m.key == "fd_step") {
        spec.fd_step = config_detail::read_number(m, field);
        if (!(spec.fd_step > 1e-4 && spec.fd_step < 1)) throw InputError(field, m.text, "a log-space step in (1e-4, 1), e.g. 0.05");
      } else if (m.key == "function_tolerance") {
        spec.function_tolerance = config_detail::read_number(m, field);
        if (!(spec.function_tolerance >= 1e-12 && spec.function_tolerance <= 1e-2))
          throw InputError(field, m.text, "a relative cost change in [1e-12, 1e-2], e.g. 1e-4");
      } else if (m.key == "max_iterations") {
        const auto n = config_detail::read_integer(m, field);
        if (n < 1 || n > 1000) throw InputError(field, m.text, "an integer in [1, 1000]");
        spec.max_iterations = static_cast<int>(n);
      } else if (m.key == "timeout") {
        spec.timeout_s = config_detail::read_quantity(m, QuantityKind::Time, field);
        if (!(spec.timeout_s > 0)) throw InputError(field, m.text, "a time > 0");
      } else {
        throw InputError(field, m.text, "unknown key; allowed: name, database, fd_step, function_tolerance, max_iterations, timeout");
      }
    }
  }
  if (spec.database.empty()) spec.database = spec.name + ".sqlite";

  const TomlNode* loadings = doc.find("loading");
  if (!loadings || loadings->type != TomlNode::Type::Table || loadings->members.empty())
    throw InputError(source + ": loading", "(missing)", "at least one [loading.NAME] table with scenario = ...");
  for (const TomlNode& l : loadings->members) {
    const std::string field = source + ": loading." + l.key;
    if (l.type != TomlNode::Type::Table) throw InputError(field, l.text, "a table [loading." + l.key + "]");
    StudySpec s;
    s.name = spec.name + "-" + l.key;
    s.directory = directory;
    s.timeout_s = spec.timeout_s;
    s.keep_outputs = false;
    const TomlNode* sc = l.find("scenario");
    if (!sc) throw InputError(field + ".scenario", "(missing)", "a required key; one of: " + fmt::format("{}", fmt::join(study_scenarios(), ", ")));
    s.scenario = config_detail::read_string(*sc, field + ".scenario");
    if (std::find(study_scenarios().begin(), study_scenarios().end(), s.scenario) == study_scenarios().end())
      throw InputError(field + ".scenario", s.scenario, fmt::format("one of: {}", fmt::join(study_scenarios(), ", ")));
    for (const TomlNode& m : l.members) {
      if (m.key == "scenario") continue;
      if (m.key == "keep_outputs") {
        s.keep_outputs = m.text == "true";
        continue;
      }
      study_detail::check_parameter(s.scenario, m.key, field + "." + m.key, validator);
      s.fixed.push_back({m.key, {study_detail::value_of(m, m.key, field + "." + m.key)}});
    }
    spec.loading_names.push_back(l.key);
    spec.loadings.push_back(std::move(s));
  }

  const TomlNode* coeffs = doc.find("coefficients");
  if (!coeffs || coeffs->members.empty())
    throw InputError(source + ": coefficients", "(missing)", "a [coefficients] table: KEY = { start, lower, upper } with units");
  for (const TomlNode& c : coeffs->members) {
    const std::string field = source + ": coefficients." + c.key;
    if (c.type != TomlNode::Type::Table) throw InputError(field, c.text, "{ start = \"...\", lower = \"...\", upper = \"...\" }");
    for (const TomlNode& m : c.members)
      if (m.key != "start" && m.key != "lower" && m.key != "upper")
        throw InputError(field + "." + m.key, m.text, "unknown key; allowed: start, lower, upper");
    CalibrationCoefficient k;
    k.key = c.key;
    for (const char* part : {"start", "lower", "upper"})
      if (!c.find(part)) throw InputError(field + "." + part, "(missing)", "a required value with its unit");
    auto [s0, u0] = study_detail::number_and_unit(*c.find("start"), field + ".start");
    auto [lo, u1] = study_detail::number_and_unit(*c.find("lower"), field + ".lower");
    auto [hi, u2] = study_detail::number_and_unit(*c.find("upper"), field + ".upper");
    if (u1 != u0 || u2 != u0)
      throw InputError(field, fmt::format("units \"{}\", \"{}\", \"{}\"", u0, u1, u2), "start, lower and upper in one unit");
    if (!(lo > 0 && lo <= s0 && s0 <= hi && lo < hi))
      throw InputError(field, fmt::format("start {}, lower {}, upper {}", s0, lo, hi),
                       "0 < lower <= start <= upper, lower < upper (fitted in log space)");
    k.unit = u0;
    k.start = s0;
    k.lower = lo;
    k.upper = hi;
    // Every loading must take it as --set KEY=VALUE.
    if (k.key.find_first_of("=. ") != std::string::npos) throw InputError(field, k.key, "a model key such as k_L");
    for (const StudySpec& l : spec.loadings) study_detail::check_parameter(l.scenario, "set." + k.key, field, validator);
    spec.coefficients.push_back(k);
  }

  const TomlNode* targets = doc.find("target");
  if (!targets || targets->type != TomlNode::Type::Array || targets->members.empty())
    throw InputError(source + ": target", "(missing)", "at least one [[target]]");
  int idx = 0;
  for (const TomlNode& t : targets->members) {
    const std::string field = fmt::format("{}: target[{}]", source, idx++);
    if (t.type != TomlNode::Type::Table) throw InputError(field, t.text, "a [[target]] table");
    const std::set<std::string> allowed = {"name",  "loading", "key",    "value",      "file",  "x",     "y",
                                           "reference", "points", "data", "data_x", "data_y", "data_sigma", "sigma",
                                           "relative_sigma", "x_min", "x_max", "held_back"};
    for (const TomlNode& m : t.members)
      if (!allowed.count(m.key))
        throw InputError(field + "." + m.key, m.text,
                         "unknown key; allowed: name, loading, key, value, file, x, y, reference, points, data, data_x, "
                         "data_y, data_sigma, sigma, relative_sigma, x_min, x_max, held_back");
    CalibrationTarget g;
    g.name = string_in(t, "name", field);
    g.loading = string_in(t, "loading", field);
    if (g.loading.empty() && spec.loading_names.size() == 1) g.loading = spec.loading_names.front();
    if (std::find(spec.loading_names.begin(), spec.loading_names.end(), g.loading) == spec.loading_names.end())
      throw InputError(field + ".loading", g.loading, fmt::format("one of the loadings: {}", fmt::join(spec.loading_names, ", ")));
    g.key = string_in(t, "key", field);
    g.file = string_in(t, "file", field);
    if (g.key.empty() == g.file.empty()) throw InputError(field, "(a table)", "either key = \"<summary number>\" or file = \"<csv>\"");
    g.sigma = number_in(t, "sigma", field, 0, false);
    g.relative_sigma = number_in(t, "relative_sigma", field, 0, false);
    g.data = string_in(t, "data", field);
    if (g.name.empty()) g.name = g.key.empty() ? (g.data.empty() ? g.file : g.data) + ":" + string_in(t, "y", field) : g.key;
    const std::string data_sigma = string_in(t, "data_sigma", field);
    if (!data_sigma.empty() && g.data.empty())
      throw InputError(field + ".data_sigma", data_sigma, "a column of the measured curve's file: give data = \"<file.csv>\" too");
    for (const char* k : {"data_x", "data_y"})
      if (t.find(k) && g.data.empty())
        throw InputError(field + "." + k, t.find(k)->text, "a column of the measured curve's file: give data = \"<file.csv>\" too");
    if (!g.data.empty() && !g.key.empty())
      throw InputError(field + ".data", g.data, "a curve target's (file, x, y): a summary number (key) has no measured curve");
    const bool per_point = !data_sigma.empty();
    if (per_point && (g.sigma > 0 || g.relative_sigma > 0))
      throw InputError(field + ".data_sigma", data_sigma, "either a per-point error column or sigma / relative_sigma, not both");
    if (!per_point && ((g.sigma > 0) == (g.relative_sigma > 0) || g.sigma < 0 || g.relative_sigma < 0))
      throw InputError(field + ".sigma", t.find("sigma") ? t.find("sigma")->text : "(missing)",
                       "one of sigma (absolute, > 0) or relative_sigma (> 0): the experimental error sets each residual's weight");
    if (!g.key.empty()) {
      g.value = number_in(t, "value", field, 0, true);
      if (g.relative_sigma > 0) g.sigma = g.relative_sigma * std::abs(g.value);
    } else {
      g.x = string_in(t, "x", field);
      g.y = string_in(t, "y", field);
      g.reference = string_in(t, "reference", field);
      if (g.x.empty() || g.y.empty()) throw InputError(field, "(a curve)", "x = \"<column>\" and y = \"<column>\"");
      g.x_min = number_in(t, "x_min", field, -1e300, false);
      g.x_max = number_in(t, "x_max", field, 1e300, false);
      if (!g.data.empty()) {
        if (!g.reference.empty() || t.find("points"))
          throw InputError(field + ".data", g.data, "one of reference = \"<column>\", points = [...] or data = \"<file.csv>\"");
        read_measured_curve(spec.directory, t, field, data_sigma, g);
      } else if (const TomlNode* pts = t.find("points")) {
        if (!g.reference.empty()) throw InputError(field + ".points", pts->text, "either reference = \"<column>\" or points, not both");
        if (pts->type != TomlNode::Type::Array || pts->members.size() < 2)
          throw InputError(field + ".points", pts->text, "at least two [x, y] pairs");
        for (const TomlNode& p : pts->members) {
          if (p.type != TomlNode::Type::Array || p.members.size() != 2)
            throw InputError(field + ".points", p.text, "[x, y] pairs of numbers");
          g.points.emplace_back(config_detail::read_number(p.members[0], field + ".points"),
                                config_detail::read_number(p.members[1], field + ".points"));
          if (g.points.size() > 1 && !(g.points.back().first > g.points[g.points.size() - 2].first))
            throw InputError(field + ".points", p.text, "x increasing");
        }
      } else if (g.reference.empty()) {
        throw InputError(field, "(a curve)",
                         "reference = \"<column of the same file>\", points = [[x, y], ...] or data = \"<measured curve.csv>\"");
      }
    }
    if (const TomlNode* hb = t.find("held_back")) {
      if (hb->type != TomlNode::Type::Boolean) throw InputError(field + ".held_back", hb->text, "true or false");
      g.held_back = hb->text == "true";
    }
    if (std::any_of(spec.targets.begin(), spec.targets.end(), [&](const CalibrationTarget& o) { return o.name == g.name; }))
      throw InputError(field + ".name", g.name, "a name no other target of the file has (residuals are reported by target name)");
    spec.targets.push_back(std::move(g));
  }
  if (std::all_of(spec.targets.begin(), spec.targets.end(), [](const CalibrationTarget& g) { return g.held_back; }))
    throw InputError(source + ": target", "(every one held_back)", "at least one target that is fitted (held_back = false)");
  return spec;
}

CalibrationSpec load_calibration_file(const std::filesystem::path& path, const OptionValidator& validator) {
  const std::string text = io_detail::read_text_file(path, "calibration file");
  return parse_calibration_toml(text, path.string(), std::filesystem::absolute(path).parent_path(), validator);
}

std::optional<CalibrationResult> run_calibration(const CalibrationSpec& spec, const CalibrationOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  std::unique_ptr<CaseRunner> runner = CaseRunner::create(options.sweep);
  if (!runner) return std::nullopt;
  ResultsDatabase db(spec.database_path());
  db.set_meta("study_name", spec.name);
  db.set_meta("scenario", "calibration");
  db.set_meta("study_file", spec.source_text);
  Evaluator ev(spec, *runner, db);

  const std::size_t p = spec.coefficients.size();
  std::vector<double> theta(p);
  CalibrationResult r;
  for (std::size_t i = 0; i < p; ++i) {
    theta[i] = std::log(spec.coefficients[i].start);
    r.start.push_back(spec.coefficients[i].start);
  }
  // The start point fixes the number of residuals.
  const auto first = ev.evaluate({ev.to_values(theta.data())});
  if (first[0].empty())
    throw Error("calibration: the model failed at the start point (see `erythro results " + spec.database_path().string() +
                "`); choose another start");
  const std::vector<TargetResidual> first_fitted = fitted_only(first[0]);
  const int m = static_cast<int>(first_fitted.size());
  double c0 = 0;
  for (const TargetResidual& t : first_fitted) c0 += 0.5 * t.residual * t.residual;
  r.cost_start = c0;
  if (options.log) options.log(fmt::format("start: cost {:.6g} over {} residuals", c0, m));

  ceres::Problem problem;
  problem.AddResidualBlock(new CalibrationCost(ev, spec, m), nullptr, theta.data());
  for (std::size_t i = 0; i < p; ++i) {
    problem.SetParameterLowerBound(theta.data(), static_cast<int>(i), std::log(spec.coefficients[i].lower));
    problem.SetParameterUpperBound(theta.data(), static_cast<int>(i), std::log(spec.coefficients[i].upper));
  }
  ceres::Solver::Options so;
  so.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = spec.max_iterations;
  // Steps in log space: start within a factor e of the current set and never jump more than a
  // factor e^3 per step (the finite-difference Jacobian of a minimised model is only local).
  so.initial_trust_region_radius = 1.0;
  so.max_trust_region_radius = 3.0;
  // Stop when a step changes the cost by less than function_tolerance of it (default 1e-8) or
  // moves the (log) set by less than 1e-6: beyond that the model's own minimisation tolerance is
  // what the optimiser would fit. Along a direction the targets hardly constrain, the cost falls
  // by ~1e-4 per step for many steps; a file may stop there (the coefficient's uncertainty
  // factor then says it is not determined).
  so.function_tolerance = spec.function_tolerance;
  so.parameter_tolerance = 1e-6;
  so.gradient_tolerance = 1e-8;
  so.num_threads = 1;
  so.logging_type = ceres::SILENT;
  StepLogger logger(options, ev, spec, theta);
  so.update_state_every_iteration = true;  // so that the log line names the current set
  so.callbacks.push_back(&logger);
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  r.termination = summary.message;
  r.converged = summary.termination_type == ceres::CONVERGENCE;
  r.iterations = static_cast<int>(summary.iterations.size()) - 1;

  // The fitted point, its residuals and its sensitivities (one more batch, mostly reused).
  std::vector<std::vector<double>> pts{ev.to_values(theta.data())};
  for (std::size_t i = 0; i < p; ++i) {
    std::vector<double> t = theta;
    t[i] += fd_step(spec, i, t[i]);
    pts.push_back(ev.to_values(t.data()));
  }
  const auto res = ev.evaluate(pts);
  for (std::size_t i = 0; i < p; ++i) {
    r.fitted.push_back(std::exp(theta[i]));
    const double lo = std::log(spec.coefficients[i].lower), hi = std::log(spec.coefficients[i].upper);
    r.at_bound.push_back(std::abs(theta[i] - lo) < 1e-3 || std::abs(theta[i] - hi) < 1e-3);
  }
  r.points = res[0];
  r.residuals = m;
  double ss = 0, ss_held = 0;
  int n_held = 0;
  for (const TargetResidual& t : r.points) {
    if (t.held_back) {
      ss_held += t.residual * t.residual;
      ++n_held;
    } else {
      ss += t.residual * t.residual;
    }
  }
  r.cost = 0.5 * ss;
  r.chi2_per_dof = ss / std::max<double>(1.0, static_cast<double>(m) - static_cast<double>(p));
  r.held_back_chi2_per_point = n_held ? ss_held / n_held : 0.0;
  r.all_within_error = true;
  r.held_back_within_error = true;
  for (const CalibrationTarget& tg : spec.targets) {
    CalibrationResult::TargetFit f{tg.name};
    f.held_back = tg.held_back;
    double s2 = 0;
    for (const TargetResidual& t : r.points)
      if (t.target == tg.name) {
        s2 += t.residual * t.residual;
        f.max_abs = std::max(f.max_abs, std::abs(t.residual));
        ++f.points;
      }
    f.rms = f.points ? std::sqrt(s2 / f.points) : 0;
    f.within_error = f.points > 0 && f.rms <= 1.0;
    bool& all = tg.held_back ? r.held_back_within_error : r.all_within_error;
    all = all && f.within_error;
    r.targets.push_back(f);
  }
  // The log-space step of each coefficient's finite-difference point, and d r_k / d ln k_i for
  // every residual k where both points have it (NaN where a point lacks it or it is missing).
  std::vector<double> h(p);
  for (std::size_t i = 0; i < p; ++i) h[i] = std::log(pts[i + 1][i]) - std::log(pts[0][i]);
  const auto d_residual = [&](std::size_t k, std::size_t i) {
    if (res[i + 1].size() != res[0].size() || res[0][k].residual == kMissingResidual ||
        res[i + 1][k].residual == kMissingResidual)
      return std::nan("");
    return (res[i + 1][k].residual - res[0][k].residual) / h[i];
  };
  // Sensitivity: elasticity of each target's (mean) model value to each coefficient.
  auto mean_model = [](const std::vector<TargetResidual>& v, const std::string& name) {
    double s = 0;
    int n = 0;
    for (const TargetResidual& t : v)
      if (t.target == name && std::isfinite(t.model)) {
        s += t.model;
        ++n;
      }
    return n ? s / n : std::nan("");
  };
  for (const CalibrationTarget& tg : spec.targets) {
    std::vector<double> row, rrow;
    const double base = mean_model(res[0], tg.name);
    for (std::size_t i = 0; i < p; ++i) {
      const double v = res[i + 1].empty() ? std::nan("") : mean_model(res[i + 1], tg.name);
      row.push_back((std::log(std::abs(v)) - std::log(std::abs(base))) / h[i]);
      double sum = 0;
      int n = 0;
      for (std::size_t k = 0; k < res[0].size(); ++k)
        if (res[0][k].target == tg.name)
          if (const double d = d_residual(k, i); std::isfinite(d)) {
            sum += d;
            ++n;
          }
      rrow.push_back(n ? sum / n : std::nan(""));
    }
    r.sensitivity.push_back(row);
    r.residual_sensitivity.push_back(rrow);
  }
  // Covariance of the log coefficients from the Jacobian at the fitted set.
  {
    Eigen::MatrixXd J(m, static_cast<Eigen::Index>(p));
    bool ok = true;
    const std::vector<TargetResidual> base = fitted_only(res[0]);
    for (std::size_t i = 0; i < p && ok; ++i) {
      const std::vector<TargetResidual> moved = fitted_only(res[i + 1]);
      if (moved.size() != static_cast<std::size_t>(m) || base.size() != static_cast<std::size_t>(m)) {
        ok = false;
        break;
      }
      for (int k = 0; k < m; ++k)
        J(k, static_cast<Eigen::Index>(i)) = (moved[static_cast<std::size_t>(k)].residual - base[static_cast<std::size_t>(k)].residual) / h[i];
    }
    r.log_sd.assign(p, std::numeric_limits<double>::infinity());
    if (ok) {
      const Eigen::MatrixXd JtJ = J.transpose() * J;
      Eigen::FullPivLU<Eigen::MatrixXd> lu(JtJ);
      if (lu.isInvertible()) {
        const Eigen::MatrixXd cov = lu.inverse();
        for (std::size_t i = 0; i < p; ++i) {
          const double v = cov(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(i));
          if (v >= 0) r.log_sd[i] = std::sqrt(v);
        }
        r.log_correlation.assign(p, std::vector<double>(p, std::nan("")));
        for (std::size_t i = 0; i < p; ++i)
          for (std::size_t k = 0; k < p; ++k) {
            const auto a = static_cast<Eigen::Index>(i), b = static_cast<Eigen::Index>(k);
            const double d = std::sqrt(cov(a, a) * cov(b, b));
            if (d > 0) r.log_correlation[i][k] = cov(a, b) / d;
          }
      }
    }
  }
  r.cases_run = ev.run();
  r.cases_reused = ev.reused();
  runner.reset();
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

std::string calibration_json(const CalibrationSpec& spec, const CalibrationResult& r) {
  auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  nlohmann::json j;
  j["calibration"] = spec.name;
  j["erythro_version"] = ERYTHRO_VERSION;
  j["loadings"] = spec.loading_names;
  nlohmann::json coeffs = nlohmann::json::array();
  for (std::size_t i = 0; i < spec.coefficients.size(); ++i) {
    const CalibrationCoefficient& k = spec.coefficients[i];
    coeffs.push_back({{"key", k.key},
                      {"unit", k.unit},
                      {"start", k.start},
                      {"lower", k.lower},
                      {"upper", k.upper},
                      {"fitted", r.fitted[i]},
                      {"fitted_over_start", r.fitted[i] / k.start},
                      {"log_sd", num(r.log_sd[i])},
                      {"uncertainty_factor", num(std::exp(r.log_sd[i]))},
                      {"at_bound", static_cast<bool>(r.at_bound[i])}});
  }
  j["coefficients"] = coeffs;
  j["cost_start"] = r.cost_start;
  j["cost"] = r.cost;
  j["residuals"] = r.residuals;
  j["chi2_per_dof"] = r.chi2_per_dof;
  nlohmann::json targets = nlohmann::json::array();
  for (std::size_t t = 0; t < r.targets.size(); ++t) {
    const auto& f = r.targets[t];
    nlohmann::json sens = nlohmann::json::object(), rsens = nlohmann::json::object();
    for (std::size_t i = 0; i < spec.coefficients.size(); ++i) {
      sens[spec.coefficients[i].key] = num(r.sensitivity[t][i]);
      rsens[spec.coefficients[i].key] = num(r.residual_sensitivity[t][i]);
    }
    nlohmann::json tj = {{"name", f.name},           {"loading", spec.targets[t].loading}, {"held_back", f.held_back}, {"points", f.points},
                         {"rms_residual", f.rms},    {"max_abs_residual", f.max_abs},     {"within_error", f.within_error},
                         {"sensitivity_dlnmodel_dlncoefficient", sens},
                         {"sensitivity_dresidual_dlncoefficient", rsens}};
    if (!spec.targets[t].key.empty()) {
      for (const TargetResidual& p : r.points)
        if (p.target == f.name) {
          tj["model"] = num(p.model);
          tj["target"] = p.reference;
          tj["sigma"] = p.sigma;
        }
    }
    targets.push_back(tj);
  }
  j["targets"] = targets;
  if (!r.log_correlation.empty()) {
    nlohmann::json corr = nlohmann::json::object();
    for (std::size_t i = 0; i < spec.coefficients.size(); ++i) {
      nlohmann::json row = nlohmann::json::object();
      for (std::size_t k = 0; k < spec.coefficients.size(); ++k) row[spec.coefficients[k].key] = num(r.log_correlation[i][k]);
      corr[spec.coefficients[i].key] = row;
    }
    j["log_correlation"] = corr;
  } else {
    j["log_correlation"] = nullptr;
  }
  const bool any_held = std::any_of(spec.targets.begin(), spec.targets.end(), [](const CalibrationTarget& g) { return g.held_back; });
  j["held_back"] = any_held ? nlohmann::json{{"within_error", r.held_back_within_error}, {"chi2_per_point", r.held_back_chi2_per_point},
                                             {"note", "targets computed at the fitted set and not fitted: data the set was not fitted to"}}
                            : nlohmann::json(nullptr);
  j["all_within_error"] = r.all_within_error;
  j["verdict"] = r.all_within_error
                     ? "one coefficient set fits every target within its experimental error (RMS residual <= 1 sigma per target)"
                     : "no coefficient set found fits every target within its experimental error: see targets[].rms_residual";
  j["termination"] = r.termination;
  j["converged"] = r.converged;
  j["iterations"] = r.iterations;
  j["cases_run"] = r.cases_run;
  j["cases_reused"] = r.cases_reused;
  j["wall_s"] = r.wall_s;
  j["database"] = spec.database_path().string();
  return j.dump(2) + "\n";
}

}  // namespace erythro
