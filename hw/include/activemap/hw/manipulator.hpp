#pragma once
// hw::Manipulator: what the pick and place sessions (pipeline/pick_session.hpp,
// place_session.hpp) ask of the arm and its gripper, and what they hear back. The sessions
// plan from the object map (grasp and place planners); this interface carries the plans out.
// The simulator implements it in a Bullet world of the scene's true objects
// (hw/grasp/sim_manipulator.hpp); a real robot implements it with its arm driver (joint
// trajectories to the controller, the hand pose from FK of the joints it reaches) and its
// gripper (opening, force-limited closing, "object held" from the finger positions). Nothing
// here is ground truth: a report is what the arm and the gripper can tell.
// Units: metres, radians, seconds; poses are of the end effector (z approach axis, fingers
// close along x, origin at the fingertip plane) in the world = arm base frame.
#include <string>
#include <vector>

#include "activemap/hw/arm/arm_model.hpp"
#include "activemap/hw/arm/joint_path.hpp"
#include "activemap/slam/map/object_map.hpp"
#include "activemap/slam/status.hpp"

namespace activemap::hw {

// A planned grasp, as the arm executes it (the grasp planner's chosen candidate).
struct PlannedGrasp {
  // The collision-checked joint path from the joints the grasp was planned from (home) to
  // the pre-grasp: a real arm goes there along it; the simulator puts the hand at the
  // pre-grasp.
  arm::JointPath approach;
  arm::JointVector q_pregrasp, q_grasp, q_lift;  // the planner's IK answers, rad
  double open_gap_m = 0.0;     // the fingers' pre-shaped opening (0: fully open), m
  double pad_front_z_m = 0.0;  // end-effector z of the pre-shaped fingertips, m
};

// How a grasp moves: the hand put at the pre-grasp with the fingers open to the grasp's
// opening, down to the grasp at approach_speed_mps, the fingers close for close_s (force
// limited), up to the lift pose, still for hold_s; then the check.
struct GraspMotion {
  double approach_speed_mps = 0.05;
  double close_s = 1.5;
  double hold_s = 2.0;
  double min_lift_m = 0.08;  // held: the object's lowest point at least this far above the desk
};

// What the gripper tells after a grasp's hold.
struct GraspReport {
  bool held = false;             // the object is between the fingers and lifted min_lift_m
  double lift_m = 0.0;           // the object's lowest point above the desk, m
  bool between_fingers = false;  // the object touches both fingers, between them
  std::string why;               // when !held, for a person
};

// What the arm reads back at a moment: its joint encoders, the hand pose they give and
// the gripper's finger positions.
struct ArmReading {
  arm::JointVector q;                                        // joint readings, rad
  slam::Isometry3 T_world_ee = slam::Isometry3::Identity();  // FK of q
  double finger_gap_m = 0.0;                                 // between the pads
  double pad_front_z_m = 0.0;                                // the pads' far end, ee z
};

class Manipulator {
 public:
  virtual ~Manipulator() = default;

  // The arm's readings now (also during a motion, e.g. from a frame callback).
  virtual ArmReading reading() const = 0;

  // Grasps map object `target` (what the robot believes stands there) by `grasp` (see
  // GraspMotion). A report either way, held or not; after a grasp that does not hold, the
  // fingers still close where they closed. An error when the arm did not execute the grasp
  // (it stays where it was): e.g. a driver refusing the trajectory, or in simulation no true
  // object under the map object.
  virtual Result<GraspReport> grasp(const slam::MapObject& target, const PlannedGrasp& grasp,
                                    const GraspMotion& motion) = 0;
  // The hand (and what it holds) through end-effector poses in turn, straight lines between
  // them (the orientation slerped), at speed_mps: the place planner's carry.
  virtual Status move_hand(const std::vector<slam::Isometry3>& T_world_ee, double speed_mps) = 0;
  // The hand in a straight line to FK of planned joints q (rad) at speed_mps: a put-down or
  // a retreat.
  virtual Status move_to(const arm::JointVector& q, double speed_mps) = 0;
  // The hand straight up by height_m from where it is, at speed_mps.
  virtual Status raise_hand(double height_m, double speed_mps) = 0;
  // The fingers open (to the grasp's opening) for duration_s: the held object is let go.
  virtual Status open_gripper(double duration_s) = 0;
  // The held object is put away, off the desk (a pick's end); the gripper is empty after.
  virtual Status put_away() = 0;
  // Nothing moves for duration_s (what was let go settles).
  virtual Status wait(double duration_s) = 0;
  // The arm's clock, s.
  virtual double time_s() const = 0;
};

}  // namespace activemap::hw
