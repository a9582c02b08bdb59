#pragma once
#include <filesystem>
#include <string>
#include <string_view>

namespace erythro::io_detail {

// The whole content of a file. Throws InputError(what, path, "an existing, readable file (...)")
// when it cannot be opened or read.
std::string read_text_file(const std::filesystem::path& path, std::string_view what);

}  // namespace erythro::io_detail
