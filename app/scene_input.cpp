#include "scene_input.hpp"

#include <cstdio>

#include "activemap/hw/sim/scene_loader.hpp"

namespace activemap::app {

std::optional<hw::sim::Scene> load_scene_for_command(const std::filesystem::path& file) {
  hw::sim::SceneLoadResult r = hw::sim::load_scene(file);
  if (!r.scene) {
    for (const auto& e : r.errors) std::fprintf(stderr, "error: %s\n", e.str().c_str());
    return std::nullopt;
  }
  return std::move(r.scene);
}

}  // namespace activemap::app
