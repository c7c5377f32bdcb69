#pragma once
// The place session (issue 8, as a library by issue 14): a placement task carried out with
// an arm behind hw::Manipulator, one goal per step. Everything is decided from the object
// map: the goals (hw/grasp/place_tasks: which objects, which cup, the slots of a line),
// where each object is let go (hw/grasp/place_goal), and for each goal the best-scored
// grasp (arm at home, the current map) for which the place planner also finds a place.
// The manipulator grasps; when the grasp holds, it carries the object, puts it down, opens
// and retreats, and the map moves the object to its goal; when it does not hold, the
// gripper opens and the hand rises. After the last goal the manipulator waits settle_s.
// Whether each goal really holds (a block inside its cup, an object on its slot, the line's
// order) is for whoever knows the truth (the simulator: hw/grasp/sim_place_check.hpp).
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "activemap/hw/arm/arm_model.hpp"
#include "activemap/hw/grasp/grasp_planner.hpp"
#include "activemap/hw/grasp/place_goal.hpp"
#include "activemap/hw/grasp/place_planner.hpp"
#include "activemap/hw/grasp/place_tasks.hpp"
#include "activemap/hw/manipulator.hpp"
#include "activemap/pipeline/manipulation_events.hpp"
#include "activemap/slam/map/object_map.hpp"
#include "activemap/slam/status.hpp"

namespace activemap::pipeline {

struct PlaceSessionOptions {
  hw::grasp::GraspPlannerOptions planner;
  hw::grasp::PlacePlannerOptions place;
  // The desk's extent (the slots stay on it): set it to the robot's desk.
  hw::grasp::TaskLayoutOptions layout;
  hw::grasp::PlaceReleaseOptions release;  // heights above the desk / rim, the cup tilts
  // A grasp to carry: 0.3 s still at the lift, then held when the object is 5 cm (half the
  // planner's lift) above the desk.
  hw::GraspMotion motion{0.05, 1.5, 0.3, 0.05};
  double carry_speed_mps = 0.08;
  double release_open_s = 1.0;        // at the place pose the fingers open this long, s
  double failed_open_s = 0.8;         // after a grasp that does not hold: the fingers open this long, s
  double failed_raise_m = 0.10;       // ... and the hand rises this far, m
  double failed_raise_speed_mps = 0.10;
  double settle_s = 1.0;              // after the last goal, s
  bool validate(std::string* why) const;
};

struct PlaceGoalResult {
  hw::grasp::TaskGoal goal;
  bool grasped = false;               // the grasp held after the lift
  bool placed = false;                // put down and let go at the goal
  std::string grasp_kind;             // of the chosen grasp ("" when none)
  std::string why;                    // when !placed: the planner's or the manipulator's reason
};

struct PlaceRun {
  hw::grasp::PlaceTask task = hw::grasp::PlaceTask::kBlocksIntoCup;
  std::vector<PlaceGoalResult> goals;
  slam::ObjectMap map_after;          // every placed object at its goal
  double duration_s = 0.0;            // on the manipulator's clock, from create() to the end of the settle
};

// A line per step of each goal, for a person.
using PlaceProgress = std::function<void(const std::string& line)>;

class PlaceSession {
 public:
  // Plans the task's goals from `map`. Bad input: invalid options, or an arm model without
  // the gripper's links; failure: the map lacks the classes the task needs, or no line fits
  // (e.g. "blocks-into-cup needs at least one object of class cup in the map").
  // `model` and `manipulator` must outlive the session.
  static Result<PlaceSession> create(const hw::arm::ArmModel& model, const slam::ObjectMap& map,
                                     hw::grasp::PlaceTask task, hw::Manipulator& manipulator,
                                     PlaceSessionOptions options = {}, PlaceProgress progress = {});
  PlaceSession(PlaceSession&&) noexcept;
  PlaceSession& operator=(PlaceSession&&) noexcept;
  ~PlaceSession();

  const std::vector<hw::grasp::TaskGoal>& goals() const;  // in the order they are carried out
  bool done() const;
  // The next goal (after the last, the settle). An error when the manipulator failed
  // outside a grasp (the session cannot go on); a grasp it did not execute is a goal with
  // its reason. A logic_error when done().
  Result<PlaceGoalResult> step();
  // Steps until done.
  Result<PlaceRun> run();
  const slam::ObjectMap& map() const;  // the current map
  // Told of every grasp, release and failure as it happens (manipulation_events.hpp).
  void set_observer(ManipulationObserver observer);

 private:
  struct State;
  explicit PlaceSession(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
};

}  // namespace activemap::pipeline
