#include "erythro/io/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <string>
#include <system_error>

#include <fmt/format.h>

#include "erythro/core/error.hpp"

namespace erythro {

// The innermost DeferredFlush of this thread (null: none) and write_file_atomic's way in.
struct DeferredFlushAccess {
  static thread_local DeferredFlush* innermost;
  static void record(DeferredFlush& scope, const std::filesystem::path& directory) { scope.directories_.push_back(directory); }
};
thread_local DeferredFlush* DeferredFlushAccess::innermost = nullptr;

namespace {

std::atomic<unsigned long long> flushes{0};

std::string errno_text(int err) { return std::generic_category().message(err); }

// Unique within this process (counter) and across processes (pid): ".<name>.tmp-<pid>-<counter>".
std::filesystem::path temp_path_for(const std::filesystem::path& target) {
  static std::atomic<unsigned long long> counter{0};
  const unsigned long long n = counter.fetch_add(1);
  const std::string name = fmt::format(".{}.tmp-{}-{}", target.filename().string(),
                                       static_cast<long long>(::getpid()), n);
  return target.parent_path() / name;
}

// Removes the temporary file (ignoring errors) and throws Error naming the target and the reason.
[[noreturn]] void fail(const std::filesystem::path& target, const std::filesystem::path& temp,
                       int fd, const std::string& what) {
  if (fd >= 0) ::close(fd);
  if (!temp.empty()) {
    std::error_code ignored;
    std::filesystem::remove(temp, ignored);
  }
  throw Error(fmt::format("cannot write {}: {}", target.string(), what));
}

}  // namespace

namespace {

// Writes all of content to fd (retrying short writes and EINTR); returns 0 or the errno.
int write_all(int fd, std::string_view content) {
  const char* data = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, data, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  return 0;
}

// Writes to what is not a regular file (a device such as /dev/null or /dev/full, a FIFO, a
// socket, the terminal or pipe behind /dev/stdout) in place: a rename would replace the device
// node or the link with a regular file. Appends, so /dev/stdout redirected to a file keeps it.
void write_in_place(const std::filesystem::path& target, std::string_view content) {
  const int fd = ::open(target.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) {
    const int err = errno;
    fail(target, {}, -1, fmt::format("cannot open it for writing ({})", errno_text(err)));
  }
  if (const int err = write_all(fd, content))
    fail(target, {}, fd, fmt::format("write failed ({})", errno_text(err)));  // e.g. /dev/full: ENOSPC
  if (::close(fd) != 0) {
    const int err = errno;
    fail(target, {}, -1, fmt::format("closing it failed ({})", errno_text(err)));
  }
}

// The temporary-file-then-rename write of a regular file (absent or present) at `path`, whose
// last component is not a symbolic link.
void replace_regular_file(const std::filesystem::path& path, std::string_view content) {
  const std::filesystem::path parent = path.parent_path();
  if (!parent.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(parent, ec);
    if (ec)
      fail(path, {}, -1,
           fmt::format("cannot create directory {} ({})", parent.string(), ec.message()));
  }

  const std::filesystem::path temp = temp_path_for(path);
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) {
    const int err = errno;
    fail(path, {}, -1,
         fmt::format("cannot create temporary file {} ({})", temp.string(), errno_text(err)));
  }

  if (const int err = write_all(fd, content))
    fail(path, temp, fd, fmt::format("write to {} failed ({})", temp.string(), errno_text(err)));
  // Flush to disk before the rename, so that after a crash the target holds either the old or
  // the new content, never a truncated file; in a DeferredFlush, its flush() does that for the
  // scope's files at once, before the file that vouches for them is written.
  DeferredFlush* scope = DeferredFlushAccess::innermost;
  if (scope == nullptr) {
    ++flushes;
    if (::fsync(fd) != 0) {
      const int err = errno;
      fail(path, temp, fd, fmt::format("flushing {} failed ({})", temp.string(), errno_text(err)));
    }
  }
  if (::close(fd) != 0) {
    const int err = errno;
    fail(path, temp, -1, fmt::format("closing {} failed ({})", temp.string(), errno_text(err)));
  }

  std::error_code ec;
  std::filesystem::rename(temp, path, ec);
  if (ec)
    fail(path, temp, -1,
         fmt::format("renaming {} over it failed ({})", temp.string(), ec.message()));
  if (scope != nullptr) DeferredFlushAccess::record(*scope, std::filesystem::absolute(parent.empty() ? std::filesystem::path(".") : parent));
}

// /proc's names (/proc/self/fd/1, where /dev/stdout leads) are the process's open files, not
// files of a directory: written in place whatever they lead to.
bool under_proc(const std::filesystem::path& path) {
  std::error_code ec;
  const std::filesystem::path abs = std::filesystem::absolute(path, ec).lexically_normal();
  if (ec) return false;
  auto it = abs.begin();
  if (it == abs.end() || ++it == abs.end()) return false;
  return *it == "proc";
}

}  // namespace

DeferredFlush::DeferredFlush() : enclosing_(DeferredFlushAccess::innermost) { DeferredFlushAccess::innermost = this; }

DeferredFlush::~DeferredFlush() {
  // Scopes end in the reverse order of their start (they are not movable and live on one thread).
  DeferredFlushAccess::innermost = enclosing_;
  if (enclosing_ != nullptr)
    enclosing_->directories_.insert(enclosing_->directories_.end(), directories_.begin(), directories_.end());
}

void DeferredFlush::flush() {
  std::vector<dev_t> done;
  for (const std::filesystem::path& dir : directories_) {
    struct stat st {};
    if (::stat(dir.c_str(), &st) != 0) {
      const int err = errno;
      if (err == ENOENT) continue;  // removed since, and its files with it: nothing to flush
      throw Error(fmt::format("cannot flush the files written in {} to disk: cannot inspect the directory ({})", dir.string(),
                              errno_text(err)));
    }
    if (std::find(done.begin(), done.end(), st.st_dev) != done.end()) continue;
    const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) {
      const int err = errno;
      throw Error(fmt::format("cannot flush the files written in {} to disk: cannot open the directory ({})", dir.string(),
                              errno_text(err)));
    }
    ++flushes;
    const int rc = ::syncfs(fd);
    const int err = errno;
    ::close(fd);
    if (rc != 0)
      throw Error(fmt::format("cannot flush the files written in {} to disk: syncfs failed ({})", dir.string(), errno_text(err)));
    done.push_back(st.st_dev);
  }
  directories_.clear();
}

void DeferredFlush::write_last(const std::filesystem::path& path, std::string_view content) {
  flush();
  write_file_atomic(path, content);
  flush();
}

unsigned long long disk_flush_count() { return flushes.load(); }

void write_file_atomic(const std::filesystem::path& path, std::string_view content) {
  if (path.empty()) throw Error("cannot write a file with an empty path");
  if (!path.has_filename())
    throw Error(fmt::format("cannot write {}: the path names a directory, not a file", path.string()));

  // The one rule: a regular file (or a new name) is replaced atomically; a symbolic link is
  // followed (the file it names is replaced, the link stays); anything else - a device, a FIFO,
  // a socket, /dev/stdout - is written in place.
  std::filesystem::path target = path;
  for (int hops = 0;; ++hops) {
    if (under_proc(target)) return write_in_place(target, content);
    struct stat link_status {};
    if (::lstat(target.c_str(), &link_status) != 0) {
      const int err = errno;
      if (err == ENOENT) return replace_regular_file(target, content);
      fail(path, {}, -1, fmt::format("cannot inspect {} ({})", target.string(), errno_text(err)));
    }
    if (S_ISLNK(link_status.st_mode)) {
      if (hops >= 40) fail(path, {}, -1, "more than 40 symbolic links to follow");
      std::error_code ec;
      const std::filesystem::path next = std::filesystem::read_symlink(target, ec);
      if (ec) fail(path, {}, -1, fmt::format("cannot read the link {} ({})", target.string(), ec.message()));
      target = next.is_absolute() ? next : target.parent_path() / next;
      continue;
    }
    if (S_ISDIR(link_status.st_mode))
      fail(path, {}, -1, fmt::format("{} is a directory, not a file", target.string()));
    if (S_ISREG(link_status.st_mode)) return replace_regular_file(target, content);
    return write_in_place(target, content);
  }
}

}  // namespace erythro
