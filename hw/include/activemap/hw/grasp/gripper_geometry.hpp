#pragma once
// The MICO's two-finger gripper as the grasp planner and the grasp contact world see it,
// measured from the URDF: the finger-tip (distal) links' meshes and the hand's mesh at the
// open fingers (finger joints 0), expressed in the end-effector frame (ee z = approach
// axis, fingers close along ee x, ee origin at the fingertip plane).
#include <Eigen/Core>

#include "activemap/hw/arm/arm_model.hpp"

namespace activemap::hw::grasp {

struct GripperGeometry {
  double max_opening_m = 0.0;       // between the two distal pads' inner faces, fully open
  // One finger pad (the distal link's bounding box in the ee frame, open):
  double pad_thickness_m = 0.0;     // along ee x
  double pad_width_m = 0.0;         // along ee y
  double pad_length_m = 0.0;        // along ee z
  double pad_centre_y_m = 0.0;      // ee y of the pads' centre
  double pad_front_z_m = 0.0;       // ee z of the pads' far end (towards the object, ~0)
  // The hand (palm) box below the fingers, in the ee frame:
  Eigen::Vector3d palm_min{0, 0, 0};  // m
  Eigen::Vector3d palm_max{0, 0, 0};  // m; palm_max.z() is the palm face nearest the object
};

// Reads the finger-tip links (names containing "finger_tip") and the hand link (the
// chain's last link with a mesh) of `model`. Throws ArmError when the URDF has no two
// finger tips or their meshes cannot be read.
GripperGeometry gripper_geometry(const arm::ArmModel& model);

}  // namespace activemap::hw::grasp
