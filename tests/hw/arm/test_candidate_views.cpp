// Candidate views: reachable, collision-free, optical axis through the target; desk reach.
#include <gtest/gtest.h>

#include "activemap/hw/arm/candidate_views.hpp"
#include "activemap/hw/arm/desk_reach.hpp"
#include "arm_test_util.hpp"

namespace activemap::hw::arm {
namespace {
using test::kDeg;
using test::mico;

TEST(CandidateViews, EveryViewIsReachableFreeAndLooksAtTheTarget) {
  const ArmModel& m = mico();
  ArmCollision collision(m);
  Obstacle box;
  box.size = {0.08, 0.06, 0.10};
  box.T_world_obstacle.translation() = Eigen::Vector3d(0.35, 0.0, 0.05);
  box.name = "box";
  collision.set_scene({true, 0.0, {box}});
  InverseKinematics ik(m);
  const Eigen::Vector3d target(0.35, 0.0, 0.05);
  CandidateStats stats;
  const auto views = sample_candidate_views(ik, collision, target, m.home(), {}, &stats);
  std::printf("candidate views: %d sampled, %d unreachable, %d colliding, %d kept\n", stats.sampled,
              stats.unreachable, stats.colliding, stats.kept);
  EXPECT_EQ(stats.sampled, 4 * 5 * 15);
  EXPECT_EQ(stats.kept, static_cast<int>(views.size()));
  EXPECT_GE(views.size(), 30u);
  for (const auto& v : views) {
    EXPECT_TRUE(camera_pose_reached(m, v.q, v.T_world_camera));
    EXPECT_FALSE(collision.in_collision(v.q));
    EXPECT_GE(v.radius_m, 0.3 - 1e-12);
    EXPECT_LE(v.radius_m, 0.6 + 1e-12);
    EXPECT_GE(v.elevation_rad, 20 * kDeg - 1e-12);
    EXPECT_LE(v.elevation_rad, 85 * kDeg + 1e-12);
    // The optical axis of the camera the joints really give passes within 1 mm of the target.
    const slam::Isometry3 T = m.T_world_camera(v.q);
    const Eigen::Vector3d to_target = target - T.translation();
    const Eigen::Vector3d axis = T.linear().col(2);
    EXPECT_GT(to_target.dot(axis), 0.0);
    EXPECT_LT((to_target - to_target.dot(axis) * axis).norm(), 1e-3);
    // Upright image: camera y (image down) points downwards in the world.
    EXPECT_LT(T.linear().col(1).z(), 0.0);
  }
}

TEST(CandidateViews, RandomSamplingIsSeeded) {
  const ArmModel& m = mico();
  InverseKinematics ik(m);
  ViewSamplingOptions o;
  o.random = true;
  o.random_samples = 60;
  o.seed = 5;
  const auto a = sample_candidate_views(ik, test::mico_collision(), {0.3, 0.1, 0.0}, m.home(), o);
  const auto b = sample_candidate_views(ik, test::mico_collision(), {0.3, 0.1, 0.0}, m.home(), o);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_FALSE(a.empty());
  for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ((a[i].q - b[i].q).norm(), 0.0);
  EXPECT_EQ(ik.options().random_restarts, IkOptions{}.random_restarts);  // restored
}

TEST(DeskReach, SomeOfTheDeskIsReachableFromFortyCentimetres) {
  const ArmModel& m = mico();
  InverseKinematics ik(m);
  sim::DeskSpec desk;  // the default scene's desk: x 0.1..0.7, y -0.4..0.4
  desk.size = {0.6, 0.8};
  desk.centre = {0.4, 0.0};
  const DeskReachReport r = desk_reach(ik, test::mico_collision(), desk, m.home());
  std::printf("desk reach: %d / %zu cells (%.0f %%)\n", r.reachable, r.cells.size(), 100.0 * r.fraction());
  EXPECT_EQ(static_cast<size_t>(r.nx * r.ny), r.cells.size());
  EXPECT_GT(r.reachable, 0);
  EXPECT_LT(r.reachable, static_cast<int>(r.cells.size()));  // the far corners are out of reach
  for (const auto& c : r.cells) {
    if (!c.reachable) {
      EXPECT_FALSE(c.why.empty());
      continue;
    }
    slam::Isometry3 T;
    slam::camera_look_at({c.xy.x(), c.xy.y(), desk.height + 0.4}, {c.xy.x(), c.xy.y(), desk.height}, &T);
    EXPECT_TRUE(camera_pose_reached(m, c.q, T));
  }
}

}  // namespace
}  // namespace activemap::hw::arm
