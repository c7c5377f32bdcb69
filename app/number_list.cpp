#include "number_list.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace activemap::app {

std::optional<std::vector<double>> parse_number_list(const std::string& text, size_t n,
                                                     std::string* error) {
  std::vector<double> out;
  size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && (text[i] == ' ' || text[i] == ',' || text[i] == '\t')) ++i;
    if (i >= text.size()) break;
    const char* begin = text.c_str() + i;
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(begin, &end);
    if (end == begin || errno == ERANGE || !std::isfinite(v)) {
      *error = "'" + text + "' is not a list of numbers (bad value at '" + std::string(begin) + "')";
      return std::nullopt;
    }
    out.push_back(v);
    i += static_cast<size_t>(end - begin);
    if (i < text.size() && text[i] != ' ' && text[i] != ',' && text[i] != '\t') {
      *error = "'" + text + "' is not a list of numbers (bad character '" + text[i] + "')";
      return std::nullopt;
    }
  }
  if (out.size() != n) {
    *error = "expected " + std::to_string(n) + " numbers, got " + std::to_string(out.size()) +
             " in '" + text + "'";
    return std::nullopt;
  }
  return out;
}

}  // namespace activemap::app
