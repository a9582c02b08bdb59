// CaseRunner: the local runner, and the MPI runner (compiled with MPI when CMake finds it:
// ERYTHRO_HAVE_MPI).
//
// MPI protocol (rank 0 = dispatcher and the one database writer; it runs cases too):
//   worker -> 0  kRequest (empty)      "give me a case"; one per free slot of the worker
//   0 -> worker  kCase (JSON text)     batch_case_to_json; or kStop (empty) when rank 0's runner
//                                      ends; every request is answered by one or the other
//   worker -> 0  kResult (JSON text)   a finished case, record_to_json
//   worker -> 0  kDone (empty)         after its last result; nothing follows it
// Requests that arrive while rank 0 has no case to give wait for the next batch (a calibration
// runs one batch per step), and are answered with kStop when the runner is destroyed.
#include "erythro/study/case_runner.hpp"

#include <chrono>
#include <deque>
#include <set>
#include <thread>
#include <list>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "erythro/core/error.hpp"
#include "erythro/study/case_pool.hpp"
#include "erythro/study/sweep.hpp"
#include "sweep_detail.hpp"

#ifdef ERYTHRO_HAVE_MPI
#define OMPI_SKIP_MPICXX 1   // the C API only (the C++ bindings are deprecated)
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#endif

namespace erythro {

std::string batch_case_to_json(const BatchCase& b) {
  nlohmann::json params = nlohmann::json::array();
  for (const auto& [k, v] : b.c.parameters) params.push_back({{"key", k}, {"args", v.args}});
  const nlohmann::json j = {{"scenario", b.spec->scenario},
                            {"name", b.spec->name},
                            {"directory", b.spec->directory.string()},
                            {"timeout_s", b.spec->timeout_s},
                            {"keep_outputs", b.spec->keep_outputs},
                            {"args", b.c.args},
                            {"hash", b.c.hash},
                            {"label", b.c.label},
                            {"parameters", params},
                            {"position", b.position}};
  return j.dump();
}

OwnedBatchCase batch_case_from_json(const std::string& text) {
  const nlohmann::json j = nlohmann::json::parse(text);
  OwnedBatchCase o;
  o.spec = std::make_unique<StudySpec>();
  o.spec->scenario = j.at("scenario");
  o.spec->name = j.at("name");
  o.spec->directory = j.at("directory").get<std::string>();
  o.spec->timeout_s = j.at("timeout_s");
  o.spec->keep_outputs = j.at("keep_outputs");
  o.b.spec = o.spec.get();
  o.b.c.args = j.at("args").get<std::vector<std::string>>();
  o.b.c.hash = j.at("hash");
  o.b.c.label = j.at("label");
  for (const auto& p : j.at("parameters"))
    o.b.c.parameters.emplace_back(p.at("key").get<std::string>(), StudyValue{p.at("args").get<std::vector<std::string>>()});
  o.b.position = j.at("position");
  return o;
}

namespace {

// The cases of a batch that this process runs, each claimed in the database just before it is
// handed out; a case another live process has claimed is deferred and rechecked every second
// (stored by its claimant: done; its claimant gone: claimed and run here).
class ClaimQueue {
 public:
  static constexpr double kLeaseS = 120;   // a claim holds this long on another host without renewal
  static constexpr double kRenewS = 20;    // this process renews its claims this often

  ClaimQueue(const std::vector<BatchCase>& batch, ResultsDatabase& db, const SweepOptions& o)
      : db_(db), retry_(o.retry), log_(o.log) {
    for (const BatchCase& b : batch) queue_.push_back(&b);
  }

  // The next case to run now (claimed), or nullptr when none is (the rest are stored or deferred).
  const BatchCase* next() {
    while (!queue_.empty()) {
      const BatchCase* b = queue_.front();
      queue_.pop_front();
      CaseClaim holder;
      switch (db_.claim(b->c.hash, retry_, kLeaseS, &holder)) {
        case ClaimResult::Claimed: return b;
        case ClaimResult::Stored: ++by_others_; break;
        case ClaimResult::Busy: deferred_.push_back(Deferred{b, holder}); break;
      }
    }
    return nullptr;
  }
  bool has_queued() const { return !queue_.empty(); }
  bool waiting() const { return !deferred_.empty(); }
  long by_others() const { return by_others_; }

  // At most once a second: renews this process's claims (every kRenewS) and rechecks the
  // deferred cases.
  void poll() {
    const auto now = std::chrono::steady_clock::now();
    if (now < next_poll_) return;
    next_poll_ = now + std::chrono::seconds(1);
    if (now >= next_renew_) {
      db_.renew_claims(kLeaseS);
      next_renew_ = now + std::chrono::seconds(static_cast<int>(kRenewS));
    }
    if (deferred_.empty()) return;
    std::vector<Deferred> still;
    for (Deferred& d : deferred_) {
      CaseClaim holder;
      switch (db_.claim(d.b->c.hash, retry_, kLeaseS, &holder)) {
        case ClaimResult::Claimed:
          say(fmt::format("case {} ({}): its claimant {} pid {} is gone; running it here", d.b->c.hash, d.b->c.label,
                          d.holder.owner.host, d.holder.owner.pid));
          queue_.push_front(d.b);
          break;
        case ClaimResult::Stored: ++by_others_; break;
        case ClaimResult::Busy:
          d.holder = holder;
          still.push_back(d);
          break;
      }
    }
    deferred_ = std::move(still);
    if (!deferred_.empty() && (deferred_.size() != last_said_ || now >= next_say_)) {
      std::string list;
      for (std::size_t i = 0; i < deferred_.size() && i < 5; ++i)
        list += fmt::format("{}{} ({} pid {})", i ? ", " : "", deferred_[i].b->c.hash, deferred_[i].holder.owner.host,
                            deferred_[i].holder.owner.pid);
      say(fmt::format("waiting for {} case{} claimed by another sweep of this study: {}{}", deferred_.size(),
                      deferred_.size() == 1 ? "" : "s", list, deferred_.size() > 5 ? ", ..." : ""));
      last_said_ = deferred_.size();
      next_say_ = now + std::chrono::seconds(30);
    }
  }

  // After an error: this process's claims go (its cases have been killed).
  void release() noexcept {
    try {
      db_.release_claims();
    } catch (...) {
    }
  }

 private:
  struct Deferred {
    const BatchCase* b;
    CaseClaim holder;
  };
  void say(const std::string& m) const {
    if (log_) log_(m);
  }
  ResultsDatabase& db_;
  std::set<CaseStatus> retry_;
  std::function<void(const std::string&)> log_;
  std::deque<const BatchCase*> queue_;
  std::vector<Deferred> deferred_;
  long by_others_ = 0;
  std::size_t last_said_ = 0;
  std::chrono::steady_clock::time_point next_poll_{}, next_renew_{}, next_say_{};
};

class LocalRunner final : public CaseRunner {
 public:
  explicit LocalRunner(const SweepOptions& o)
      : options_(o), pool_(o.executable, sweep_detail::resolve_jobs(o.jobs), "local") {}
  long run(const std::vector<BatchCase>& batch, ResultsDatabase& db,
           const std::function<void(const CaseRecord&, long)>& on_done) override {
    ClaimQueue q(batch, db, options_);
    try {
      while (q.has_queued() || pool_.running() > 0 || q.waiting()) {
        while (pool_.has_free_slot()) {
          const BatchCase* b = q.next();
          if (!b) break;
          pool_.start(*b->spec, b->c, b->position, case_directory(*b->spec, b->c));
        }
        for (const CaseRecord& r : pool_.collect(200)) {
          db.store(r);
          on_done(r, pool_.running());
        }
        q.poll();
        if (pool_.running() == 0 && !q.has_queued() && q.waiting())
          std::this_thread::sleep_for(std::chrono::milliseconds(200));  // only other processes' cases are left
      }
    } catch (...) {
      pool_.kill_all();
      q.release();
      throw;
    }
    return q.by_others();
  }

 private:
  SweepOptions options_;
  CasePool pool_;
};

#ifdef ERYTHRO_HAVE_MPI

constexpr int kRequest = 1, kResult = 2, kDone = 3, kCase = 10, kStop = 11;

std::string receive_text(int source, int tag) {
  MPI_Status st;
  MPI_Probe(source, tag, MPI_COMM_WORLD, &st);
  int n = 0;
  MPI_Get_count(&st, MPI_CHAR, &n);
  std::string s(static_cast<std::size_t>(n), '\0');
  MPI_Recv(s.data(), n, MPI_CHAR, source, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return s;
}
void send_text(const std::string& s, int dest, int tag) {
  MPI_Send(s.data(), static_cast<int>(s.size()), MPI_CHAR, dest, tag, MPI_COMM_WORLD);
}
void send_empty(int dest, int tag) { MPI_Send(nullptr, 0, MPI_CHAR, dest, tag, MPI_COMM_WORLD); }
void receive_empty(int source, int tag) { MPI_Recv(nullptr, 0, MPI_CHAR, source, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE); }

class MpiRunner final : public CaseRunner {
 public:
  MpiRunner(const SweepOptions& o, int size)
      : options_(o), pool_(o.executable, sweep_detail::resolve_jobs(o.jobs), "rank 0"), size_(size) {}
  ~MpiRunner() override {
    for (int src : waiting_) send_empty(src, kStop);
    waiting_.clear();
    int done = 0;
    while (done < size_ - 1) {
      MPI_Status st;
      MPI_Probe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &st);
      if (st.MPI_TAG == kRequest) {
        receive_empty(st.MPI_SOURCE, kRequest);
        send_empty(st.MPI_SOURCE, kStop);
      } else if (st.MPI_TAG == kDone) {
        receive_empty(st.MPI_SOURCE, kDone);
        ++done;
      } else {
        (void)receive_text(st.MPI_SOURCE, st.MPI_TAG);  // a result after an error: dropped
      }
    }
    MPI_Finalize();
  }
  int ranks() const override { return size_; }

  long run(const std::vector<BatchCase>& batch, ResultsDatabase& db,
           const std::function<void(const CaseRecord&, long)>& on_done) override {
    ClaimQueue q(batch, db, options_);
    long remote = 0;
    try {
      while (q.has_queued() || pool_.running() > 0 || remote > 0 || q.waiting()) {
        while (pool_.has_free_slot()) {
          const BatchCase* b = q.next();
          if (!b) break;
          pool_.start(*b->spec, b->c, b->position, case_directory(*b->spec, b->c));
        }
        while (!waiting_.empty()) {
          const BatchCase* b = q.next();
          if (!b) break;
          send_text(batch_case_to_json(*b), waiting_.front(), kCase);
          ++remote;
          waiting_.pop_front();
        }
        bool any = false;
        for (;;) {
          int flag = 0;
          MPI_Status st;
          MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st);
          if (!flag) break;
          any = true;
          if (st.MPI_TAG == kRequest) {
            receive_empty(st.MPI_SOURCE, kRequest);
            if (const BatchCase* b = q.next()) {
              send_text(batch_case_to_json(*b), st.MPI_SOURCE, kCase);
              ++remote;
            } else {
              waiting_.push_back(st.MPI_SOURCE);
            }
          } else if (st.MPI_TAG == kResult) {
            const CaseRecord r = record_from_json(receive_text(st.MPI_SOURCE, kResult));
            --remote;
            db.store(r);
            on_done(r, pool_.running() + remote);
          } else {
            throw Error(fmt::format("sweep (MPI): unexpected message tag {} from rank {}", st.MPI_TAG, st.MPI_SOURCE));
          }
        }
        for (const CaseRecord& r : pool_.collect(any ? 0 : 20)) {
          db.store(r);
          on_done(r, pool_.running() + remote);
        }
        q.poll();
        if (pool_.running() == 0 && remote == 0 && !q.has_queued() && q.waiting())
          std::this_thread::sleep_for(std::chrono::milliseconds(200));
      }
    } catch (...) {
      pool_.kill_all();
      q.release();
      throw;
    }
    return q.by_others();
  }

 private:
  SweepOptions options_;
  CasePool pool_;
  int size_;
  std::deque<int> waiting_;  // ranks whose request awaits a case
};

void serve_cases(const SweepOptions& o, int rank) {
  const int slots = sweep_detail::resolve_jobs(o.jobs);
  CasePool pool(o.executable, slots, fmt::format("rank {}", rank));
  std::list<OwnedBatchCase> running;  // keeps each case's spec alive while it runs
  int outstanding = 0;
  bool stopped = false;
  while (true) {
    while (!stopped && pool.running() + outstanding < slots) {
      send_empty(0, kRequest);
      ++outstanding;
    }
    int flag = 0;
    MPI_Status st;
    MPI_Iprobe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st);
    while (flag) {
      if (st.MPI_TAG == kCase) {
        running.push_back(batch_case_from_json(receive_text(0, kCase)));
        --outstanding;
        const BatchCase& b = running.back().b;
        pool.start(*b.spec, b.c, b.position, case_directory(*b.spec, b.c));
      } else if (st.MPI_TAG == kStop) {
        receive_empty(0, kStop);
        --outstanding;
        stopped = true;
      } else {
        throw Error(fmt::format("sweep (MPI) rank {}: unexpected message tag {}", rank, st.MPI_TAG));
      }
      MPI_Iprobe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st);
    }
    for (const CaseRecord& r : pool.collect(20)) {
      send_text(record_to_json(r), 0, kResult);
      running.remove_if([&r](const OwnedBatchCase& owned) { return owned.b.c.hash == r.hash; });
    }
    if (stopped && outstanding == 0 && pool.running() == 0) {
      send_empty(0, kDone);
      return;
    }
  }
}

#endif

}  // namespace

#ifdef ERYTHRO_HAVE_MPI
bool built_with_mpi() { return true; }
#else
bool built_with_mpi() { return false; }
#endif

std::unique_ptr<CaseRunner> CaseRunner::create(const SweepOptions& options) {
  options.validate();
#ifdef ERYTHRO_HAVE_MPI
  if (mpi_launched()) {
    int initialized = 0;
    MPI_Initialized(&initialized);
    if (!initialized) MPI_Init(nullptr, nullptr);
    int rank = 0, size = 1;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    if (rank == 0) return std::make_unique<MpiRunner>(options, size);
    try {
      serve_cases(options, rank);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "erythro (MPI rank %d): %s\n", rank, e.what());
      MPI_Abort(MPI_COMM_WORLD, 1);
    }
    MPI_Finalize();
    return nullptr;
  }
#endif
  return std::make_unique<LocalRunner>(options);
}

}  // namespace erythro
