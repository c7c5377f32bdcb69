#include "scene_input.hpp"

#include <cstdio>

#include "activemap/hw/sim/scene_loader.hpp"
#include "run_info.hpp"

namespace activemap::app {

std::optional<hw::sim::Scene> load_scene_for_command(const std::filesystem::path& file) {
  hw::sim::SceneLoadResult r = hw::sim::load_scene(file);
  if (!r.scene) {
    // One line (docs/reliability.md): the first problem; `scene check` lists them all.
    const std::string command = command_name();
    std::string more;
    if (r.errors.size() > 1)
      more = " (and " + std::to_string(r.errors.size() - 1) + " more: activemap scene check " +
             file.string() + ")";
    std::fprintf(stderr, "activemap %s: %s%s\n", command.c_str(),
                 r.errors.empty() ? (file.string() + ": cannot load the scene").c_str()
                                  : r.errors.front().str().c_str(),
                 more.c_str());
    return std::nullopt;
  }
  return std::move(r.scene);
}

}  // namespace activemap::app
