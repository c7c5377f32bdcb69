#pragma once
// Loads a command's --scene file; on failure prints every problem as
// "error: file:line: message" on stderr and returns nullopt (the command exits 2).
#include <filesystem>
#include <optional>

#include "activemap/hw/sim/scene.hpp"

namespace activemap::app {

std::optional<hw::sim::Scene> load_scene_for_command(const std::filesystem::path& file);

}  // namespace activemap::app
