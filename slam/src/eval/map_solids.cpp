#include "activemap/slam/eval/map_solids.hpp"

#include <string>

namespace activemap::slam::eval {

std::vector<ObjectSolid> map_solids(const ObjectMap& map) {
  std::vector<ObjectSolid> out;
  for (const auto& o : map.objects) {
    ObjectSolid s;
    s.name = o.class_name + "_" + std::to_string(o.id);
    s.class_name = o.class_name;
    s.shape = o.shape;
    s.centre = o.centre;
    s.R_world_object = o.T_world_object().linear();
    s.half_extents = o.half_extents;
    out.push_back(s);
  }
  return out;
}

}  // namespace activemap::slam::eval
