#pragma once
// A placement task run on the simulated desk (issue 8): the goals come from the map
// (place_tasks), each goal's object is grasped (grasp planner on the current map, the arm at
// home), carried and put down (place planner) in the physics grasp world built from the
// scene's true objects, with every cup a hollow cup (physics::GraspObject::hollow). Planned
// joints are perturbed by the arm's joint noise (seeded) as in pick_session. After each goal
// the map moves its object to the goal. At the end the physics world says, per goal,
// whether it holds: a block inside its cup (its centre within the cup's inner radius and
// below the rim), an object in a line within goal_tolerance_m of its slot and upright.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "activemap/hw/grasp/pick_session.hpp"
#include "activemap/hw/grasp/place_planner.hpp"
#include "activemap/hw/grasp/place_tasks.hpp"

namespace activemap::hw::grasp {

struct PlaceSessionOptions {
  PickOptions pick;                  // planner, grasp trial speeds, force, friction, noise, gate, seed
  PlacePlannerOptions place;
  TaskLayoutOptions layout;          // desk extent: set from the scene by run_place_task
  double desk_release_m = 0.005;     // a desk place: the object's bottom this far above the desk
  double cup_release_m = 0.02;       // into a cup: the block's bottom this far above the rim
  double carry_speed_mps = 0.08;
  double goal_tolerance_m = 0.02;    // a slot: the object's centre within this of the goal (x-y)
  double max_tilt_deg = 15.0;        // ... and standing within this of upright
  double cup_wall_m = 0.006;         // the hollow cup's wall (physics/src/hollow_cup_shape)
  double cup_bottom_m = 0.008;
  double settle_s = 1.0;             // the world runs this long before the final check
  double frame_dt_s = 1.0 / 15.0;    // a frame every this many sim seconds (sink only)
  std::function<void(const std::string&)> progress;  // a line per step of each goal, for a person (optional)
};

struct GoalResult {
  TaskGoal goal;
  int true_index = -1;               // the goal object's true object (scene index), -1: none
  std::string true_name;
  int cup_true_index = -1;           // into a cup: the cup's true object
  bool grasped = false, placed = false;
  bool success = false;              // the goal holds in the physics world at the end
  std::string why;                   // when !success
  Eigen::Vector3d final_centre{0, 0, 0};  // the true object's centre at the end (world), m
  double error_m = -1.0;             // a slot: x-y distance of the centre from the goal, m
  std::string grasp_kind;
};

struct PlaceRun {
  PlaceTask task = PlaceTask::kBlocksIntoCup;
  bool success = false;              // every goal holds (and there is at least one)
  std::string why;                   // a task-level failure (the map lacks classes, no line fits)
  std::vector<GoalResult> goals;
  bool order_ok = false;             // sort tasks: the true objects' final y order is the planned one
  // True objects of the task's class (block / cup / bottle) that no goal moves: the map
  // missed them or gave them another class. Reported, not counted in success (the goals
  // are the map's).
  std::vector<std::string> true_left_out;
  slam::ObjectMap map_after;
  double sim_s = 0.0;                // simulated seconds
};

// Called every frame_dt_s of simulated time with the world and the pads' far end (ee z, m).
using PlaceFrameSink = std::function<void(const physics::GraspWorld& world, double pad_front_z_m)>;

// Throws arm::ArmError on a bad arm model, std::invalid_argument on bad physics input.
PlaceRun run_place_task(const sim::Scene& scene, const arm::ArmModel& model, const slam::ObjectMap& map, PlaceTask task,
                        PlaceSessionOptions options = {}, const PlaceFrameSink& sink = {});

}  // namespace activemap::hw::grasp
