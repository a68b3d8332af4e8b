// Expected values: a value or the reason there is none, for accessors that may fail.
#pragma once

#include <optional>
#include <string>
#include <utility>

namespace selfsim {

/// The error half of an Expected: a message saying what went wrong.
struct Unexpected {
  std::string message;
};

/// A value or the reason there is none (BehaviorTree.CPP's getInput style, never a bare bool).
template <class T>
class Expected {
 public:
  Expected(T value) : value_(std::move(value)) {}                   // NOLINT: implicit on purpose
  Expected(Unexpected error) : error_(std::move(error.message)) {}  // NOLINT
  bool ok() const { return value_.has_value(); }
  /// The value; only when ok().
  const T& value() const { return *value_; }
  /// Why there is no value; empty when ok().
  const std::string& error() const { return error_; }

 private:
  std::optional<T> value_;
  std::string error_;
};

}  // namespace selfsim
