#include "activemap/hw/grasp/place_goal.hpp"

#include <stdexcept>
#include <string>

#include "object_footprint.hpp"

namespace activemap::hw::grasp {
namespace {

const slam::MapObject& object_with_id(const slam::ObjectMap& map, int id) {
  if (const slam::MapObject* o = map.find(id)) return *o;
  throw std::out_of_range("place target: no map object " + std::to_string(id));
}

}  // namespace

TaskPlaceTarget place_target(const slam::ObjectMap& map, const TaskGoal& goal, const PlaceReleaseOptions& options) {
  const slam::MapObject& held = object_with_id(map, goal.map_id);
  const double half_h = upright_solid(held).half_height;
  TaskPlaceTarget t;
  if (goal.into_cup) {
    const slam::MapObject& cup = object_with_id(map, goal.cup_map_id);
    const UprightSolid cup_solid = upright_solid(cup);
    const double rim = cup_solid.top_z;
    t.release.centre_world = Eigen::Vector3d(cup.centre.x(), cup.centre.y(), rim + options.cup_release_m + half_h);
    t.release.tilts_deg = options.cup_tilts_deg;
    t.rest_centre = Eigen::Vector3d(cup.centre.x(), cup.centre.y(),
                                    rim - 2.0 * cup_solid.half_height + options.cup_bottom_m + half_h);
  } else {
    const double desk_z = desk_height_below(map.table, goal.goal_xy.x(), goal.goal_xy.y());
    t.release.centre_world =
        Eigen::Vector3d(goal.goal_xy.x(), goal.goal_xy.y(), desk_z + half_h + options.desk_release_m);
    t.rest_centre = Eigen::Vector3d(goal.goal_xy.x(), goal.goal_xy.y(), desk_z + half_h);
  }
  return t;
}

}  // namespace activemap::hw::grasp
