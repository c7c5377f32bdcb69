#pragma once
// OpenGL matrices for an OpenCV pinhole camera, so that a rendered pixel (u, v) (origin at
// the top-left pixel centre, after the renderer flips rows) is exactly the pinhole
// projection u = fx x/z + cx, v = fy y/z + cy of the camera-frame point (x, y, z).
#include <Eigen/Core>

#include "activemap/slam/geometry/pinhole_camera.hpp"
#include "activemap/slam/geometry/pose.hpp"

namespace activemap::render {

// Clip-from-eye matrix; the GL eye frame is the OpenCV camera frame with y and z negated.
Eigen::Matrix4f gl_projection(const slam::PinholeCamera& K, double near_m, double far_m);
// GL eye-from-world matrix for the camera pose T_world_camera (OpenCV axes).
Eigen::Matrix4f gl_view(const slam::Isometry3& T_world_camera);

}  // namespace activemap::render
