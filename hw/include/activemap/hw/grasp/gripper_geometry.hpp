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
  // The hand within 1 cm of that face (narrower than the whole hand: the finger mounts
  // stick out only higher up), m.
  Eigen::Vector3d palm_face_min{0, 0, 0};
  Eigen::Vector3d palm_face_max{0, 0, 0};
};

// Reads the finger-tip links (names containing "finger_tip") and the hand link (the
// chain's last link with a mesh) of `model`. Throws ArmError when the URDF has no two
// finger tips or their meshes cannot be read.
GripperGeometry gripper_geometry(const arm::ArmModel& model);

// The arm with its fingers pre-shaped: both proximal finger joints at finger_q (rad, about
// their joint z axis, as in the MICO URDF; the distal joints stay at 0), for collision
// checks of a gripper opened only as far as a grasp needs. Throws ArmError as above.
arm::ArmModel preshaped_model(const arm::ArmModel& model, double finger_q);
// The finger joint (rad, in [0, 1.2]) whose opening is closest to, and not below,
// opening_m (bisection on gripper_geometry of the pre-shaped model); 0 when opening_m is
// at least the full opening.
double finger_joint_for_opening(const arm::ArmModel& model, double opening_m);

}  // namespace activemap::hw::grasp
