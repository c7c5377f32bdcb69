// Placeholder until hw/arm lands; replaced by the arm implementation.
#include <cstdio>

#include "commands.hpp"

namespace activemap::app {
int run_arm(const ArmOptions&) {
  std::fprintf(stderr, "activemap arm: not built yet\n");
  return kExitFailure;
}
}  // namespace activemap::app
