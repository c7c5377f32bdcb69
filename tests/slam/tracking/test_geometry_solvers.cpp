// PnP-RANSAC, pose refinement (with and without a prior), local BA and the keyframe rule
// on synthetic data with a known answer.
#include <gtest/gtest.h>

#include <random>

#include "activemap/slam/tracking/keyframe_selector.hpp"
#include "activemap/slam/tracking/local_bundle_adjustment.hpp"
#include "activemap/slam/tracking/pnp_ransac.hpp"
#include "activemap/slam/tracking/pose_refiner.hpp"

using namespace activemap::slam;
using namespace activemap::slam::tracking;

namespace {
struct Synthetic {
  Isometry3 T_wc;
  std::vector<Eigen::Vector3d> P;  // world
  std::vector<Eigen::Vector2d> uv;
  std::vector<double> depth;
};

Synthetic make(int n, double noise_px, double outliers, uint32_t seed) {
  Synthetic s;
  s.T_wc = pose_from_xyz_rpy({0.2, -0.1, 0.3}, {0.2, -0.1, 0.4});
  const PinholeCamera K;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1), z(0.6, 2.0), U(0, 640), V(0, 480);
  std::normal_distribution<double> g(0, noise_px);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d X_c(u(rng) * 0.6, u(rng) * 0.4, z(rng));
    s.P.push_back(s.T_wc * X_c);
    Eigen::Vector2d p = *K.project(X_c) + Eigen::Vector2d(g(rng), g(rng));
    if (i < outliers * n) p = {U(rng), V(rng)};
    s.uv.push_back(p);
    s.depth.push_back(X_c.z());
  }
  return s;
}

double dpos(const Isometry3& a, const Isometry3& b) { return (a.translation() - b.translation()).norm(); }
double drot(const Isometry3& a, const Isometry3& b) { return Eigen::AngleAxisd(a.rotation().transpose() * b.rotation()).angle(); }
}  // namespace

TEST(PnpRansac, RecoversPoseWithOutliers) {
  const Synthetic s = make(200, 0.5, 0.3, 1);
  PnpOptions o;
  o.seed = 7;
  const PnpResult r = solve_pnp_ransac(s.P, s.uv, PinholeCamera{}, o);
  ASSERT_TRUE(r.ok);
  EXPECT_LT(dpos(r.T_world_camera, s.T_wc), 0.005);
  EXPECT_LT(drot(r.T_world_camera, s.T_wc), 0.003);
  EXPECT_GE(r.inliers.size(), 130u);
  // Deterministic: the same seed gives the same answer.
  const PnpResult r2 = solve_pnp_ransac(s.P, s.uv, PinholeCamera{}, o);
  EXPECT_TRUE(r2.T_world_camera.isApprox(r.T_world_camera));
}

TEST(PnpRansac, TooFewOrMismatchedPointsFailCleanly) {
  const Synthetic s = make(5, 0, 0, 2);
  EXPECT_FALSE(solve_pnp_ransac(s.P, s.uv, PinholeCamera{}).ok);
  std::vector<Eigen::Vector2d> shorter(s.uv.begin(), s.uv.end() - 1);
  EXPECT_FALSE(solve_pnp_ransac(s.P, shorter, PinholeCamera{}).ok);
  // All points identical: degenerate, no crash.
  std::vector<Eigen::Vector3d> same(20, Eigen::Vector3d(0, 0, 1));
  std::vector<Eigen::Vector2d> px(20, Eigen::Vector2d(320, 240));
  EXPECT_FALSE(solve_pnp_ransac(same, px, PinholeCamera{}).ok);
}

TEST(PoseRefiner, ConvergesAndFlagsOutliers) {
  const Synthetic s = make(150, 0.5, 0.2, 3);
  std::vector<PoseCorrespondence> c;
  for (size_t i = 0; i < s.P.size(); ++i) c.push_back({s.P[i], s.uv[i], s.depth[i], 1.0});
  Isometry3 start = s.T_wc;
  start.translation() += Eigen::Vector3d(0.01, -0.01, 0.005);
  const RefineResult r = refine_pose(c, PinholeCamera{}, start, nullptr);
  EXPECT_LT(dpos(r.T_world_camera, s.T_wc), 0.002);
  int flagged_outliers = 0;
  for (size_t i = 0; i < 30; ++i) flagged_outliers += r.inlier[i] ? 0 : 1;
  EXPECT_GE(flagged_outliers, 27);
  EXPECT_GE(r.inliers, 110);
}

TEST(PoseRefiner, PriorAloneFixesThePose) {
  OdometryPrior prior;
  prior.T_world_camera = pose_from_xyz_rpy({1, 2, 3}, {0.1, 0.2, 0.3});
  const RefineResult r = refine_pose({}, PinholeCamera{}, Isometry3::Identity(), &prior);
  EXPECT_LT(dpos(r.T_world_camera, prior.T_world_camera), 1e-6);
  EXPECT_LT(drot(r.T_world_camera, prior.T_world_camera), 1e-6);
}

TEST(LocalBundleAdjustment, PullsPerturbedKeyframesAndPointsBack) {
  // Three keyframes of the same 150 points; keyframe 0 fixed, the others and the points perturbed.
  const PinholeCamera K;
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-1, 1);
  std::normal_distribution<double> g(0, 0.005);
  std::vector<Isometry3> T = {Isometry3::Identity(), pose_from_xyz_rpy({0.1, 0, 0}, {0, 0.05, 0}),
                              pose_from_xyz_rpy({0.2, 0.05, 0}, {0, 0.1, 0.02})};
  LocalMap map;
  std::vector<Eigen::Vector3d> truth;
  for (int i = 0; i < 150; ++i) truth.emplace_back(u(rng) * 0.5, u(rng) * 0.4, 1.5 + 0.5 * u(rng));
  for (size_t k = 0; k < T.size(); ++k) {
    Keyframe kf;
    kf.K = K;
    kf.T_world_camera = T[k];
    if (k > 0) kf.T_world_camera.translation() += Eigen::Vector3d(0.01, -0.008, 0.006);
    for (const auto& X : truth) {
      const Eigen::Vector3d X_c = T[k].inverse() * X;
      cv::KeyPoint kp;
      kp.octave = 0;
      kp.pt = {0, 0};
      kf.features.keypoints.push_back(kp);
      kf.features.uv.push_back(*K.project(X_c));
      kf.features.depth.push_back(X_c.z());
      kf.features.p_camera.push_back(X_c);
    }
    kf.features.descriptors = cv::Mat::zeros(static_cast<int>(truth.size()), 32, CV_8U);
    Keyframe& added = map.add_keyframe(std::move(kf));
    for (size_t i = 0; i < truth.size(); ++i) {
      if (k == 0) map.add_point(truth[i] + Eigen::Vector3d(g(rng), g(rng), g(rng)), cv::Mat::zeros(1, 32, CV_8U), {}, 0);
      map.add_observation(added, i, static_cast<int>(i));
    }
  }
  LocalBaOptions o;
  o.max_iterations = 30;
  o.time_budget_s = 10.0;
  o.depth_noise = {0.001, 0.0};
  const LocalBaReport rep = run_local_ba(map, o);
  EXPECT_EQ(rep.keyframes, 3);
  EXPECT_LT(rep.final_cost, 0.01 * rep.initial_cost);
  for (size_t k = 1; k < T.size(); ++k) EXPECT_LT(dpos(map.keyframes()[k].T_world_camera, T[k]), 2e-4) << k;
  EXPECT_TRUE(map.keyframes()[0].T_world_camera.isApprox(T[0]));
  double worst = 0.0;
  for (const auto& [id, p] : map.points()) worst = std::max(worst, (p.p_world - truth[id]).norm());
  EXPECT_LT(worst, 1e-3);
}

TEST(KeyframeSelector, MotionRatioAndAge) {
  KeyframeQuery q;
  q.T_world_camera = Isometry3::Identity();
  q.T_world_last_keyframe = Isometry3::Identity();
  q.inliers = 300;
  q.last_keyframe_points = 350;
  q.frames_since_keyframe = 1;
  EXPECT_FALSE(need_keyframe(q));
  q.T_world_camera.translation().x() = 0.06;
  EXPECT_TRUE(need_keyframe(q));
  q.T_world_camera = Isometry3::Identity();
  q.T_world_camera.linear() = Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  EXPECT_TRUE(need_keyframe(q));
  q.T_world_camera = Isometry3::Identity();
  q.inliers = 150;
  EXPECT_TRUE(need_keyframe(q));
  q.inliers = 300;
  q.frames_since_keyframe = 15;
  EXPECT_TRUE(need_keyframe(q));
  q.inliers = 10;  // never from a badly tracked frame
  EXPECT_FALSE(need_keyframe(q));
}
