#pragma once

#include <string>
#include <utility>
#include <variant>

namespace sceam {

// Why an input was refused: `field` names the offending part ("outer[3]", "resolution"),
// `message` says what is wrong with it, in words a user can act on.
struct InputError {
  std::string field;
  std::string message;

  std::string ToString() const { return field.empty() ? message : field + ": " + message; }
};

// A value or the reason there is none. Expected failures of parsing and validation are
// values of this type; broken invariants are bugs and abort instead.
template <typename T>
class Result {
 public:
  Result(T value) : state_(std::move(value)) {}           // NOLINT(google-explicit-constructor)
  Result(InputError error) : state_(std::move(error)) {}  // NOLINT(google-explicit-constructor)

  bool ok() const { return std::holds_alternative<T>(state_); }
  explicit operator bool() const { return ok(); }

  const T& value() const& { return std::get<T>(state_); }
  T& value() & { return std::get<T>(state_); }
  T&& value() && { return std::get<T>(std::move(state_)); }
  const T& operator*() const& { return value(); }
  T& operator*() & { return value(); }
  const T* operator->() const { return &value(); }
  T* operator->() { return &value(); }

  const InputError& error() const { return std::get<InputError>(state_); }

 private:
  std::variant<T, InputError> state_;
};

}  // namespace sceam
