// Result<T>: the value of an operation that can fail for an expected reason (file I/O, bad assets,
// out-of-date swapchain). Failures carry a message meant for the user; they are never aborts.
#pragma once

#include <string>
#include <utility>
#include <variant>

#include <fmt/format.h>

namespace salamander {

struct Error {
  std::string message;
};

template <typename... Args>
[[nodiscard]] Error makeError(fmt::format_string<Args...> format, Args&&... args) {
  return Error{fmt::format(format, std::forward<Args>(args)...)};
}

template <typename T>
class [[nodiscard]] Result {
 public:
  Result(T value) : storage_(std::move(value)) {}
  Result(Error error) : storage_(std::move(error)) {}

  [[nodiscard]] bool ok() const { return std::holds_alternative<T>(storage_); }
  explicit operator bool() const { return ok(); }

  T& value() & { return std::get<T>(storage_); }
  const T& value() const& { return std::get<T>(storage_); }
  T&& value() && { return std::get<T>(std::move(storage_)); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() & { return value(); }

  const Error& error() const { return std::get<Error>(storage_); }

 private:
  std::variant<T, Error> storage_;
};

// Result<void>: success or an Error.
struct Ok {};
using Status = Result<Ok>;
inline Status success() { return Ok{}; }

}  // namespace salamander

// Propagates a failed Result/Status from the enclosing function (which must return a Result of any T).
#define SALAMANDER_TRY(expression)                                        \
  do {                                                                    \
    auto salamander_try_result_ = (expression);                           \
    if (!salamander_try_result_.ok()) return salamander_try_result_.error(); \
  } while (false)
