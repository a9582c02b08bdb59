#pragma once
#include <stdexcept>
#include <string>

namespace erythro {

// Base of every error erythro raises on purpose. The message is meant for a user.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A bad input value: names the field, the value given, and what is allowed.
class InputError : public Error {
 public:
  InputError(std::string field, std::string value, std::string allowed)
      : Error("invalid " + field + " = " + value + ": " + allowed),
        field_(std::move(field)), value_(std::move(value)), allowed_(std::move(allowed)) {}
  const std::string& field() const { return field_; }
  const std::string& value() const { return value_; }
  const std::string& allowed() const { return allowed_; }

 private:
  std::string field_, value_, allowed_;
};

// A mesh that erythro cannot use (open, non-manifold, inconsistently oriented, ...).
class MeshError : public Error {
 public:
  using Error::Error;
};

}  // namespace erythro
