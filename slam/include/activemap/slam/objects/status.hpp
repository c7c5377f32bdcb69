#pragma once
// Outcome of an object-module computation. Bad input (empty, NaN) never throws or
// crashes: it returns one of these.
namespace activemap::slam::objects {

enum class Status {
  ok,
  too_few_points,    // fewer samples than the method needs
  non_finite_input,  // NaN or inf in the input
  degenerate,        // e.g. zero variance, collinear points, zero-area box
  skipped,           // deliberately not run (e.g. isolation forest with N < 30)
};

inline const char* to_string(Status s) {
  switch (s) {
    case Status::ok:
      return "ok";
    case Status::too_few_points:
      return "too few points";
    case Status::non_finite_input:
      return "non-finite input";
    case Status::degenerate:
      return "degenerate input";
    case Status::skipped:
      return "skipped";
  }
  return "?";
}

}  // namespace activemap::slam::objects
