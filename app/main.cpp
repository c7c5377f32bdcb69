// activemap: object SLAM-based active mapping on a desk (see README.md).
#include <exception>
#include <cstdio>

namespace activemap::app {
int run_cli(int argc, char** argv);
}

int main(int argc, char** argv) {
  try {
    return activemap::app::run_cli(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "activemap: error: %s\n", e.what());
    return 1;
  }
}
