// ORB + depth features and line segments on images with a known answer.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "activemap/slam/frames/feature_builder.hpp"
#include "activemap/slam/tracking/feature_matcher.hpp"
#include "synthetic_scene.hpp"

using namespace activemap::slam;

TEST(Features, OrbWithDepthBackProjectsOntoTheScene) {
  const activemap::testing::SyntheticRoom room;
  const Isometry3 T = activemap::testing::room_path(0.0);
  const RgbdFrame frame = room.render(T, 0.0, 0);
  const FeatureBuilder builder;
  const FrameFeatures f = builder.build(frame);
  EXPECT_GT(f.size(), 500u);
  EXPECT_EQ(f.descriptors.rows, static_cast<int>(f.size()));
  EXPECT_GT(f.valid_depth_count, static_cast<int>(f.size()) - 5);
  // Every back-projected point lies on the wall x = +1 (the camera looks at it).
  int on_wall = 0;
  for (size_t i = 0; i < f.size(); ++i)
    if (f.has_depth(i) && std::abs((T * f.p_camera[i]).x() - 1.0) < 0.02) ++on_wall;
  EXPECT_GT(on_wall, 0.8 * f.valid_depth_count);
  // Deterministic.
  const FrameFeatures g = builder.build(frame);
  ASSERT_EQ(g.size(), f.size());
  for (size_t i = 0; i < f.size(); ++i) EXPECT_EQ(g.keypoints[i].pt, f.keypoints[i].pt);
}

TEST(Features, LinesOfARectangle) {
  cv::Mat img(240, 320, CV_8UC3, cv::Scalar(30, 30, 30));
  cv::rectangle(img, cv::Rect(80, 60, 160, 100), cv::Scalar(220, 220, 220), cv::FILLED);
  RgbdFrame frame;
  frame.bgr = img;
  frame.K = {320, 240, 300, 300, 159.5, 119.5};
  const FrameFeatures f = FeatureBuilder().build(frame);
  ASSERT_GE(f.lines.size(), 4u);
  int horizontal = 0, vertical = 0;
  for (const auto& l : f.lines) {
    if (l.length() < 50) continue;
    const double a = l.angle();
    if (a < 0.05 || a > M_PI - 0.05) ++horizontal;
    if (std::abs(a - M_PI / 2) < 0.05) ++vertical;
  }
  EXPECT_GE(horizontal, 2);
  EXPECT_GE(vertical, 2);
  EXPECT_EQ(f.valid_depth_count, 0);  // no depth image: no depth, no crash
}

TEST(Features, BadImagesGiveNoFeatures) {
  const FeatureBuilder b;
  RgbdFrame empty;
  EXPECT_EQ(b.build(empty).size(), 0u);
  RgbdFrame wrong;
  wrong.bgr = cv::Mat(240, 320, CV_32FC3, cv::Scalar(0.5, 0.5, 0.5));
  EXPECT_EQ(b.build(wrong).size(), 0u);
  RgbdFrame tiny;
  tiny.bgr = cv::Mat(8, 8, CV_8UC3, cv::Scalar(1, 2, 3));
  EXPECT_EQ(b.build(tiny).size(), 0u);
}

TEST(Features, DepthTimeCompensationMovesDepthAlongTheAxis) {
  FrameFeatures f;
  const PinholeCamera K;
  f.keypoints.resize(1);
  f.uv = {Eigen::Vector2d(319.5, 239.5)};
  f.depth = {1.0};
  f.p_camera = {Eigen::Vector3d(0, 0, 1.0)};
  Isometry3 T_rgb_depth = Isometry3::Identity();
  T_rgb_depth.translation().z() = 0.004;  // the depth camera was 4 mm behind
  compensate_depth_time(&f, K, T_rgb_depth);
  EXPECT_NEAR(f.depth[0], 1.004, 1e-12);
  EXPECT_NEAR(f.p_camera[0].z(), 1.004, 1e-12);
}

TEST(Features, KeypointsAreUndistortedToConvergenceWithFr1Distortion) {
  // fr1's colour distortion: re-distorting every undistorted keypoint with the model must
  // give back its detected pixel (OpenCV's default 5 iterations leave ~0.1 px at corners).
  const activemap::testing::SyntheticRoom room;
  RgbdFrame frame = room.render(activemap::testing::room_path(0.0), 0.0, 0);
  frame.distortion = {0.2624, -0.9531, -0.0054, 0.0026, 1.1633};
  const FrameFeatures f = FeatureBuilder().build(frame);
  ASSERT_GT(f.size(), 100u);
  const auto& K = frame.K;
  const auto& d = frame.distortion;
  double worst = 0.0;
  for (size_t i = 0; i < f.size(); ++i) {
    const double x = (f.uv[i].x() - K.cx) / K.fx, y = (f.uv[i].y() - K.cy) / K.fy;
    const double r2 = x * x + y * y, radial = 1 + d[0] * r2 + d[1] * r2 * r2 + d[4] * r2 * r2 * r2;
    const double xd = x * radial + 2 * d[2] * x * y + d[3] * (r2 + 2 * x * x);
    const double yd = y * radial + d[2] * (r2 + 2 * y * y) + 2 * d[3] * x * y;
    worst = std::max(worst, std::hypot(K.fx * xd + K.cx - f.keypoints[i].pt.x, K.fy * yd + K.cy - f.keypoints[i].pt.y));
  }
  EXPECT_LT(worst, 0.01);
}

TEST(Features, RollingShutterCompensationGivesTheFirstRowImage) {
  // A camera moving at constant velocity, T(t) = T0 scaled_motion(M, t / dt), exposes row v
  // at t = v / height * readout. Each point is seen at the pixel of T(t_row) (solved by
  // fixed point); the compensation must give back its pixel and depth in T(0) = T0.
  const PinholeCamera K;
  const double dt = 1.0 / 30.0, readout = 0.02;
  Isometry3 M = Isometry3::Identity();  // motion per dt, in the camera frame
  M.linear() = Eigen::AngleAxisd(0.03, Eigen::Vector3d(0.6, -0.8, 0.0)).toRotationMatrix();
  M.translation() = Eigen::Vector3d(0.004, -0.003, 0.012);
  FrameFeatures raw;
  std::vector<Eigen::Vector3d> X0;  // points in the camera at t = 0
  for (int i = 0; i < 7; ++i)
    for (int j = 0; j < 5; ++j) {
      // The last point has no depth and lies at the frame's median depth (1.0 m).
      const double z = (i == 6 && j == 4) ? 1.0 : 0.7 + 0.1 * ((i + 2 * j) % 7);
      X0.push_back(K.backproject(60.0 + 85.0 * i, 50.0 + 90.0 * j, z));
    }
  for (size_t k = 0; k < X0.size(); ++k) {
    Eigen::Vector2d uv = *K.project(X0[k]);
    Eigen::Vector3d X_row = X0[k];
    for (int it = 0; it < 50; ++it) {
      X_row = scaled_motion(M, uv.y() / K.height * readout / dt).inverse() * X0[k];
      uv = *K.project(X_row);
    }
    cv::KeyPoint kp;
    kp.pt = cv::Point2f(static_cast<float>(uv.x()), static_cast<float>(uv.y()));
    raw.keypoints.push_back(kp);
    raw.uv.push_back(uv);
    const bool with_depth = k + 1 < X0.size();
    raw.depth.push_back(with_depth ? X_row.z() : 0.0);
    raw.p_camera.push_back(with_depth ? X_row : Eigen::Vector3d::Zero());
  }
  // Keypoint pixels are floats: solve the rows on the float pixel as the compensation does.
  for (size_t k = 0; k < X0.size(); ++k) {
    const double t_row = raw.keypoints[k].pt.y / K.height * readout;
    const Eigen::Vector3d X_row = scaled_motion(M, t_row / dt).inverse() * X0[k];
    raw.uv[k] = *K.project(X_row);
    if (raw.depth[k] > 0.0) {
      raw.depth[k] = X_row.z();
      raw.p_camera[k] = X_row;
    }
  }
  FrameFeatures f = raw;
  compensate_rolling_shutter(&f, raw, K, readout, M, dt);
  double moved = 0.0;
  for (size_t k = 0; k < X0.size(); ++k) {
    const Eigen::Vector2d truth = *K.project(X0[k]);
    moved = std::max(moved, (raw.uv[k] - truth).norm());
    // Without depth the frame's median depth stands in: exact for the rotation, first
    // order in the depth error for the translation (a few hundredths of a pixel here).
    EXPECT_LT((f.uv[k] - truth).norm(), raw.depth[k] > 0.0 ? 1e-6 : 0.1) << k;
    if (raw.depth[k] > 0.0) {
      EXPECT_NEAR(f.depth[k], X0[k].z(), 1e-9) << k;
      EXPECT_LT((f.p_camera[k] - X0[k]).norm(), 1e-9) << k;
    } else {
      EXPECT_EQ(f.depth[k], 0.0);
    }
  }
  EXPECT_GT(moved, 3.0);  // the rolling shutter moved the bottom rows by several pixels
  // No readout (global shutter) or no motion time: nothing changes.
  FrameFeatures g = raw;
  compensate_rolling_shutter(&g, raw, K, 0.0, M, dt);
  compensate_rolling_shutter(&g, raw, K, readout, M, 0.0);
  for (size_t k = 0; k < X0.size(); ++k) EXPECT_EQ(g.uv[k], raw.uv[k]);
}

// The word-wise Hamming distance of 32-byte ORB rows equals OpenCV's NORM_HAMMING on
// random descriptors, and other shapes still go through cv::norm.
TEST(Features, HammingMatchesOpenCvNorm) {
  cv::RNG rng(7);
  cv::Mat a(50, 32, CV_8U), b(50, 32, CV_8U);
  rng.fill(a, cv::RNG::UNIFORM, 0, 256);
  rng.fill(b, cv::RNG::UNIFORM, 0, 256);
  for (int i = 0; i < a.rows; ++i) {
    const cv::Mat ra = a.row(i).clone(), rb = b.row(i).clone();
    EXPECT_EQ(activemap::slam::tracking::hamming(ra, rb), static_cast<int>(cv::norm(ra, rb, cv::NORM_HAMMING)));
    EXPECT_EQ(activemap::slam::tracking::hamming(ra, ra), 0);
  }
  const cv::Mat wide = a.rowRange(0, 2).clone(), wide2 = b.rowRange(0, 2).clone();
  EXPECT_EQ(activemap::slam::tracking::hamming(wide, wide2), static_cast<int>(cv::norm(wide, wide2, cv::NORM_HAMMING)));
}
