#pragma once
#include <filesystem>
#include <string_view>

namespace erythro {

// Writes `content` to `path` so that a reader never sees a half-written file: the bytes go to a
// temporary file in the same directory, which is flushed and then renamed over `path`.
// Creates missing parent directories. A symbolic link is followed: the file it names is replaced
// and the link stays. What is not a regular file - a device (/dev/null, /dev/full), a FIFO, a
// socket, /dev/stdout and the other /proc/self/fd names - is written in place (appended), so it
// is never replaced by a regular file; a write that fails there (/dev/full: no space) throws.
// Throws erythro::Error naming the path on any failure.
void write_file_atomic(const std::filesystem::path& path, std::string_view content);

}  // namespace erythro
