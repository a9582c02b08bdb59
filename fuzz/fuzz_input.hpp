#pragma once
// Shared by the libFuzzer targets (fuzz/fuzz_*.cpp): each feeds the fuzzer's bytes to one of
// erythro's parsers as a user's file and catches what the CLI catches (apps/main.cpp).
//
// Correct behaviour for any input: a result, or an erythro::Error (InputError, MeshError) whose
// message names the field, the value and what is allowed. Anything else is a bug the target
// turns into a crash: another exception escaping the parser (std::out_of_range, a bare
// std::runtime_error, ...: the CLI would print it without naming the field), and of course what
// the sanitizers and libFuzzer report (memory errors, undefined behaviour, leaks, timeouts,
// excessive memory).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <new>
#include <string>
#include <string_view>
#include <typeinfo>

#include <unistd.h>

#include "erythro/core/error.hpp"

namespace erythro::fuzz {

inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// For the parsers that take a path only (read_off, read_vtp, read_csv): the bytes written to a
// file of this process (one per extension, overwritten by each input), so the reader runs exactly
// as `erythro` runs it on a user's file.
inline std::filesystem::path write_input_file(std::string_view bytes, std::string_view extension) {
  static const std::filesystem::path directory = std::filesystem::temp_directory_path();
  const std::filesystem::path path =
      directory / ("erythro-fuzz-" + std::to_string(::getpid()) + std::string(extension));
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) {
    std::fprintf(stderr, "fuzz target: cannot write the input file %s\n", path.c_str());
    std::abort();
  }
  return path;
}

[[noreturn]] inline void escaped(const char* what, const char* type) {
  std::fprintf(stderr, "fuzz target: %s escaped the parser (%s): a bug, not a refusal naming the field\n", type, what);
  std::abort();
}

// What a refused input may throw. Known, reported items another change fixes: pass
// allow_bad_alloc where the issue lists std::bad_alloc for this parser (huge counts).
struct Expected {
  bool allow_bad_alloc = false;
};

template <class Parse>
int run_parser(Parse&& parse, Expected expected = {}) {
  try {
    parse();
  } catch (const erythro::Error&) {
    // Refused with a message for the user: correct.
  } catch (const std::bad_alloc& e) {
    if (!expected.allow_bad_alloc) escaped(e.what(), "std::bad_alloc");
  } catch (const std::exception& e) {
    escaped(e.what(), typeid(e).name());
  }
  return 0;
}

}  // namespace erythro::fuzz
