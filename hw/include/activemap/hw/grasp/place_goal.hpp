#pragma once
// Where a task goal's object is let go, from the map alone: on the desk, upright with its
// bottom desk_release_m above the map's table plane at the slot; into a cup, above the map
// cup's axis with its bottom cup_release_m above the cup's rim (map top), leaning by up to
// the cup tilts (the MICO reaches few straight-down hand poses far out). Also where the
// object comes to rest once let go (on the desk; on the cup's bottom), for the map.
#include <vector>

#include "activemap/hw/grasp/place_planner.hpp"
#include "activemap/hw/grasp/place_tasks.hpp"
#include "activemap/slam/map/object_map.hpp"

namespace activemap::hw::grasp {

struct PlaceReleaseOptions {
  double desk_release_m = 0.005;  // a desk place: the object's bottom this far above the desk, m
  double cup_release_m = 0.02;    // into a cup: the object's bottom this far above the rim, m
  double cup_bottom_m = 0.008;    // a cup's bottom is this thick (where a dropped object rests), m
  std::vector<double> cup_tilts_deg{0.0, 20.0, -20.0, 35.0, -35.0};
};

struct TaskPlaceTarget {
  PlaceGoal release;                         // for the place planner
  Eigen::Vector3d rest_centre{0, 0, 0};      // the object's centre once it rests (world), m
};

// For goal.map_id of `map` (and goal.cup_map_id into a cup). Throws std::out_of_range when
// either id is not in the map.
TaskPlaceTarget place_target(const slam::ObjectMap& map, const TaskGoal& goal, const PlaceReleaseOptions& options = {});

}  // namespace activemap::hw::grasp
