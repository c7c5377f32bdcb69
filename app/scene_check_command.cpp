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
      if (!o.quiet) {
        std::printf("%s: ok (%zu objects, desk %.2f x %.2f m)\n", file.c_str(), r.scene->objects.size(),
                    r.scene->desk.size.x(), r.scene->desk.size.y());
        const hw::sim::ObserverSpec& ob = r.scene->observer;
        std::printf("  observer (%s): eye [%.3f, %.3f, %.3f] target [%.3f, %.3f, %.3f] m, %dx%d fx %.1f fy %.1f cx %.1f cy %.1f\n",
                    ob.given ? "given" : "default", ob.eye.x(), ob.eye.y(), ob.eye.z(), ob.target.x(), ob.target.y(),
                    ob.target.z(), ob.intrinsics.width, ob.intrinsics.height, ob.intrinsics.fx, ob.intrinsics.fy,
                    ob.intrinsics.cx, ob.intrinsics.cy);
      }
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
