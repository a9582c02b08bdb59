#pragma once
// Output locations checked before any computation: a run that would fail to write its results
// is refused at once (exit 2), not after minutes of work.
#include <filesystem>
#include <string_view>

namespace erythro {

// A directory that the outputs will go into (created when they are written). Refuses
// (InputError naming `field`): an empty path; a path longer than PATH_MAX or a name longer than
// NAME_MAX; a path that exists and is not a directory (or a link to one); a directory - or, when
// it does not exist yet, its nearest existing ancestor - that no file can be created in (tested
// by creating and removing a probe file: permissions, read-only file systems, /proc). Creates
// nothing.
void check_output_directory(const std::filesystem::path& dir, std::string_view field);

// A file that an output will be written to (write_file_atomic): refuses an empty path, a path
// naming a directory, a name that is too long; the file's directory is checked as above, unless
// the file exists and is not a regular file (a device, a FIFO, /dev/stdout: written in place).
void check_output_file(const std::filesystem::path& file, std::string_view field);

}  // namespace erythro
