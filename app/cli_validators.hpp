#pragma once
// CLI11 validators over app/cli_checks.hpp, for cli.cpp alone (the one translation unit
// that includes CLI11): a failed check is CLI11's ValidationError "--option: expected ...,
// found ...", printed by cli.cpp as one line `activemap <command>: ...` (exit 2).
#include <CLI/CLI.hpp>
#include <sstream>
#include <string>

#include "cli_checks.hpp"

namespace activemap::app::checks {

inline CLI::Validator Int(long long lo, long long hi) {
  return CLI::Validator([lo, hi](std::string& s) { return check_int(s, lo, hi); },
                        "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]", "int-range");
}
inline CLI::Validator Seed() {
  return CLI::Validator([](std::string& s) { return check_unsigned(s); }, "[0, 2^64-1]", "seed");
}
// A finite number in [lo, hi].
inline std::string range_text(double lo, double hi, bool lo_open, const std::string& unit) {
  std::ostringstream t;
  t << (lo_open ? "(" : "[") << lo << ", " << hi << "]" << (unit.empty() ? "" : " " + unit);
  return t.str();
}
inline CLI::Validator Real(double lo, double hi, const std::string& unit = "") {
  return CLI::Validator(
      [lo, hi, unit](std::string& s) { return check_real(s, lo, hi, false, unit); },
      range_text(lo, hi, false, unit), "real");
}
// A finite number in (lo, hi].
inline CLI::Validator RealAbove(double lo, double hi, const std::string& unit = "") {
  return CLI::Validator(
      [lo, hi, unit](std::string& s) { return check_real(s, lo, hi, true, unit); },
      range_text(lo, hi, true, unit), "real");
}
inline CLI::Validator File() {
  return CLI::Validator([](std::string& s) { return check_regular_file(s); }, "FILE", "file");
}
inline CLI::Validator Folder() {
  return CLI::Validator([](std::string& s) { return check_folder(s); }, "DIR", "folder");
}
inline CLI::Validator FileOrFolder() {
  return CLI::Validator([](std::string& s) { return check_file_or_folder(s); }, "PATH", "path");
}

}  // namespace activemap::app::checks
