// activemap scene check FILE...: validates scene files, prints file:line: message per problem.
#include <cstdio>

#include "activemap/hw/sim/scene_loader.hpp"
#include "commands.hpp"

namespace activemap::app {

int run_scene_check(const SceneCheckOptions& o) {
  int status = kExitOk;
  for (const auto& file : o.files) {
    const hw::sim::SceneLoadResult r = hw::sim::load_scene(file);
    if (r.scene) {
      if (!o.quiet)
        std::printf("%s: ok (%zu objects, desk %.2f x %.2f m)\n", file.c_str(), r.scene->objects.size(),
                    r.scene->desk.size.x(), r.scene->desk.size.y());
      continue;
    }
    status = kExitBadInput;
    for (const auto& e : r.errors) std::fprintf(stderr, "%s: error: %s\n",
                                                (e.line > 0 ? e.file.string() + ":" + std::to_string(e.line)
                                                            : e.file.string()).c_str(),
                                                e.message.c_str());
    std::fprintf(stderr, "%s: %zu error%s\n", file.c_str(), r.errors.size(), r.errors.size() == 1 ? "" : "s");
  }
  return status;
}

}  // namespace activemap::app
