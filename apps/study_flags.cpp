#include "study_flags.hpp"

#include <unistd.h>

#include <array>
#include <climits>
#include <cstdio>

#include <fmt/format.h>

#include "erythro/core/error.hpp"
#include "scenario_commands.hpp"

namespace erythro::cli {

bool scenario_has_option(std::string_view scenario, std::string_view option) {
  CLI::App app;
  const CommandAdder add = scenario_command_adder(scenario);
  if (!add) return false;
  add(app);
  CLI::App* sub = app.get_subcommands({}).back();
  return sub->get_option_no_throw("--" + std::string(option)) != nullptr;
}

std::string command_line(const std::vector<std::string>& args) {
  std::string cmd = "erythro";
  for (const std::string& a : args) cmd += " " + (a.find(' ') != std::string::npos ? "'" + a + "'" : a);
  return cmd;
}

std::filesystem::path own_executable() {
  std::array<char, PATH_MAX> buf{};
  const ssize_t n = readlink("/proc/self/exe", buf.data(), buf.size() - 1);
  if (n <= 0) throw Error("cannot find the erythro executable (/proc/self/exe) to run the cases with");
  return std::filesystem::path(std::string(buf.data(), static_cast<std::size_t>(n)));
}

void add_sweep_flags(CLI::App* sub, SweepFlags& f) {
  sub->add_option("--jobs,-j", f.jobs, "concurrent cases (per rank under MPI); default: the machine's cores");
  sub->add_option("--retry", f.retry, "stored statuses to run again: error, timeout, not_converged, diverged, refused")
      ->expected(1, -1);
  sub->add_option("--max-cases", f.max_cases, "start at most this many cases, then stop (a partial sweep)");
  sub->add_flag("--quiet", f.quiet, "no progress line");
}

SweepOptions sweep_options_from(const SweepFlags& f) {
  SweepOptions o;
  o.executable = own_executable();
  o.jobs = f.jobs;
  o.max_cases = f.max_cases;
  for (const std::string& s : f.retry) o.retry.insert(case_status_from_string(s));
  if (!f.quiet) o.log = [](const std::string& m) { std::fprintf(stderr, "erythro sweep: %s\n", m.c_str()); };
  o.validate();
  return o;
}

std::function<void(const SweepProgress&)> sweep_progress_line(bool show, const std::string& prefix) {
  if (!show) return {};
  const bool tty = isatty(STDERR_FILENO);
  return [tty, prefix](const SweepProgress& p) {
    const long todo = p.total - p.skipped;
    const double eta = p.finished > 0 ? p.elapsed_s / static_cast<double>(p.finished) * static_cast<double>(todo - p.finished) : 0;
    const std::string line =
        fmt::format("{}{}/{} cases ({} stored before), {} failed, {} running, {:.0f} s elapsed{}", prefix,
                    p.skipped + p.finished, p.total, p.skipped, p.failed, p.running, p.elapsed_s,
                    p.finished > 0 && p.finished < todo ? fmt::format(", ~{:.0f} s left", eta) : "");
    if (tty) {
      std::fprintf(stderr, "\r%-110s", line.c_str());
      if (p.finished == todo) std::fputc('\n', stderr);
    } else if (p.last && p.last->status != CaseStatus::Ok) {
      std::fprintf(stderr, "%s; case %s (%s): %s %s\n", line.c_str(), p.last->hash.c_str(), p.last->label.c_str(),
                   to_string(p.last->status).c_str(), p.last->message.c_str());
    } else if (p.finished == todo || p.finished % 10 == 0) {
      std::fprintf(stderr, "%s\n", line.c_str());
    }
    std::fflush(stderr);
  };
}

}  // namespace erythro::cli
