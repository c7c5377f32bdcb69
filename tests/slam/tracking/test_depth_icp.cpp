// Dense depth alignment: the depth pyramid on known geometry, the point-to-plane residual's
// Jacobian against numeric differentiation, projective ICP recovering a known motion in the
// synthetic room (ray-cast depth, the answer known independently), a plane alone refused as
// degenerate, and bad input.
#include <gtest/gtest.h>

#include <limits>

#include "activemap/slam/tracking/depth_icp.hpp"
#include "activemap/slam/tracking/depth_pyramid.hpp"
#include "synthetic_scene.hpp"

using namespace activemap::slam;
using namespace activemap::slam::tracking;

namespace {
const PinholeCamera kK{320, 240, 262.5, 262.5, 159.5, 119.5};

double angle_between(const Isometry3& a, const Isometry3& b) {
  return Eigen::AngleAxisd(a.rotation().transpose() * b.rotation()).angle();
}
}  // namespace

TEST(DepthPyramid, APlaneHasItsVerticesAndNormalsAtEveryLevel) {
  // A plane facing the camera at 1.5 m: every vertex has z = 1.5, every normal is -z.
  const cv::Mat depth(240, 320, CV_32F, cv::Scalar(1.5f));
  DepthPyramidOptions o;
  o.first_level = 0;
  o.levels = 3;
  const DepthPyramid p = build_depth_pyramid(depth, kK, o);
  ASSERT_EQ(p.levels.size(), 3u);
  EXPECT_EQ(p.levels[1].vertex.cols, 160);
  EXPECT_EQ(p.levels[2].vertex.rows, 60);
  EXPECT_DOUBLE_EQ(p.levels[1].K.fx, kK.fx / 2);
  for (const auto& L : p.levels) {
    const cv::Vec3f v = L.vertex.at<cv::Vec3f>(L.vertex.rows / 3, L.vertex.cols / 4);
    EXPECT_FLOAT_EQ(v[2], 1.5f);
    // The vertex back-projects to its own pixel with the level's intrinsics.
    EXPECT_NEAR(L.K.fx * v[0] / v[2] + L.K.cx, L.vertex.cols / 4, 1e-4);
    const cv::Vec3f n = L.normal.at<cv::Vec3f>(L.vertex.rows / 2, L.vertex.cols / 2);
    EXPECT_NEAR(n[2], -1.0f, 1e-5);
    // No normal on the border (no neighbours).
    EXPECT_TRUE(std::isnan(L.normal.at<cv::Vec3f>(0, 0)[0]));
  }
  // 318 x 238 interior pixels have a normal at level 0.
  EXPECT_EQ(p.valid_normals(0), 318 * 238);
}

TEST(DepthPyramid, InvalidDepthAndEdgesHaveNoNormal) {
  cv::Mat depth(240, 320, CV_32F, cv::Scalar(1.0f));
  depth(cv::Rect(0, 0, 160, 240)).setTo(2.0f);  // a step edge at x = 160
  depth.at<float>(100, 60) = std::numeric_limits<float>::quiet_NaN();
  depth.at<float>(100, 260) = std::numeric_limits<float>::infinity();
  DepthPyramidOptions o;
  o.first_level = 0;
  o.levels = 1;
  const DepthPyramid p = build_depth_pyramid(depth, kK, o);
  ASSERT_EQ(p.levels.size(), 1u);
  const auto& L = p.levels[0];
  EXPECT_TRUE(std::isnan(L.vertex.at<cv::Vec3f>(100, 60)[0]));
  EXPECT_TRUE(std::isnan(L.vertex.at<cv::Vec3f>(100, 260)[0]));
  EXPECT_TRUE(std::isnan(L.normal.at<cv::Vec3f>(100, 61)[0]));   // neighbour of the NaN
  EXPECT_TRUE(std::isnan(L.normal.at<cv::Vec3f>(50, 159)[0]));   // on the edge
  EXPECT_TRUE(std::isnan(L.normal.at<cv::Vec3f>(50, 160)[0]));
  EXPECT_FALSE(std::isnan(L.normal.at<cv::Vec3f>(50, 100)[0]));
  // The 2x2 mean does not blend the two sides of the edge into a phantom surface.
  o.levels = 2;
  const DepthPyramid p2 = build_depth_pyramid(depth, kK, o);
  for (int x = 70; x < 90; ++x) {
    const float z = p2.levels[1].depth.at<float>(50, x);
    EXPECT_TRUE(z == 1.0f || z == 2.0f) << x << " " << z;
  }
  // Wrong type or empty: an empty pyramid.
  EXPECT_TRUE(build_depth_pyramid(cv::Mat(), kK).empty());
  EXPECT_TRUE(build_depth_pyramid(cv::Mat(240, 320, CV_16U, cv::Scalar(1000)), kK).empty());
}

TEST(DepthIcp, PointToPlaneJacobianMatchesNumericDifferentiation) {
  PointToPlane pp;
  pp.p_c = {0.1, -0.2, 1.3};
  pp.v_w = {0.5, 0.4, 0.9};
  pp.n_w = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
  const Isometry3 T = pose_from_xyz_rpy({0.2, -0.1, 0.4}, {0.3, -0.6, 1.2});
  const auto J = pp.jacobian(T);
  for (int k = 0; k < 6; ++k) {
    Vector6 d = Vector6::Zero();
    const double h = 1e-6;
    d[k] = h;
    const double rp = pp.residual(apply_pose_update(T, d));
    d[k] = -h;
    const double rm = pp.residual(apply_pose_update(T, d));
    EXPECT_NEAR(J[k], (rp - rm) / (2 * h), 1e-7) << k;
  }
  // Known answer: the residual is the signed distance of the moved point to the plane.
  const Eigen::Vector3d x = T * pp.p_c;
  EXPECT_NEAR(pp.residual(T), pp.n_w.dot(x - pp.v_w), 1e-15);
}

TEST(DepthIcp, RecoversAKnownMotionInTheRoom) {
  const activemap::testing::SyntheticRoom room;
  // Into the corner (three planes); 9 cm and a few degrees apart.
  const Isometry3 T_ref = activemap::testing::corner_path(0.0);
  const Isometry3 T_cur = activemap::testing::corner_path(0.6);
  const RgbdFrame a = room.render(T_ref, 0.0, 0, kK);
  const RgbdFrame b = room.render(T_cur, 0.1, 1, kK);
  DepthPyramidOptions po;
  po.first_level = 0;
  const DepthPyramid pa = build_depth_pyramid(a.depth, a.K, po);
  const DepthPyramid pb = build_depth_pyramid(b.depth, b.K, po);
  // Start at the reference pose: the whole motion is to be found.
  const DepthIcpResult r = align_depth(pa, T_ref, pb, T_ref);
  ASSERT_TRUE(r.ok) << r.why;
  EXPECT_LT((r.T_world_camera.translation() - T_cur.translation()).norm(), 1e-3);
  EXPECT_LT(angle_between(r.T_world_camera, T_cur), 1e-3);
  EXPECT_GT(r.inlier_fraction, 0.6);
  EXPECT_LT(r.rms_m, 1e-3);
  // The information is symmetric positive definite.
  EXPECT_TRUE(r.information.isApprox(r.information.transpose()));
  EXPECT_GT(r.min_eigenvalue, 0.0);
  // The default pyramid (from half resolution) finds it too.
  const DepthPyramid ha = build_depth_pyramid(a.depth, a.K), hb = build_depth_pyramid(b.depth, b.K);
  const DepthIcpResult h = align_depth(ha, T_ref, hb, T_ref);
  ASSERT_TRUE(h.ok) << h.why;
  EXPECT_LT((h.T_world_camera.translation() - T_cur.translation()).norm(), 2e-3);
}

TEST(DepthIcp, APlaneAloneIsDegenerate) {
  // (room_path sees the wall x = +1 alone: degenerate too.)
  const cv::Mat depth(240, 320, CV_32F, cv::Scalar(1.2f));
  const DepthPyramid p = build_depth_pyramid(depth, kK);
  const DepthIcpResult r = align_depth(p, Isometry3::Identity(), p, Isometry3::Identity());
  EXPECT_FALSE(r.ok);
  EXPECT_STREQ(r.why, "geometry too plain (degenerate)");
}

TEST(DepthIcp, NoDepthOrNoOverlapIsRefused) {
  const DepthPyramid empty;
  const activemap::testing::SyntheticRoom room;
  const RgbdFrame a = room.render(activemap::testing::room_path(0.0), 0.0, 0, kK);
  const DepthPyramid pa = build_depth_pyramid(a.depth, a.K);
  EXPECT_FALSE(align_depth(empty, Isometry3::Identity(), pa, Isometry3::Identity()).ok);
  // The current frame turned 180 degrees away: nothing pairs.
  Isometry3 away = activemap::testing::room_path(0.0);
  away.linear() = away.rotation() * Eigen::AngleAxisd(3.1, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const RgbdFrame b = room.render(away, 0.1, 1, kK);
  const DepthPyramid pb = build_depth_pyramid(b.depth, b.K);
  const DepthIcpResult r = align_depth(pa, activemap::testing::room_path(0.0), pb, activemap::testing::room_path(0.0));
  EXPECT_FALSE(r.ok);
}
