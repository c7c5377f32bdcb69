#pragma once
// Synthetic RGB-D frames for tracking tests: a textured box room (random-noise texture,
// seeded) rendered by ray casting at a known pose, so the answer is known independently.
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <random>

#include "activemap/slam/frames/rgbd_frame.hpp"

namespace activemap::testing {

// Texture value of a world point on the wall planes: blocky noise, 1 cm cells, smoothed.
class SyntheticRoom {
 public:
  explicit SyntheticRoom(uint32_t seed = 5) {
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> u(0, 255);
    tex_ = cv::Mat(256, 256, CV_8U);
    for (int y = 0; y < 256; ++y)
      for (int x = 0; x < 256; ++x) tex_.at<uint8_t>(y, x) = static_cast<uint8_t>(u(rng));
    cv::GaussianBlur(tex_, tex_, cv::Size(3, 3), 0.7);
  }
  // The room: planes x = +-1, y = +-1, z = 0 (floor) and z = 2, the camera inside.
  slam::RgbdFrame render(const slam::Isometry3& T_world_camera, double t, uint64_t index,
                         const slam::PinholeCamera& K = {}) const {
    slam::RgbdFrame f;
    f.timestamp = t;
    f.index = index;
    f.K = K;
    f.bgr = cv::Mat(K.height, K.width, CV_8UC3);
    f.depth = cv::Mat(K.height, K.width, CV_32F, cv::Scalar(0));
    const Eigen::Matrix3d R = T_world_camera.rotation();
    const Eigen::Vector3d o = T_world_camera.translation();
    for (int v = 0; v < K.height; ++v)
      for (int u = 0; u < K.width; ++u) {
        const Eigen::Vector3d d_c((u - K.cx) / K.fx, (v - K.cy) / K.fy, 1.0);
        const Eigen::Vector3d d = R * d_c;
        double best = 1e9;
        int axis = -1;
        for (int a = 0; a < 3; ++a) {
          if (std::abs(d[a]) < 1e-9) continue;
          const double lo = a == 2 ? 0.0 : -1.0, hi = a == 2 ? 2.0 : 1.0;
          const double s = ((d[a] > 0 ? hi : lo) - o[a]) / d[a];
          if (s > 0 && s < best) {
            best = s;
            axis = a;
          }
        }
        const Eigen::Vector3d p = o + best * d;
        const int i = (axis + 1) % 3, j = (axis + 2) % 3;
        const int tx = static_cast<int>(std::floor(p[i] * 100.0)) & 255;
        const int ty = static_cast<int>(std::floor(p[j] * 100.0)) & 255;
        const uint8_t g = tex_.at<uint8_t>(ty, tx);
        f.bgr.at<cv::Vec3b>(v, u) = {g, g, g};
        f.depth.at<float>(v, u) = static_cast<float>(best);  // d_c has z = 1: s is the camera z
      }
    return f;
  }

 private:
  cv::Mat tex_;
};

// A smooth camera path inside the room looking at the wall x = +1.
inline slam::Isometry3 room_path(double s) {
  const Eigen::Vector3d eye(-0.2 + 0.1 * std::sin(s), 0.15 * s, 1.0 + 0.05 * std::cos(2 * s));
  slam::Isometry3 T = slam::Isometry3::Identity();
  // camera z towards +x (the wall), x towards -y, y down (-z)
  Eigen::Matrix3d R;
  R.col(2) = Eigen::Vector3d(1, 0, 0);
  R.col(0) = Eigen::Vector3d(0, -1, 0);
  R.col(1) = Eigen::Vector3d(0, 0, -1);
  T.linear() = Eigen::AngleAxisd(0.1 * s, Eigen::Vector3d::UnitZ()).toRotationMatrix() * R;
  T.translation() = eye;
  return T;
}

}  // namespace activemap::testing

namespace activemap::testing {
// A camera path into the room's corner (x = +1, y = +1, floor): three planes in view, so
// the depth alone fixes all six degrees of freedom (room_path sees the wall x = +1 only).
inline slam::Isometry3 corner_path(double s) {
  const Eigen::Vector3d eye(-0.3 + 0.1 * std::sin(s), -0.3 + 0.15 * s, 1.2 + 0.05 * std::cos(2 * s));
  slam::Isometry3 T = slam::Isometry3::Identity();
  slam::camera_look_at(eye, Eigen::Vector3d(1.0, 1.0, 0.2 + 0.05 * s), &T);
  return T;
}
}  // namespace activemap::testing
