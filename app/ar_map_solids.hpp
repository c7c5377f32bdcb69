#pragma once
// The object map's solids for the AR compositor (its valid cuboids and cylinders), shared by
// `ar` and `session`.
#include <vector>

#include "activemap/render/ar_compositor.hpp"
#include "activemap/slam/map/object_map.hpp"

namespace activemap::app {

inline std::vector<render::ArSolid> ar_solids_of_map(const slam::ObjectMap& map) {
  std::vector<render::ArSolid> out;
  for (const slam::MapObject& o : map.objects) {
    if (!slam::valid_object(o) || o.shape == slam::ObjectShape::unknown) continue;
    render::ArSolid s;
    s.kind = o.shape == slam::ObjectShape::cylinder ? render::ArSolid::Kind::cylinder : render::ArSolid::Kind::cuboid;
    s.T_world_solid = o.T_world_object();
    s.half_extents = o.half_extents;
    out.push_back(s);
  }
  return out;
}

}  // namespace activemap::app
