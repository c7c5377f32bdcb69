#pragma once
// Rigid transforms and the rotation conventions of SPEC.md:
//   T_a_b maps points in frame b into frame a;  R = Rz(yaw) * Ry(pitch) * Rx(roll).
#include <Eigen/Geometry>

namespace activemap::slam {

using Isometry3 = Eigen::Isometry3d;

// R = Rz(yaw) * Ry(pitch) * Rx(roll), angles in radians.
Eigen::Matrix3d rotation_from_rpy(double roll, double pitch, double yaw);
// Inverse of rotation_from_rpy; pitch in [-pi/2, pi/2].
Eigen::Vector3d rpy_from_rotation(const Eigen::Matrix3d& R);

// Pose from position (m) and roll, pitch, yaw (rad).
Isometry3 pose_from_xyz_rpy(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy);

// Camera-to-world pose T_w_c of an OpenCV camera (x right, y down, z forward) at `eye`
// looking at `target`. The image is kept upright: the camera y axis (image down) is the
// world -z projected onto the image plane. Looking straight down, image down points along
// world -x (towards the arm base). Returns false when eye == target.
bool camera_look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, Isometry3* T_w_c);

// Wraps an angle to (-pi, pi].
double wrap_angle(double a);

}  // namespace activemap::slam
