#pragma once
// The features of one RGB-D frame: ORB keypoints with descriptors and their depth
// back-projected into the camera frame, and line segments (kept for the object module).
#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

#include "activemap/slam/frames/line_segment.hpp"
#include "activemap/slam/frames/rgbd_frame.hpp"

namespace activemap::slam {

struct FrameFeatures {
  std::vector<cv::KeyPoint> keypoints;    // as detected (distorted image), px
  cv::Mat descriptors;                    // CV_8U, one 32-byte ORB row per keypoint
  std::vector<Eigen::Vector2d> uv;        // undistorted pixel of every keypoint, px
  std::vector<double> depth;              // m at the keypoint, 0 = no valid depth
  std::vector<Eigen::Vector3d> p_camera;  // back-projected point (camera frame, m); zero without depth
  std::vector<LineSegment2> lines;        // undistorted line segments, px
  int valid_depth_count = 0;

  size_t size() const { return keypoints.size(); }
  bool has_depth(size_t i) const { return depth[i] > 0.0; }
};

}  // namespace activemap::slam
