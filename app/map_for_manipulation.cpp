#include "map_for_manipulation.hpp"

#include <spdlog/spdlog.h>

#include <cstdio>
#include <exception>

#include "activemap/pipeline/timing.hpp"
#include "activemap/slam/map/map_json.hpp"
#include "commands.hpp"
#include "scene_exploration.hpp"

namespace activemap::app {

int check_map_options(const std::string& command, const std::filesystem::path& map_file, const std::string& explore) {
  if (map_file.empty() == explore.empty()) {
    std::fprintf(stderr, "activemap %s: give exactly one of --map FILE or --explore object|init\n", command.c_str());
    return kExitBadInput;
  }
  if (!explore.empty() && explore != "object" && explore != "init") {
    std::fprintf(stderr, "activemap %s: --explore must be object or init (got '%s')\n", command.c_str(),
                 explore.c_str());
    return kExitBadInput;
  }
  return 0;
}

int map_for_manipulation(const std::string& command, const hw::sim::Scene& scene,
                         const std::filesystem::path& map_file, const std::string& explore, uint64_t seed,
                         const std::filesystem::path& out, MapForManipulation* result) {
  if (!map_file.empty()) {
    try {
      result->map = slam::read_object_map(map_file);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "activemap %s: %s\n", command.c_str(), e.what());
      return kExitBadInput;
    }
    result->source = map_file.string();
    return 0;
  }
  ExploreOptions eo;
  eo.exploration.strategy = explore;
  eo.exploration.seed = seed;
  spdlog::info("exploring {} ({}) for the map", scene.file.filename().string(), explore);
  const auto te = pipeline::Clock::now();
  auto explored = explore_scene(scene, eo);
  if (!explored) {
    std::fprintf(stderr, "activemap %s: %s\n", command.c_str(), explored.why().c_str());
    return kExitFailure;
  }
  result->explore_s = pipeline::seconds_since(te);
  result->map = std::move(explored->result.map);
  result->source = "explore --strategy " + explore;
  std::filesystem::create_directories(out);
  slam::write_object_map(out / "map.json", result->map);
  return 0;
}

}  // namespace activemap::app
