#pragma once
// The pick session (issue 8, as a library by issue 14): pick every object of an object map
// with an arm behind hw::Manipulator, one object per step. Planning is the robot's, from the
// map alone: the grasp planner works on the current map with the arm at home; the next
// object is the pending one whose best feasible grasp scores highest (best_first; else map
// order), so the most accessible go first and free the cluttered ones. The manipulator
// executes the chosen grasp and reports whether it holds: held, the object is put away and
// leaves the map, and the pending objects near it (replan_radius_m) and those a collision
// made infeasible are planned again; not held, the gripper opens and the hand rises, and
// the map keeps the object. Each map object is tried once; when no pending object has a
// feasible grasp, the rest fail with their planner's reasons.
// Which true object a map object was, and whether a grasp "really" held, is the
// simulator's to say (hw/grasp/sim_manipulator.hpp), never this session's.
#include <memory>
#include <string>
#include <vector>

#include "activemap/hw/arm/arm_model.hpp"
#include "activemap/hw/grasp/grasp_planner.hpp"
#include "activemap/hw/manipulator.hpp"
#include "activemap/pipeline/manipulation_events.hpp"
#include "activemap/slam/map/object_map.hpp"
#include "activemap/slam/status.hpp"

namespace activemap::pipeline {

struct PickSessionOptions {
  hw::grasp::GraspPlannerOptions planner;
  hw::GraspMotion motion;            // approach speed, closing, the 2 s hold, "held" at 8 cm above the desk
  // Pick order: true - always the pending object with the best-scored feasible grasp next;
  // false - map order.
  bool best_first = true;
  double replan_radius_m = 0.25;     // after a pick, objects this near it are planned again (x-y), m
  double failed_open_s = 1.0;        // after a grasp that does not hold: the fingers open this long, s
  double failed_raise_m = 0.10;      // ... and the hand rises this far, m
  double failed_raise_speed_mps = 0.10;
  // False (with the reason in *why when why is not null) when a value is out of range.
  bool validate(std::string* why) const;
};

struct PickAttempt {
  int map_id = -1;
  std::string map_class;
  bool planned = false;              // a feasible grasp was found
  bool success = false;              // the manipulator held it after the lift
  std::string why;                   // the planner's or the manipulator's reason when !success
  hw::grasp::GraspKind kind = hw::grasp::GraspKind::kTopPinch;
  double score = 0.0;
  double lift_m = 0.0;               // the manipulator's report: the object's lowest point above the desk
};

struct PickRun {
  std::vector<PickAttempt> attempts;  // one per map object, in the order tried
  slam::ObjectMap map_after;          // picked objects removed
};

// The most map objects one pick session takes on (docs/formats.md "Limits"): each pick
// plans against every other object and is simulated, so the work grows with the square of
// the map (100 tiny blocks: about 26 s; 1,000: most of an hour).
inline constexpr size_t kMaxPickObjects = 100;

class PickSession {
 public:
  // `model` and `manipulator` must outlive the session. Bad input: invalid options, a map
  // of more than kMaxPickObjects objects, or an arm model without the gripper's links (the
  // message names it).
  static Result<PickSession> create(const hw::arm::ArmModel& model, const slam::ObjectMap& map,
                                    hw::Manipulator& manipulator, PickSessionOptions options = {});
  PickSession(PickSession&&) noexcept;
  PickSession& operator=(PickSession&&) noexcept;
  ~PickSession();

  bool done() const;
  // The next map object: planned, grasped, the map updated. An error when the manipulator
  // failed outside a grasp (the session cannot go on); a grasp it did not execute is an
  // attempt with its reason. A logic_error when done().
  Result<PickAttempt> step();
  // Steps until done; the attempts so far and the map.
  Result<PickRun> run();

  const std::vector<PickAttempt>& attempts() const;
  const slam::ObjectMap& map() const;  // the current map (picked objects removed)
  // Told of every grasp, put-away and failure as it happens (manipulation_events.hpp).
  void set_observer(ManipulationObserver observer);

 private:
  struct State;
  explicit PickSession(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
};

}  // namespace activemap::pipeline
