// erythro results: list and export what a study's database holds.
#include <cstdio>
#include <map>
#include <set>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "study_flags.hpp"
#include "erythro/core/error.hpp"
#include "erythro/io/atomic_file.hpp"
#include "erythro/io/output_path.hpp"
#include "erythro/study/results_export.hpp"
#include "erythro/study/study_report.hpp"
#include "erythro/study/study_spec.hpp"

namespace erythro::cli {
namespace {

struct ResultsArgs {
  std::string study, csv, curves, report;
  std::vector<std::string> columns;
  bool digest = false;
};

std::filesystem::path database_of(const std::string& study) {
  const std::filesystem::path p(study);
  if (p.extension() == ".sqlite" || p.extension() == ".db") {
    if (!std::filesystem::exists(p)) throw InputError("STUDY", study, "an existing results database");
    return p;
  }
  const StudySpec spec = load_study_file(p, scenario_has_option);
  if (!std::filesystem::exists(spec.database_path()))
    throw InputError("STUDY", study, fmt::format("a study that has been swept: its database {} does not exist yet "
                                                 "(run `erythro sweep {}`)", spec.database_path().string(), study));
  return spec.database_path();
}

int run_results_command(const ResultsArgs& a) {
  // Reading never writes: the database is opened read-only (and must be an erythro study database).
  if (!a.csv.empty() && a.csv != "-") check_output_file(a.csv, "--csv");
  if (!a.curves.empty()) check_output_directory(a.curves, "--curves");
  if (!a.report.empty()) check_output_directory(a.report, "--report");
  const ResultsDatabase db(database_of(a.study), ResultsDatabase::Mode::ReadOnly);
  // A column that no stored case has is a typo, not a column of dashes.
  if (!a.columns.empty()) {
    std::set<std::string> known;
    for (const auto& [hash, values] : db.scalars())
      for (const auto& [key, value] : values) known.insert(key);
    for (const std::string& c : a.columns)
      if (!known.empty() && !known.count(c)) {
        std::string near;
        const std::string head = c.substr(0, c.find('.'));
        for (const std::string& k : known)
          if (k.rfind(head, 0) == 0 && near.size() < 400) near += (near.empty() ? "" : ", ") + k;
        throw InputError("--columns", c,
                         fmt::format("a summary number that the stored cases have (dotted path){}",
                                     near.empty() ? fmt::format("; e.g. {}", *known.begin())
                                                  : fmt::format("; those starting \"{}\": {}", head, near)));
      }
  }
  const auto unverified = [&db] {
    if (db.unverified_rows() > 0)
      std::fprintf(stderr,
                   "erythro results: %ld rows of %s were stored without checksums (by an erythro before schema 2) and are "
                   "unverified; `erythro sweep --retry ok not_converged diverged refused error timeout` stores them anew\n",
                   db.unverified_rows(), db.path().string().c_str());
  };
  if (a.digest) {
    std::printf("%s\n", db.content_digest().c_str());
    unverified();
    return kExitOk;
  }
  if (!a.csv.empty()) {
    const std::string text = results_csv(db, a.columns);
    if (a.csv == "-") std::fputs(text.c_str(), stdout);
    else write_file_atomic(a.csv, text);
  }
  if (!a.curves.empty()) {
    const int n = export_curves(db, a.curves);
    std::fprintf(stderr, "erythro results: %d curve files written under %s\n", n, a.curves.c_str());
  }
  if (!a.report.empty()) {
    const auto path = write_study_report(db, a.report, a.columns);
    std::fprintf(stderr, "erythro results: report %s\n", path.string().c_str());
  }
  if (!a.csv.empty() || !a.curves.empty() || !a.report.empty()) {
    unverified();
    return kExitOk;
  }
  // The listing.
  const auto cases = db.cases();
  const auto scalars = db.scalars();
  const std::string scenario = db.meta("scenario").value_or("rest");
  const std::vector<std::string> cols = a.columns.empty() ? headline_columns(scenario) : a.columns;
  std::map<std::string, long> by;
  for (const auto& c : cases) ++by[to_string(c.status)];
  std::string counts;
  for (const auto& [s, n] : by) counts += fmt::format("{}{} {}", counts.empty() ? "" : ", ", n, s);
  std::printf("# study %s (%s): %zu of %s cases stored (%s); database %s\n", db.meta("study_name").value_or("?").c_str(),
              scenario.c_str(), cases.size(), db.meta("cases").value_or("?").c_str(), counts.c_str(), db.path().string().c_str());
  std::printf("position\thash\tstatus\twall_s");
  for (const auto& c : cols) std::printf("\t%s", c.c_str());
  std::printf("\tlabel\n");
  for (const auto& c : cases) {
    std::printf("%ld\t%s\t%s\t%.2f", c.position, c.hash.c_str(), to_string(c.status).c_str(), c.wall_s);
    const auto it = scalars.find(c.hash);
    for (const auto& k : cols) {
      if (it != scalars.end())
        if (const auto v = it->second.find(k); v != it->second.end()) {
          std::printf("\t%.6g", v->second);
          continue;
        }
      std::printf("\t-");
    }
    std::printf("\t%s%s\n", c.label.c_str(), c.message.empty() ? "" : ("  [" + c.message + "]").c_str());
  }
  unverified();
  return kExitOk;
}

}  // namespace

Runner add_results_command(CLI::App& app) {
  auto a = std::make_shared<ResultsArgs>();
  CLI::App* sub = app.add_subcommand(
      "results", "List or export (CSV) what a study's results database holds (read-only; a damaged database is refused)");
  sub->add_option("study", a->study, "the study file (TOML) or its database (.sqlite)")->required();
  sub->add_option("--csv", a->csv, "write one row per case (inputs, every summary number, status, timing) to FILE, or - for stdout");
  sub->add_option("--columns", a->columns, "summary numbers to show or export, by dotted path (e.g. force_200nm_nN hertz.hertz.E_kPa)")
      ->expected(1, -1);
  sub->add_option("--curves", a->curves, "write every case's stored CSV tables to DIR/<hash>/");
  sub->add_option("--report", a->report, "write the study's report (report.html: a bar chart per summary number, --columns or the "
                                         "scenario's headline numbers; the cases' table) into DIR");
  sub->add_flag("--digest", a->digest, "print a digest of the stored content (inputs, statuses, summaries, curves; not timing)");
  return [a] { return run_results_command(*a); };
}

}  // namespace erythro::cli
