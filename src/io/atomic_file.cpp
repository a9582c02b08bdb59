#include "erythro/io/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <string>
#include <system_error>

#include <fmt/format.h>

#include "erythro/core/error.hpp"

namespace erythro {
namespace {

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

void write_file_atomic(const std::filesystem::path& path, std::string_view content) {
  if (path.empty()) throw Error("cannot write a file with an empty path");
  if (!path.has_filename())
    throw Error(fmt::format("cannot write {}: the path names a directory, not a file", path.string()));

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

  const char* data = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, data, left);
    if (n < 0) {
      const int err = errno;
      if (err == EINTR) continue;
      fail(path, temp, fd, fmt::format("write to {} failed ({})", temp.string(), errno_text(err)));
    }
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  // Flush to disk before the rename, so that after a crash the target holds either the old or
  // the new content, never a truncated file.
  if (::fsync(fd) != 0) {
    const int err = errno;
    fail(path, temp, fd, fmt::format("flushing {} failed ({})", temp.string(), errno_text(err)));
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
}

}  // namespace erythro
