#pragma once
// What the pick and place sessions tell about the objects they handle, as it happens (issue
// 16's living map): whoever keeps the map (the mission session, an AR view) moves the map
// object with the hand from the grasp on, to its placed pose at the release, and out of the
// map when it is put away. Events carry the robot's belief (the map and the planned joints),
// never the truth.
#include <functional>

#include "activemap/slam/geometry/pose.hpp"
#include "activemap/slam/map/object_map.hpp"

namespace activemap::pipeline {

struct ManipulationEvent {
  enum class Kind {
    grasp_started,  // the arm starts a grasp of `object` (as the map has it)
    grasp_held,     // the gripper reports it held after the lift
    grasp_failed,   // the grasp did not hold (or was not executed): the object stays in the map
    placed,         // let go at its goal: `object` is at its placed pose
    put_away,       // the pick put it away: it leaves the map
  };
  Kind kind = Kind::grasp_started;
  int map_id = -1;
  slam::MapObject object;
  // grasp_started: the end effector at the planned grasp (FK of its joints), world frame.
  // From the lift on, the object is believed to move rigidly with the hand:
  // T_world_object(t) = T_world_ee(t) * T_world_ee_grasp^-1 * object.T_world_object().
  slam::Isometry3 T_world_ee_grasp = slam::Isometry3::Identity();
  // placed: the map object it was put into (a cup), -1: on the desk.
  int container_id = -1;
};

using ManipulationObserver = std::function<void(const ManipulationEvent&)>;

const char* manipulation_event_name(ManipulationEvent::Kind kind);

}  // namespace activemap::pipeline
