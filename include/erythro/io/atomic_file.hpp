#pragma once
#include <filesystem>
#include <string_view>

namespace erythro {

// Writes `content` to `path` so that a reader never sees a half-written file: the bytes go to a
// temporary file in the same directory, which is flushed and then renamed over `path`.
// Creates missing parent directories. Throws erythro::Error naming the path on any failure.
void write_file_atomic(const std::filesystem::path& path, std::string_view content);

}  // namespace erythro
