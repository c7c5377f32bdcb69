#pragma once
// Placing a grasped object (issue 8): from the lift pose of its grasp, the hand carries it
// over to above the goal: by straight lines (straight over, or when a map object near the
// way is taller, up to a carry height where the object's bottom clears it by
// carry_clearance_m, over and down), else by a collision-checked joint path (straight lines
// can cross a wrist singularity) on which the held object stays above what it passes over
// and within max_carry_tilt_deg of upright (a turning hand lets a pinched object swing round
// the closing axis); then straight down to the place pose, where the fingers open; then the
// hand retreats straight up. The place pose keeps the grasp: the
// object at the goal, its grasp-to-object transform as at the grasp; its yaw at the goal
// may turn by yaw_offsets_deg (upright cylinders and blocks dropped into a cup look the same
// any way round). Feasible when IK (KDL, as the grasp planner) reaches the place pose and
// every step on the straight lines of the carry, the descent and the retreat, each step
// seeded by the last (a joint jump over max_joint_step_rad is an IK branch change), with the
// arm (links with the grasp's pre-shaped fingers, camera) free of the desk and the other map
// objects. Otherwise the reasons, counted by kind, for a person.
// Not thread-safe (owns an IK solver): one planner per thread.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "activemap/hw/arm/arm_collision.hpp"
#include "activemap/hw/arm/inverse_kinematics.hpp"
#include "activemap/hw/grasp/grasp_planner.hpp"
#include "activemap/slam/map/object_map.hpp"

namespace activemap::hw::grasp {

struct PlacePlannerOptions {
  double above_m = 0.10;            // the descent starts this far above the place pose, m
  double retreat_m = 0.10;          // straight up after the release, m
  double carry_clearance_m = 0.03;  // the held object's bottom above what it passes over, m
  double carry_corridor_m = 0.03;   // objects within this of the held footprint's way count, m
  double max_carry_tilt_deg = 8.0;  // the held object's up axis turns at most this beyond its ends' on the carry
  double straight_step_m = 0.01;    // lines checked this often, m
  double max_joint_step_rad = 0.35;
  std::vector<double> yaw_offsets_deg{0, 30, -30, 60, -60, 90, -90, 120, -120, 150, -150, 180};
  int ik_restarts = 32;
  // Looser than a grasp's 2 mm / 1 deg: the object is let go, and the physics runs FK of
  // the joints found, not the asked pose.
  double ik_position_tolerance_m = 0.003;
  double ik_orientation_tolerance_rad = 0.05;  // 2.9 deg
};

// Where the held object goes: its centre at the release (world, m); it keeps its map
// orientation turned about world z by one of the yaw offsets, and leaned by one of
// tilts_deg about the horizontal axis across the base-to-goal direction (positive: the top
// away from the arm). A drop into a cup may lean; a place on the desk stands upright.
struct PlaceGoal {
  Eigen::Vector3d centre_world{0, 0, 0};
  std::vector<double> tilts_deg{0.0};
};

struct PlacePlan {
  bool ok = false;
  std::string why;                                // when !ok
  double yaw_offset_rad = 0.0;
  double tilt_rad = 0.0;
  double carry_z_m = 0.0;                         // ee height of the carry, m
  // lift, up, the joint path's poses (FK), above the goal at the carry height, above the place pose
  std::vector<slam::Isometry3> T_world_ee_carry;
  slam::Isometry3 T_world_ee_place = slam::Isometry3::Identity();
  slam::Isometry3 T_world_ee_retreat = slam::Isometry3::Identity();
  slam::Isometry3 T_world_object_goal = slam::Isometry3::Identity();  // the held object there
  arm::JointVector q_place, q_retreat;
};

class PlacePlanner {
 public:
  // `model` must outlive the planner.
  explicit PlacePlanner(const arm::ArmModel& model, PlacePlannerOptions options = {},
                        arm::ArmCollisionOptions collision_options = {});
  ~PlacePlanner();

  // map.objects[held] is in the hand by `grasp` (feasible: its q_lift and poses set); the
  // other objects are obstacles. Throws std::out_of_range on a bad index,
  // std::invalid_argument when the grasp has no joints.
  PlacePlan plan(const slam::ObjectMap& map, size_t held, const GraspCandidate& grasp, const PlaceGoal& goal);

  const PlacePlannerOptions& options() const { return options_; }

 private:
  bool line_free(const slam::Isometry3& from, const slam::Isometry3& to, const arm::JointVector& q_from,
                 const arm::ArmCollision& coll, arm::JointVector* q_to, std::string* why);
  arm::ArmCollision& collision_for(double open_gap_m);

  const arm::ArmModel& model_;
  PlacePlannerOptions options_;
  arm::ArmCollisionOptions collision_options_;
  arm::InverseKinematics ik_;
  struct Shaped {
    std::unique_ptr<arm::ArmModel> model;
    std::unique_ptr<arm::ArmCollision> collision;
  };
  std::map<long, Shaped> shaped_;  // by the opening in 0.1 mm
};

}  // namespace activemap::hw::grasp
