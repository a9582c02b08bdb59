#include "erythro/io/output_path.hpp"

#include <climits>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <string>
#include <system_error>

#include <fmt/format.h>

#include "erythro/core/error.hpp"

namespace erythro {
namespace {

namespace fs = std::filesystem;

std::string quoted(const fs::path& p) { return fmt::format("\"{}\"", p.string()); }

void check_lengths(const fs::path& p, std::string_view field) {
  if (p.empty()) throw InputError(std::string(field), "\"\"", "a path, e.g. out/run");
  if (p.native().size() >= PATH_MAX)
    throw InputError(std::string(field), fmt::format("a path of {} characters", p.native().size()),
                     fmt::format("a path of at most {} characters", PATH_MAX - 1));
  for (const fs::path& part : p)
    if (part.native().size() > NAME_MAX)
      throw InputError(std::string(field), fmt::format("a name of {} characters in {}", part.native().size(), quoted(p)),
                       fmt::format("names of at most {} characters", NAME_MAX));
}

// Whether a file can be created in the existing directory `dir`: creates and removes a probe.
void check_writable(const fs::path& dir, const fs::path& asked, std::string_view field) {
  const fs::path probe = dir / fmt::format(".erythro-probe-{}", static_cast<long long>(::getpid()));
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0) {
    const int err = errno;
    throw InputError(std::string(field), quoted(asked),
                     fmt::format("a location where files can be written; creating a file in {} failed ({})",
                                 dir.string(), std::generic_category().message(err)));
  }
  ::close(fd);
  ::unlink(probe.c_str());
}

}  // namespace

void check_output_directory(const fs::path& dir, std::string_view field) {
  check_lengths(dir, field);
  // The directory itself when it exists, else its nearest existing ancestor.
  fs::path at = dir;
  for (;;) {
    struct stat st {};
    if (::stat(at.c_str(), &st) == 0) {
      if (!S_ISDIR(st.st_mode))
        throw InputError(std::string(field), quoted(dir),
                         at == dir ? "a directory; this path is an existing file"
                                   : fmt::format("a directory; {} in its path is an existing file", quoted(at)));
      check_writable(at, dir, field);
      return;
    }
    const int err = errno;
    if (err != ENOENT)
      throw InputError(std::string(field), quoted(dir),
                       fmt::format("a usable directory; {} cannot be inspected ({})", quoted(at),
                                   std::generic_category().message(err)));
    if (at == "." || at == "/")
      throw InputError(std::string(field), quoted(dir),
                       fmt::format("a usable directory; {} does not exist", quoted(at)));
    at = at.has_parent_path() && at.parent_path() != at ? at.parent_path() : fs::path(dir.is_absolute() ? "/" : ".");
  }
}

void check_output_file(const fs::path& file, std::string_view field) {
  check_lengths(file, field);
  if (!file.has_filename()) throw InputError(std::string(field), quoted(file), "a file name, not a directory");
  struct stat st {};
  if (::stat(file.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) throw InputError(std::string(field), quoted(file), "a file; this path is a directory");
    if (!S_ISREG(st.st_mode)) return;  // a device, FIFO, socket: written in place
  }
  check_output_directory(file.has_parent_path() ? file.parent_path() : fs::path("."), field);
}

}  // namespace erythro
