#pragma once
// A length for the planners' reasons: metres printed as centimetres, one decimal ("4.2 cm").
#include <ios>
#include <sstream>
#include <string>

namespace activemap::hw::grasp {

inline std::string format_cm(double m) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(1);
  s << 100.0 * m << " cm";
  return s.str();
}

}  // namespace activemap::hw::grasp
