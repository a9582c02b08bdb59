#pragma once
#include <filesystem>
#include <string_view>
#include <vector>

namespace erythro {

// Writes `content` to `path` so that a reader never sees a half-written file: the bytes go to a
// temporary file in the same directory, which is flushed to disk (fsync) and then renamed over
// `path`. While a DeferredFlush lives on the calling thread, the flush is left to that scope's
// flush() (see below); the temporary file and the rename are the same.
// Creates missing parent directories. A symbolic link is followed: the file it names is replaced
// and the link stays. What is not a regular file - a device (/dev/null, /dev/full), a FIFO, a
// socket, /dev/stdout and the other /proc/self/fd names - is written in place (appended), so it
// is never replaced by a regular file; a write that fails there (/dev/full: no space) throws.
// Throws erythro::Error naming the path on any failure.
void write_file_atomic(const std::filesystem::path& path, std::string_view content);

// One flush to disk for many files. The regular files that write_file_atomic writes on this
// thread while the scope lives are renamed into place without their own fsync (a reader still
// never sees a half-written file; a crash of the process leaves whole files or none); flush()
// then brings them all to disk with one syncfs per filesystem they are on. A run directory
// writes its files in such a scope, flushes, and only then writes the summary.json that vouches
// for them, so that even after a power loss a directory with a summary.json holds whole files:
// one flush per run instead of one per file (an fsync cost 3-7 ms on the CI machine kind's disk
// while it was busy, and `erythro validate` writes ~320 files; docs/performance.md, issue 17).
//
//   DeferredFlush batch;
//   write_file_atomic(dir / "curve.csv", csv);     // ... many files
//   batch.write_last(dir / "summary.json", json);  // all of them on disk, then the summary
//
// Scopes nest on a thread: the files of an inner scope that ends without flush() pass to the
// enclosing scope. A scope that ends without flush() (a step threw) flushes nothing: its files
// are whole but may not survive a power loss, and no summary.json vouches for them. A file
// written on another thread is flushed on its own as usual. Not copyable or movable.
class DeferredFlush {
 public:
  DeferredFlush();
  ~DeferredFlush();
  DeferredFlush(const DeferredFlush&) = delete;
  DeferredFlush& operator=(const DeferredFlush&) = delete;

  // Brings every file written in this scope (and in inner scopes that ended unflushed) to disk:
  // syncfs on the filesystem of each one's directory, once per filesystem. Throws erythro::Error
  // naming the directory when the flush fails (a write-back error: the disk is full or failing).
  // The scope stays open; later files wait for the next flush().
  void flush();

  // The file that vouches for the others (a run's summary.json): flush(), then `content` written
  // atomically to `path`, then flush() again, so that it reaches the disk after them and with them.
  void write_last(const std::filesystem::path& path, std::string_view content);

  // The files waiting for this scope's flush (diagnostics, tests).
  std::size_t pending() const { return directories_.size(); }

 private:
  friend struct DeferredFlushAccess;  // write_file_atomic's record of the files (atomic_file.cpp)
  std::vector<std::filesystem::path> directories_;  // one entry per file written (its directory)
  DeferredFlush* enclosing_ = nullptr;
};

// How many flushes to disk (fsync or syncfs) this process has made through write_file_atomic
// and DeferredFlush: a diagnostic counter, for tests and benchmarks.
unsigned long long disk_flush_count();

}  // namespace erythro
