#pragma once
// Evaluation of a placement task in the simulator (truth, never seen by the place session):
// after the session, the grasp world of a SimManipulator says per goal whether it holds:
//   into a cup - the true object's centre, in the true cup's frame, within the cup's inner
//                radius (true radius less the wall) and between its bottom and its rim;
//   a slot     - the true object's centre within goal_tolerance_m (x-y) of the slot, and it
//                stands within max_tilt_deg of upright;
// for the sort tasks also whether the true objects' left-to-right order (decreasing world y,
// the arm looking along +x) is the planned one; and which true objects of the task's class
// no goal moved (the map missed them, or gave them another class).
#include <string>
#include <vector>

#include "activemap/hw/grasp/place_tasks.hpp"
#include "activemap/hw/grasp/sim_manipulator.hpp"

namespace activemap::hw::grasp {

struct PlaceCheckOptions {
  double goal_tolerance_m = 0.02;  // a slot: the object's centre within this of the goal (x-y), m
  double max_tilt_deg = 15.0;      // ... and standing within this of upright
  double cup_wall_m = 0.006;       // the hollow cup's wall (physics/src/hollow_cup_shape), m
};

// A goal as the session left it: whether its object was let go at the goal.
struct ExecutedPlaceGoal {
  TaskGoal goal;
  bool placed = false;
};

struct PlaceGoalCheck {
  int true_index = -1;             // the goal object's true object (scene index), -1: none
  std::string true_name;
  int cup_true_index = -1;         // into a cup: the cup's true object
  std::string cup_true_name;
  bool success = false;            // the goal holds in the world
  std::string why;                 // when placed and !success (not placed: the session's reason stands)
  Eigen::Vector3d final_centre{0, 0, 0};  // the true object's centre now (world), m
  double error_m = -1.0;           // a slot: x-y distance from the goal; a cup: from its axis, m
};

struct PlaceTaskCheck {
  std::vector<PlaceGoalCheck> goals;  // one per goal, in the goals' order
  bool order_ok = false;              // sort tasks: the final y order is the planned one (always true for cups)
  bool success = false;               // there are goals, every one holds, and the order is right
  std::vector<std::string> true_left_out;  // true objects of the task's class no goal moved (scene order)
};

PlaceTaskCheck check_place_task(const SimManipulator& sim, PlaceTask task, const std::vector<ExecutedPlaceGoal>& goals,
                                const PlaceCheckOptions& options = {});

}  // namespace activemap::hw::grasp
