#include "cli_checks.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace activemap::app {

namespace {
// The found value for a message: quoted, long texts cut.
std::string found(const std::string& text) {
  if (text.empty()) return "an empty value";
  std::string t = text.size() > 40 ? text.substr(0, 40) + "..." : text;
  for (char& c : t)
    if (static_cast<unsigned char>(c) < 0x20) c = '?';
  return "'" + t + "'";
}
std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}
bool all_digits(const std::string& s, size_t from) {
  if (from >= s.size()) return false;
  for (size_t i = from; i < s.size(); ++i)
    if (s[i] < '0' || s[i] > '9') return false;
  return true;
}
}  // namespace

std::string check_int(const std::string& text, long long lo, long long hi) {
  const std::string expected =
      "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  const size_t from = !text.empty() && (text[0] == '-' || text[0] == '+') ? 1 : 0;
  if (!all_digits(text, from)) return expected + ", found " + found(text);
  errno = 0;
  const long long v = std::strtoll(text.c_str(), nullptr, 10);
  if (errno == ERANGE || v < lo || v > hi) return expected + ", found " + found(text);
  return "";
}

std::string check_unsigned(const std::string& text) {
  const std::string expected = "expected an unsigned integer in [0, 18446744073709551615]";
  if (!text.empty() && text[0] == '-') return expected + ", found the negative " + found(text);
  if (!all_digits(text, 0)) return expected + ", found " + found(text);
  errno = 0;
  (void)std::strtoull(text.c_str(), nullptr, 10);
  if (errno == ERANGE) return expected + ", found " + found(text) + " (too large)";
  return "";
}

std::string check_real(const std::string& text, double lo, double hi, bool lo_open,
                       const std::string& unit) {
  const std::string expected = "expected a finite number in " + std::string(lo_open ? "(" : "[") +
                               number(lo) + ", " + number(hi) + "]" +
                               (unit.empty() ? "" : " " + unit);
  if (text.empty() || std::isspace(static_cast<unsigned char>(text[0])))
    return expected + ", found " + found(text);
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0' || !std::isfinite(v) || errno == ERANGE)
    return expected + ", found " + found(text);
  if (v < lo || v > hi || (lo_open && v == lo)) return expected + ", found " + found(text);
  return "";
}

std::string path_kind(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0)
    return errno == EACCES ? "a path that cannot be read" : "no such file or folder";
  if (S_ISREG(st.st_mode)) return "a file";
  if (S_ISDIR(st.st_mode)) return "a folder";
  if (S_ISFIFO(st.st_mode)) return "a FIFO";
  if (S_ISSOCK(st.st_mode)) return "a socket";
  if (S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode)) return "a device";
  return "neither a file nor a folder";
}

namespace {
// "expected WHAT, found PATH: KIND" (KIND "no such ..." when missing).
std::string path_problem(const std::string& what, const std::string& path,
                         const std::string& missing) {
  std::string kind = path_kind(path);
  if (kind == "no such file or folder") kind = missing;
  std::string p = path.size() > 200 ? path.substr(0, 200) + "..." : path;
  return "expected " + what + ", found " + (p.empty() ? "an empty path" : p + ": " + kind);
}
}  // namespace

std::string check_regular_file(const std::string& path) {
  return path_kind(path) == "a file" ? "" : path_problem("an existing file", path, "no such file");
}

std::string check_folder(const std::string& path) {
  return path_kind(path) == "a folder" ? ""
                                       : path_problem("an existing folder", path, "no such folder");
}

std::string check_file_or_folder(const std::string& path) {
  const std::string kind = path_kind(path);
  return kind == "a file" || kind == "a folder"
             ? ""
             : path_problem("an existing file or folder", path, "no such folder or file");
}

std::string unknown_command_message(const std::string& given,
                                    const std::vector<std::string>& known) {
  std::string list;
  for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
  return (given.empty() ? std::string("give a command") : "unknown command " + found(given)) +
         " (known: " + list + ")";
}

}  // namespace activemap::app
