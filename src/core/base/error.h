// Errors as values. Bad input (files, manifests, arguments) is reported through Error, never an assert:
// it names the file, the line and column (1-based; 0 = unknown) and what was expected.
#pragma once

#include <string>
#include <utility>
#include <variant>

namespace mm {

struct Error {
  std::string file;     // path of the input, or "" when not a file
  int line = 0;         // 1-based, 0 when not applicable
  int column = 0;       // 1-based, 0 when not applicable
  std::string message;  // what went wrong and what was expected

  // "file:line:column: message" (parts that are unknown are left out).
  std::string what() const;
};

Error makeError(std::string file, int line, int column, std::string message);
inline Error makeError(std::string message) { return makeError("", 0, 0, std::move(message)); }

// A value or an Error. Small by design; C++20 has no std::expected.
template <class T>
class Result {
 public:
  Result(T value) : v_(std::move(value)) {}      // NOLINT(google-explicit-constructor)
  Result(Error error) : v_(std::move(error)) {}  // NOLINT(google-explicit-constructor)

  bool ok() const { return v_.index() == 0; }
  explicit operator bool() const { return ok(); }

  T& value() & { return std::get<0>(v_); }
  const T& value() const& { return std::get<0>(v_); }
  T&& value() && { return std::get<0>(std::move(v_)); }
  T* operator->() { return &std::get<0>(v_); }
  const T* operator->() const { return &std::get<0>(v_); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }

  const Error& error() const { return std::get<1>(v_); }

 private:
  std::variant<T, Error> v_;
};

// Result<void>: success or an Error.
struct Ok {};
using Status = Result<Ok>;
inline Status okStatus() { return Ok{}; }

}  // namespace mm
