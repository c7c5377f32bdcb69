#pragma once
// The one error convention of every room (docs/pipeline.md, "Errors"): an expected failure
// (bad input, a missing file, an unreachable pose, a lost track, an empty frame) is a value,
// `Status` or `Result<T>`, whose message names the input; exceptions are for programmer
// errors only (a broken invariant, a Result's value taken without checking it).
// The kind tells the command line which exit status to give: bad input 2, failure 1.
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

namespace activemap {

enum class ErrorKind {
  kNone,      // ok
  kBadInput,  // the caller's input is wrong: a file, an option, a value (exit status 2)
  kFailure,   // the input was fine but the work failed: no GL, a lost track, no map (exit status 1)
};

class [[nodiscard]] Status {
 public:
  Status() = default;  // ok
  static Status bad_input(std::string why) { return Status(ErrorKind::kBadInput, std::move(why)); }
  static Status failure(std::string why) { return Status(ErrorKind::kFailure, std::move(why)); }

  bool ok() const { return kind_ == ErrorKind::kNone; }
  explicit operator bool() const { return ok(); }
  ErrorKind kind() const { return kind_; }
  const std::string& why() const { return why_; }
  // The same error with "context: " before its message (ok stays ok).
  Status with_context(const std::string& context) const {
    return ok() ? *this : Status(kind_, context + ": " + why_);
  }

 private:
  Status(ErrorKind kind, std::string why) : kind_(kind), why_(std::move(why)) {}
  ErrorKind kind_ = ErrorKind::kNone;
  std::string why_;
};

// A value or the error that kept it from being made.
template <class T>
class [[nodiscard]] Result {
 public:
  Result(T value) : value_(std::move(value)) {}  // NOLINT(google-explicit-constructor)
  Result(Status error) : status_(std::move(error)) {  // NOLINT(google-explicit-constructor)
    if (status_.ok()) throw std::logic_error("Result made from an ok Status without a value");
  }

  bool ok() const { return value_.has_value(); }
  explicit operator bool() const { return ok(); }
  const Status& status() const { return status_; }
  const std::string& why() const { return status_.why(); }

  T& value() & { return checked(); }
  const T& value() const& { return const_cast<Result*>(this)->checked(); }
  T&& value() && { return std::move(checked()); }
  T& operator*() & { return checked(); }
  const T& operator*() const& { return value(); }
  T* operator->() { return &checked(); }
  const T* operator->() const { return &value(); }

 private:
  T& checked() {
    if (!value_) throw std::logic_error("Result::value() of an error: " + status_.why());
    return *value_;
  }
  std::optional<T> value_;
  Status status_;
};

}  // namespace activemap
