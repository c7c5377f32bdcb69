#pragma once
// The object map a manipulation command (`activemap grasp`, `activemap place`) works
// from: read from `--map FILE`, or built first by `--explore object|init` on the scene
// (then also written to OUT/map.json). Errors are printed as "activemap COMMAND: ...".
#include <cstdint>
#include <filesystem>
#include <string>

#include "activemap/hw/sim/scene.hpp"
#include "activemap/slam/map/object_map.hpp"

namespace activemap::app {

struct MapForManipulation {
  slam::ObjectMap map;
  std::string source;      // the map file, or "explore --strategy S"
  double explore_s = 0.0;  // wall time of the exploration, s (0 for a map file)
};

// Checks that exactly one of map_file / explore is given and that explore is object or
// init: 0, or kExitBadInput with the message printed. Call it before loading anything.
int check_map_options(const std::string& command, const std::filesystem::path& map_file, const std::string& explore);
// Reads map_file, or (map_file empty) explores the scene with `explore`; the options must
// have passed check_map_options. Returns 0, kExitBadInput (unreadable map) or kExitFailure
// (the renderer or the exploration failed).
int map_for_manipulation(const std::string& command, const hw::sim::Scene& scene,
                         const std::filesystem::path& map_file, const std::string& explore, uint64_t seed,
                         const std::filesystem::path& out, MapForManipulation* result);

}  // namespace activemap::app
