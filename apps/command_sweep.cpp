// erythro sweep: run a study file's cases (locally, or across the ranks of an MPI job), kept in
// its results database; a rerun resumes.
#include <cstdio>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "study_flags.hpp"
#include "erythro/study/study_spec.hpp"
#include "erythro/study/study_report.hpp"
#include "erythro/study/sweep.hpp"
#include "erythro/io/output_path.hpp"

namespace erythro::cli {
namespace {

struct SweepArgs {
  std::string study;
  SweepFlags flags;
  bool list = false;
};

int run_sweep_command(const SweepArgs& a) {
  const StudySpec spec = load_study_file(a.study, scenario_has_option);
  if (a.list) {
    const auto cases = spec.expand();
    std::printf("# study %s: %zu cases of `erythro %s`, database %s\n", spec.name.c_str(), cases.size(),
                spec.scenario.c_str(), spec.database_path().string().c_str());
    for (std::size_t i = 0; i < cases.size(); ++i) {
      std::printf("%zu\t%s\t%s\t%s\n", i, cases[i].hash.c_str(), cases[i].label.c_str(), command_line(cases[i].args).c_str());
    }
    return kExitOk;
  }
  SweepOptions o = sweep_options_from(a.flags);
  const bool mpi = mpi_launched();
  o.progress = sweep_progress_line(!a.flags.quiet, fmt::format("erythro sweep {}{}: ", spec.name, mpi ? " (MPI)" : ""));
  check_output_file(spec.database_path(), "study database");  // where the results go, before any case runs
  const SweepSummary s = run_sweep(spec, o);
  if (s.rank != 0) return kExitOk;
  nlohmann::json j = {{"study", spec.name},        {"scenario", spec.scenario}, {"database", s.database.string()},
                      {"cases", s.total},          {"stored_before", s.skipped}, {"ran", s.ran},
                      {"stored_by_others", s.by_others},
                      {"complete", s.complete},    {"all_ok", s.all_ok()},     {"wall_s", s.wall_s},
                      {"ranks", s.ranks},          {"mpi", mpi}};
  nlohmann::json by = nlohmann::json::object();
  for (const auto& [st, n] : s.by_status) by[to_string(st)] = n;
  j["stored_by_status"] = by;
  const std::filesystem::path report = write_study_report(ResultsDatabase(s.database), spec.directory / (spec.name + ".report"));
  j["report"] = report.string();
  std::puts(j.dump(2).c_str());
  std::fprintf(stderr, "erythro sweep %s: %ld cases, %ld stored before, %ld run in %.1f s%s%s; %s\n", spec.name.c_str(), s.total,
               s.skipped, s.ran, s.wall_s, mpi ? fmt::format(" on {} ranks", s.ranks).c_str() : "",
               s.by_others > 0 ? fmt::format(", {} run by another sweep of the study", s.by_others).c_str() : "",
               s.all_ok() ? "all ok" : (s.complete ? "some cases did not end ok (see `erythro results`)" : "incomplete"));
  return s.all_ok() ? kExitOk : kExitNotConverged;
}

}  // namespace

Runner add_sweep_command(CLI::App& app) {
  auto a = std::make_shared<SweepArgs>();
  CLI::App* sub = app.add_subcommand(
      "sweep", "Run a study file's cases (parameter lists, ranges, grids), kept in a SQLite database; reruns resume; under mpirun across ranks");
  sub->add_option("study", a->study, "the study file (TOML)")->required();
  add_sweep_flags(sub, a->flags);
  sub->add_flag("--list", a->list, "print the cases (position, hash, varied values, command) and stop");
  return [a] { return run_sweep_command(*a); };
}

}  // namespace erythro::cli
