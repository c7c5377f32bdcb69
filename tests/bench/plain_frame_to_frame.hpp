#pragma once
// The floor the tracking issue names: plain ORB + PnP-RANSAC frame to frame, nothing else
// (no local map, no refinement, no depth residual, no rolling-shutter model). Each frame's
// ORB keypoints (our extractor, same budget) are matched to the previous frame's by
// brute-force Hamming with a 0.8 ratio test; the previous frame's keypoints with depth give
// 3D points in its camera, cv::solvePnPRansac (3 px, 200 iterations) gives the relative
// pose, and poses are chained. A frame with fewer than 12 inliers keeps the last motion.
// `times`, when given, gets every frame's processing time (ORB extraction to pose), the span
// the tracker's TrackResult::track_ms covers.
#include <opencv2/calib3d.hpp>
#include <opencv2/features2d.hpp>

#include <vector>

#include "activemap/slam/frames/feature_builder.hpp"
#include "activemap/slam/frames/rgbd_frame.hpp"
#include "frame_clock.hpp"

namespace activemap::bench {

inline std::vector<slam::Isometry3> plain_frame_to_frame(const std::vector<slam::RgbdFrame>& frames,
                                                         std::vector<FrameTime>* times = nullptr) {
  slam::FeatureOptions fo;
  fo.detect_lines = false;
  const slam::FeatureBuilder builder(fo);
  std::vector<slam::Isometry3> poses;
  slam::Isometry3 T_world_camera = slam::Isometry3::Identity(), last_motion = slam::Isometry3::Identity();
  slam::FrameFeatures prev;
  const cv::BFMatcher matcher(cv::NORM_HAMMING);
  for (const auto& frame : frames) {
    const FrameClock clock;
    slam::FrameFeatures f = builder.build(frame);
    if (!poses.empty() && f.size() > 0 && prev.size() > 0) {
      std::vector<std::vector<cv::DMatch>> knn;
      matcher.knnMatch(f.descriptors, prev.descriptors, knn, 2);
      std::vector<cv::Point3f> P;
      std::vector<cv::Point2f> uv;
      for (const auto& m : knn) {
        if (m.size() < 2 || m[0].distance > 0.8f * m[1].distance) continue;
        const size_t j = static_cast<size_t>(m[0].trainIdx), i = static_cast<size_t>(m[0].queryIdx);
        if (!prev.has_depth(j)) continue;
        const Eigen::Vector3d& X = prev.p_camera[j];
        P.emplace_back(static_cast<float>(X.x()), static_cast<float>(X.y()), static_cast<float>(X.z()));
        uv.emplace_back(static_cast<float>(f.uv[i].x()), static_cast<float>(f.uv[i].y()));
      }
      slam::Isometry3 motion = last_motion;  // T_prev_current
      if (P.size() >= 12) {
        const cv::Matx33d K(frame.K.fx, 0, frame.K.cx, 0, frame.K.fy, frame.K.cy, 0, 0, 1);
        cv::Mat rvec, tvec, inliers;
        if (cv::solvePnPRansac(P, uv, K, cv::noArray(), rvec, tvec, false, 200, 3.0f, 0.99, inliers) &&
            inliers.rows >= 12) {
          cv::Mat R;
          cv::Rodrigues(rvec, R);
          slam::Isometry3 T_current_prev = slam::Isometry3::Identity();
          for (int r = 0; r < 3; ++r) {
            for (int c = 0; c < 3; ++c) T_current_prev.linear()(r, c) = R.at<double>(r, c);
            T_current_prev.translation()(r) = tvec.at<double>(r);
          }
          motion = T_current_prev.inverse();
        }
      }
      last_motion = motion;
      T_world_camera = T_world_camera * motion;
    }
    poses.push_back(T_world_camera);
    if (f.size() > 0) prev = std::move(f);
    if (times) times->push_back(clock.elapsed());
  }
  return poses;
}

}  // namespace activemap::bench
