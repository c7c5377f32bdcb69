#include "activemap/slam/geometry/pose.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace activemap::slam {

Eigen::Matrix3d rotation_from_rpy(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Vector3d rpy_from_rotation(const Eigen::Matrix3d& R) {
  // R = Rz(y) Ry(p) Rx(r): R(2,0) = -sin p, R(2,1) = cos p sin r, R(2,2) = cos p cos r,
  // R(1,0) = sin y cos p, R(0,0) = cos y cos p.
  const double sp = std::clamp(-R(2, 0), -1.0, 1.0);
  const double pitch = std::asin(sp);
  double roll, yaw;
  if (std::abs(sp) < 1.0 - 1e-9) {
    roll = std::atan2(R(2, 1), R(2, 2));
    yaw = std::atan2(R(1, 0), R(0, 0));
  } else {  // gimbal lock: put everything into yaw
    roll = 0.0;
    yaw = std::atan2(-R(0, 1), R(1, 1));
  }
  return {roll, pitch, yaw};
}

Isometry3 pose_from_xyz_rpy(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy) {
  Isometry3 T = Isometry3::Identity();
  T.linear() = rotation_from_rpy(rpy.x(), rpy.y(), rpy.z());
  T.translation() = xyz;
  return T;
}

bool camera_look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, Isometry3* T_w_c) {
  Eigen::Vector3d z = target - eye;
  if (z.norm() < 1e-12) return false;
  z.normalize();
  Eigen::Vector3d down = -Eigen::Vector3d::UnitZ();
  Eigen::Vector3d y = down - down.dot(z) * z;  // world down projected onto the image plane
  if (y.norm() < 1e-6) y = -Eigen::Vector3d::UnitX() - (-z.x()) * z;
  y.normalize();
  const Eigen::Vector3d x = y.cross(z);
  T_w_c->setIdentity();
  T_w_c->linear().col(0) = x;
  T_w_c->linear().col(1) = y;
  T_w_c->linear().col(2) = z;
  T_w_c->translation() = eye;
  return true;
}

double wrap_angle(double a) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  a = std::fmod(a + std::numbers::pi, kTwoPi);
  if (a <= 0.0) a += kTwoPi;
  return a - std::numbers::pi;
}

}  // namespace activemap::slam
