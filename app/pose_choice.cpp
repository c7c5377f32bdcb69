#include "pose_choice.hpp"

#include <cstdio>

namespace activemap::app {

std::optional<std::string> choose_poses(const std::string& command, const std::string& given,
                                        const std::string& fallback, bool source_has_arm) {
  std::string p = given.empty() ? fallback : given;
  if (p == "truth") p = "groundtruth";
  if (p != "tracked" && p != "groundtruth" && p != "arm") {
    std::fprintf(stderr, "activemap %s: --poses must be tracked, groundtruth or arm (got '%s')\n", command.c_str(),
                 given.c_str());
    return std::nullopt;
  }
  if (p == "arm" && !source_has_arm) {
    std::fprintf(stderr,
                 "activemap %s: --poses arm: a TUM folder or a bag has no arm, so its frames carry no FK poses; use "
                 "--poses tracked or groundtruth\n",
                 command.c_str());
    return std::nullopt;
  }
  return p;
}

}  // namespace activemap::app
