#pragma once
// Joint-space paths: straight lines in joint space (continuous joints the short way),
// timed by the joint velocity limits, checked for collision every 2 cm of end-effector
// travel (and at least every max_check_joint_step_rad of joint motion).
#include <string>
#include <vector>

#include "activemap/hw/arm/arm_collision.hpp"
#include "activemap/hw/arm/arm_model.hpp"

namespace activemap::hw::arm {

struct PathOptions {
  double velocity_scale = 0.5;             // fraction of the URDF joint velocity limits
  double check_step_m = 0.02;              // collision check every this much ee travel, m
  double max_check_joint_step_rad = 0.1;   // ... and at least this often in joint motion
  double fk_step_rad = 0.005;              // resolution at which ee travel is measured
};

struct JointPath {
  std::vector<double> t_s;       // time of every waypoint from the start, s
  std::vector<JointVector> q;    // waypoints (the checked samples), first start, last goal
  double ee_travel_m = 0.0;      // length of the end effector's path, m
  bool empty() const { return q.empty(); }
  double duration_s() const { return t_s.empty() ? 0.0 : t_s.back(); }
};

struct PathResult {
  bool ok = false;
  JointPath path;                // the path (when blocked: up to the colliding sample)
  std::string why;               // when !ok
  double blocked_at_s = -1.0;    // first colliding sample, s from the start
  CollisionReport collision;     // what collided there
};

// from + s (to - from), continuous joints the short way and wrapped; s in [0, 1].
JointVector interpolate(const ArmModel& model, const JointVector& from, const JointVector& to, double s);
// The joints at time t (clamped to the path's span), linear between waypoints.
JointVector sample_path(const ArmModel& model, const JointPath& path, double t_s);

// A collision-checked straight joint-space path. `collision` may be null (no check).
// Fails (with why) on joints outside the limits or a collision on the way.
PathResult plan_joint_path(const ArmModel& model, const ArmCollision* collision, const JointVector& from,
                           const JointVector& to, const PathOptions& options = {});

}  // namespace activemap::hw::arm
