#pragma once
// OpenGL matrices for an OpenCV pinhole camera, so that a rendered pixel (u, v) (origin at
// the top-left pixel centre, after the renderer flips rows) is exactly the pinhole
// projection u = fx x/z + cx, v = fy y/z + cy of the camera-frame point (x, y, z).
// The maths is GLM (double precision, glm::dmat4, column-major like GL); the Eigen overloads
// are the same matrices converted with glm_eigen.hpp and cast to float. Only render/ and its
// tests include this header.
#include <Eigen/Core>
#include <glm/mat4x4.hpp>

#include "activemap/slam/geometry/pinhole_camera.hpp"
#include "activemap/slam/geometry/pose.hpp"

namespace activemap::render {

// Clip-from-eye matrix; the GL eye frame is the OpenCV camera frame with y and z negated.
glm::dmat4 gl_clip_from_eye(const slam::PinholeCamera& K, double near_m, double far_m);
// GL eye-from-world matrix for the camera pose T_world_camera (OpenCV axes).
glm::dmat4 gl_eye_from_world(const slam::Isometry3& T_world_camera);

// The two above as float Eigen matrices.
Eigen::Matrix4f gl_projection(const slam::PinholeCamera& K, double near_m, double far_m);
Eigen::Matrix4f gl_view(const slam::Isometry3& T_world_camera);

}  // namespace activemap::render
