#pragma once
// Test helpers: the message, or the field, of the InputError a call throws.
#include <string>
#include <utility>

#include "erythro/core/error.hpp"

namespace erythro::test {

// Runs f; returns the what() of the InputError it throws, or a marker (which matches none of the
// expected substrings) when it throws none. Other exceptions propagate and fail the test.
template <class F>
std::string input_error_message(F&& f) {
  try {
    std::forward<F>(f)();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError thrown)";
}

// Runs f; returns the field() of the InputError it throws, or "(no InputError thrown)".
template <class F>
std::string input_error_field(F&& f) {
  try {
    std::forward<F>(f)();
  } catch (const InputError& e) {
    return e.field();
  }
  return "(no InputError thrown)";
}

}  // namespace erythro::test
