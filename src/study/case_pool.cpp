#include "erythro/study/case_pool.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <ctime>
#include <fstream>
#include <sstream>
#include <thread>

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "erythro/core/error.hpp"

extern char** environ;

namespace erythro {
namespace {

std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return "";
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string last_line(const std::string& text) {
  std::istringstream in(text);
  std::string line, last;
  while (std::getline(in, line)) {
    // a progress line rewritten with '\r' keeps its last part
    const std::size_t cr = line.find_last_of('\r');
    if (cr != std::string::npos) line = line.substr(cr + 1);
    if (line.find_first_not_of(" \t") != std::string::npos) last = line;
  }
  return last;
}

nlohmann::json inputs_json(const StudyCase& c) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [k, v] : c.parameters) {
    if (v.args.empty()) j[k] = false;
    else if (v.args.size() == 1 && v.args[0].empty()) j[k] = true;
    else if (v.args.size() == 1) j[k] = v.args[0];
    else j[k] = v.args;
  }
  return j;
}

}  // namespace

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::filesystem::path case_directory(const StudySpec& spec, const StudyCase& c) { return spec.runs_directory() / c.hash; }

CasePool::CasePool(std::filesystem::path executable, int slots, std::string worker)
    : executable_(std::move(executable)), slots_(std::max(1, slots)), worker_(std::move(worker)) {}

int CasePool::threads_per_case() const {
  const unsigned hc = std::thread::hardware_concurrency();
  return std::max(1, static_cast<int>(hc == 0 ? 1 : hc) / slots_);
}

CasePool::~CasePool() { kill_all(); }

void CasePool::start(const StudySpec& spec, const StudyCase& c, long position, const std::filesystem::path& dir) {
  if (!has_free_slot()) throw Error("CasePool::start: no free slot");
  std::error_code ec;
  std::filesystem::remove_all(dir, ec);
  std::filesystem::create_directories(dir);
  // Everything the child needs is built before fork: after it only async-signal-safe calls.
  std::vector<std::string> args;
  args.push_back(executable_.string());
  for (const std::string& a : c.args) args.push_back(a);
  args.push_back("--out");
  args.push_back(dir.string());
  args.push_back("--quiet");
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::vector<std::string> env;
  for (char** e = environ; *e; ++e) {
    const std::string_view v(*e);
    // The case is not part of the MPI job (if any) that runs the sweep.
    if (v.rfind("OMPI_", 0) == 0 || v.rfind("PMIX_", 0) == 0 || v.rfind("PMI_", 0) == 0) continue;
    if (v.rfind("OMP_NUM_THREADS=", 0) == 0) continue;  // set below
    env.emplace_back(v);
  }
  // Cases side by side share the cores: each case's evaluation threads (core/parallel.hpp) are the
  // cores over the slots, so cases x threads <= cores.
  env.push_back("OMP_NUM_THREADS=" + std::to_string(threads_per_case()));
  std::vector<char*> envp;
  for (std::string& e : env) envp.push_back(e.data());
  envp.push_back(nullptr);
  const std::string out_path = (dir / "stdout.txt").string(), err_path = (dir / "stderr.txt").string();
  const pid_t parent = getpid();
  const std::string exec_failed = "erythro sweep: cannot execute " + executable_.string() + " (errno ";

  const pid_t pid = fork();
  if (pid < 0) throw Error(fmt::format("sweep: cannot start a case process: {}", std::strerror(errno)));
  if (pid == 0) {
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent) _exit(127);
    const int o = open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e = open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int in = open("/dev/null", O_RDONLY);
    if (o < 0 || e < 0 || in < 0) _exit(126);
    dup2(in, 0);
    dup2(o, 1);
    dup2(e, 2);
    close_range(3, ~0U, 0);
    execve(argv[0], argv.data(), envp.data());
    // Only async-signal-safe calls here: the errno's digits by hand.
    char digits[16];
    int n = 0, err = errno;
    do {
      digits[n++] = static_cast<char>('0' + err % 10);
      err /= 10;
    } while (err > 0 && n < 15);
    ssize_t ignored = write(2, exec_failed.data(), exec_failed.size());
    while (n > 0) ignored = write(2, &digits[--n], 1);
    ignored = write(2, ")\n", 2);
    (void)ignored;
    _exit(127);
  }
  running_.push_back(Running{pid, std::chrono::steady_clock::now(), utc_now(), &spec, c, position, dir});
}

std::vector<CaseRecord> CasePool::collect(int wait_ms) {
  std::vector<CaseRecord> done;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(wait_ms);
  for (;;) {
    for (std::size_t i = 0; i < running_.size();) {
      Running& r = running_[i];
      int status = 0;
      const pid_t w = waitpid(r.pid, &status, WNOHANG);
      if (w == r.pid) {
        done.push_back(finish(r, status));
        running_.erase(running_.begin() + static_cast<std::ptrdiff_t>(i));
        continue;
      }
      if (r.spec->timeout_s > 0 && !r.timed_out &&
          std::chrono::duration<double>(std::chrono::steady_clock::now() - r.start).count() > r.spec->timeout_s) {
        kill(r.pid, SIGKILL);
        r.timed_out = true;
      }
      ++i;
    }
    if (!done.empty() || running_.empty() || std::chrono::steady_clock::now() >= deadline) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return done;
}

void CasePool::kill_all() {
  for (Running& r : running_) {
    kill(r.pid, SIGKILL);
    int status = 0;
    waitpid(r.pid, &status, 0);
  }
  running_.clear();
}

CaseRecord CasePool::finish(Running& r, int wait_status) const {
  CaseRecord rec;
  rec.hash = r.c.hash;
  rec.position = r.position;
  rec.label = r.c.label;
  rec.scenario = r.spec->scenario;
  rec.inputs_json = inputs_json(r.c).dump();
  rec.args_json = nlohmann::json(r.c.args).dump();
  rec.erythro_version = ERYTHRO_VERSION;
  rec.worker = worker_;
  rec.started_utc = r.started_utc;
  rec.finished_utc = utc_now();
  rec.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - r.start).count();
  const std::string summary = read_text(r.dir / "summary.json");
  const std::string err = read_text(r.dir / "stderr.txt");
  if (WIFEXITED(wait_status)) rec.exit_code = WEXITSTATUS(wait_status);
  else if (WIFSIGNALED(wait_status)) rec.exit_code = 128 + WTERMSIG(wait_status);
  else rec.exit_code = 255;

  if (r.timed_out) {
    rec.status = CaseStatus::Timeout;
    rec.message = fmt::format("killed after the study's timeout of {:g} s", r.spec->timeout_s);
  } else if (WIFSIGNALED(wait_status)) {
    rec.status = CaseStatus::Error;
    rec.message = fmt::format("the case process died of signal {} ({})", WTERMSIG(wait_status), strsignal(WTERMSIG(wait_status)));
  } else {
    switch (rec.exit_code) {
      case 0: rec.status = CaseStatus::Ok; break;
      case 2: rec.status = CaseStatus::Refused; break;
      case 3: rec.status = CaseStatus::NotConverged; break;
      case 4: rec.status = CaseStatus::Diverged; break;
      default: rec.status = CaseStatus::Error; break;
    }
    if (rec.status == CaseStatus::Refused || rec.status == CaseStatus::Error) rec.message = last_line(err);
  }
  if (!summary.empty() && !r.timed_out) {
    try {
      const SplitSummary sp = split_summary(summary);
      rec.summary_json = sp.summary_json;
      rec.timing_json = sp.timing_json;
      if (rec.status == CaseStatus::NotConverged || rec.status == CaseStatus::Diverged) {
        const nlohmann::json j = nlohmann::json::parse(sp.summary_json);
        if (j.contains("termination") && j["termination"].is_string()) rec.message = j["termination"].get<std::string>();
      }
    } catch (const std::exception& e) {
      rec.status = CaseStatus::Error;
      rec.message = std::string("unreadable summary.json: ") + e.what();
      rec.summary_json.clear();
    }
  } else if (rec.status == CaseStatus::Ok || rec.status == CaseStatus::NotConverged || rec.status == CaseStatus::Diverged) {
    rec.status = CaseStatus::Error;
    rec.message = "the case ended without writing summary.json";
  }
  if (!r.timed_out) {
    std::vector<std::filesystem::path> csvs;
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator(r.dir, ec))
      if (e.is_regular_file() && e.path().extension() == ".csv") csvs.push_back(e.path());
    std::sort(csvs.begin(), csvs.end());
    for (const auto& p : csvs) rec.curves[p.filename().string()] = read_text(p);
  }
  if (!r.spec->keep_outputs) {
    std::error_code ec;
    std::filesystem::remove_all(r.dir, ec);
  }
  return rec;
}

std::string record_to_json(const CaseRecord& r) {
  nlohmann::json j = {{"hash", r.hash},         {"position", r.position},       {"label", r.label},
                      {"scenario", r.scenario}, {"inputs_json", r.inputs_json}, {"args_json", r.args_json},
                      {"status", to_string(r.status)}, {"exit_code", r.exit_code}, {"message", r.message},
                      {"summary_json", r.summary_json}, {"erythro_version", r.erythro_version},
                      {"curves", r.curves},     {"wall_s", r.wall_s},           {"started_utc", r.started_utc},
                      {"finished_utc", r.finished_utc}, {"worker", r.worker},   {"timing_json", r.timing_json}};
  return j.dump();
}

CaseRecord record_from_json(const std::string& text) {
  const nlohmann::json j = nlohmann::json::parse(text);
  CaseRecord r;
  r.hash = j.at("hash");
  r.position = j.at("position");
  r.label = j.at("label");
  r.scenario = j.at("scenario");
  r.inputs_json = j.at("inputs_json");
  r.args_json = j.at("args_json");
  r.status = case_status_from_string(j.at("status"));
  r.exit_code = j.at("exit_code");
  r.message = j.at("message");
  r.summary_json = j.at("summary_json");
  r.erythro_version = j.at("erythro_version");
  r.curves = j.at("curves").get<std::map<std::string, std::string>>();
  r.wall_s = j.at("wall_s");
  r.started_utc = j.at("started_utc");
  r.finished_utc = j.at("finished_utc");
  r.worker = j.at("worker");
  r.timing_json = j.at("timing_json");
  return r;
}

}  // namespace erythro
