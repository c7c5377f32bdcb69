#pragma once
// The parameter block of one object in the joint optimisation (SPEC 2.6), 9 doubles:
//   x[0..2] = t_world_object (m), the cuboid centre in the world;
//   x[3..5] = roll, pitch, yaw (rad), R_world_object = Rz(yaw) Ry(pitch) Rx(roll);
//   x[6..8] = log of the half extents (log m), so the sizes stay positive.
// Templated helpers shared by the cost functors (double and ceres::Jet).
#include <Eigen/Core>
#include <array>
#include <cmath>

#include "activemap/slam/geometry/pinhole_camera.hpp"
#include "activemap/slam/geometry/pose.hpp"
#include "activemap/slam/objects/oriented_box.hpp"

namespace activemap::slam::objects {

inline constexpr int kObjectParameterCount = 9;
using ObjectParameters = std::array<double, kObjectParameterCount>;

// To and from the box (rpy by rpy_from_rotation; pitch in [-pi/2, pi/2]).
ObjectParameters object_parameters_from_box(const OrientedBox& box);
OrientedBox box_from_object_parameters(const ObjectParameters& x);

namespace detail {

// R = Rz(yaw) Ry(pitch) Rx(roll), row-major R[3 r + c].
template <typename T>
void rotation_rpy(const T& roll, const T& pitch, const T& yaw, T R[9]) {
  using std::cos;
  using std::sin;
  const T cr = cos(roll), sr = sin(roll), cp = cos(pitch), sp = sin(pitch), cy = cos(yaw),
          sy = sin(yaw);
  R[0] = cy * cp;
  R[1] = cy * sp * sr - sy * cr;
  R[2] = cy * sp * cr + sy * sr;
  R[3] = sy * cp;
  R[4] = sy * sp * sr + cy * cr;
  R[5] = sy * sp * cr - cy * sr;
  R[6] = -sp;
  R[7] = cp * sr;
  R[8] = cp * cr;
}

// A fixed camera: world point -> camera frame -> pixel.
struct FixedCamera {
  Eigen::Matrix3d R_camera_world = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t_camera_world = Eigen::Vector3d::Zero();
  double fx = 525, fy = 525, cx = 319.5, cy = 239.5;

  FixedCamera() = default;
  FixedCamera(const Isometry3& T_world_camera, const PinholeCamera& cam)
      : R_camera_world(T_world_camera.rotation().transpose()),
        t_camera_world(-(T_world_camera.rotation().transpose() * T_world_camera.translation())),
        fx(cam.fx),
        fy(cam.fy),
        cx(cam.cx),
        cy(cam.cy) {}

  // Pixel of a world point; the depth is clamped to >= 1 mm so a point behind the
  // camera gives a large but finite residual instead of NaN.
  template <typename T>
  void project(const T p_world[3], T uv[2]) const {
    T pc[3];
    for (int r = 0; r < 3; ++r)
      pc[r] = T(R_camera_world(r, 0)) * p_world[0] + T(R_camera_world(r, 1)) * p_world[1] +
              T(R_camera_world(r, 2)) * p_world[2] + T(t_camera_world[r]);
    const T z = pc[2] > T(1e-3) ? pc[2] : T(1e-3);
    uv[0] = T(fx) * pc[0] / z + T(cx);
    uv[1] = T(fy) * pc[1] / z + T(cy);
  }
};

}  // namespace detail
}  // namespace activemap::slam::objects
