#include "activemap/hw/grasp/map_scene_match.hpp"

#include <algorithm>

namespace activemap::hw::grasp {

std::vector<int> match_map_to_scene(const slam::ObjectMap& map, const sim::Scene& scene, double gate_m) {
  struct Pair {
    double d;
    size_t m, t;
  };
  std::vector<Pair> pairs;
  for (size_t m = 0; m < map.objects.size(); ++m)
    for (size_t t = 0; t < scene.objects.size(); ++t) {
      const double d = (map.objects[m].centre.head<2>() - scene.objects[t].position).norm();
      if (d <= gate_m) pairs.push_back({d, m, t});
    }
  std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.d < b.d; });
  std::vector<int> match(map.objects.size(), -1);
  std::vector<bool> taken(scene.objects.size(), false);
  for (const auto& p : pairs) {
    if (match[p.m] >= 0 || taken[p.t]) continue;
    match[p.m] = static_cast<int>(p.t);
    taken[p.t] = true;
  }
  return match;
}

}  // namespace activemap::hw::grasp
