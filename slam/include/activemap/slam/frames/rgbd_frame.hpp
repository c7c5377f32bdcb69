#pragma once
// One RGB-D frame as the SLAM core receives it (SPEC section 1): colour, metric depth,
// intrinsics, timestamp, optional detections and an optional odometry prior (the arm's
// forward kinematics) with its covariance.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "activemap/slam/frames/detection.hpp"
#include "activemap/slam/geometry/pinhole_camera.hpp"
#include "activemap/slam/geometry/pose.hpp"

namespace activemap::slam {

// An odometry prior on the camera pose. The error of a pose T = (R, t) against the prior
// (R_p, t_p) is e = [Log(R_p^T R) (rad, camera frame); t - t_p (m, world frame)], and
// `covariance` (6x6, in that order) is the covariance of e.
struct OdometryPrior {
  Isometry3 T_world_camera = Isometry3::Identity();
  Eigen::Matrix<double, 6, 6> covariance = Eigen::Matrix<double, 6, 6>::Identity() * 1e-4;
};

struct RgbdFrame {
  double timestamp = 0.0;  // s (the colour image's time)
  double depth_time_offset = 0.0;  // s, depth image time - colour image time (TUM: up to +-16 ms)
  uint64_t index = 0;      // position in the input sequence
  cv::Mat bgr;             // CV_8UC3
  cv::Mat depth;           // CV_32F metres along the optical axis, 0 = invalid; same size as bgr
  PinholeCamera K;
  // Radial-tangential distortion of the colour image (OpenCV k1 k2 p1 p2 k3); all zero
  // when the image is already rectified. Depth is registered to the distorted image.
  std::array<double, 5> distortion{0, 0, 0, 0, 0};
  // Rolling shutter of the colour camera: the rows are exposed top to bottom over this time
  // (s), the first row at `timestamp`; 0 = global shutter (the simulator's renderer).
  double rolling_shutter_s = 0.0;
  std::optional<OdometryPrior> prior;
  std::vector<Detection> detections;

  bool has_distortion() const {
    for (double d : distortion)
      if (d != 0.0) return true;
    return false;
  }
};

}  // namespace activemap::slam
