#include "read_text_file.hpp"

#include <cerrno>
#include <fstream>
#include <sstream>
#include <system_error>

#include "erythro/core/error.hpp"

namespace erythro::io_detail {

std::string read_text_file(const std::filesystem::path& path, std::string_view what) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(std::string(what), path.string(), "a file, not a directory");
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int err = errno;
    throw InputError(std::string(what), path.string(),
                     "an existing, readable file (" +
                         (err != 0 ? std::generic_category().message(err) : std::string("cannot open")) + ")");
  }
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad())
    throw InputError(std::string(what), path.string(), "a readable file (read error)");
  return std::move(buffer).str();
}

}  // namespace erythro::io_detail
