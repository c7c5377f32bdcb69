#pragma once
// Parses a whitespace- or comma-separated list of exactly n finite numbers, e.g. the
// "x y z roll pitch yaw" of --camera. Returns nullopt (and sets *error) otherwise.
#include <optional>
#include <string>
#include <vector>

namespace activemap::app {

std::optional<std::vector<double>> parse_number_list(const std::string& text, size_t n,
                                                     std::string* error);

}  // namespace activemap::app
