#pragma once
// A necessary condition for IK to reach a pose, cheap enough to test before IK: the last
// moving joint's axis point o_L is fixed in the end-effector frame (the joint turns about
// it), so a target pose fixes where o_L must be; o_L can be at most the sum of the
// (constant) distances between consecutive joint axis points away from the first joint's
// axis point. A pose failing it cannot be reached by any joints (IK would spend all its
// restarts on it); one passing it may or may not be. Tighter still: the joint before the
// last has its axis point o_(L-1) on a circle about the last joint's axis (fixed in the
// end-effector frame too), so the circle's nearest point to the shoulder must be within the
// links up to o_(L-1). All joints must be revolute (else the test is off, never rejects).
#include <Eigen/Core>

#include "activemap/hw/arm/arm_model.hpp"

namespace activemap::hw::arm {

class WristReach {
 public:
  explicit WristReach(const ArmModel& model);

  // True when no joint vector puts the camera at T_world_camera (within `margin_m` of slack
  // on the bound, which covers every IK and reach tolerance).
  bool certainly_unreachable(const slam::Isometry3& T_world_camera, double margin_m = 0.01) const;

  bool enabled() const { return enabled_; }
  double bound_m() const { return bound_m_; }

 private:
  const ArmModel& model_;
  bool enabled_ = false;
  Eigen::Vector3d shoulder_base_{0, 0, 0};  // first moving joint's axis point (base frame)
  Eigen::Vector3d wrist_ee_{0, 0, 0};       // last moving joint's axis point (end-effector frame)
  double bound_m_ = 0.0;                    // max |wrist - shoulder| over all joints
  // o_(L-1)'s circle in the end-effector frame: centre, unit normal (the last axis), radius;
  // and max |o_(L-1) - shoulder| over all joints.
  bool circle_ = false;
  Eigen::Vector3d circle_centre_ee_{0, 0, 0}, circle_axis_ee_{0, 0, 1};
  double circle_radius_m_ = 0.0, circle_bound_m_ = 0.0;
};

}  // namespace activemap::hw::arm
