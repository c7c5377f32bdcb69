#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "activemap/slam/geometry/pose.hpp"

using namespace activemap::slam;

TEST(Pose, RpyMatchesSpecConvention) {
  // R = Rz(yaw) Ry(pitch) Rx(roll): a pure yaw of 90 deg maps x to y.
  const Eigen::Matrix3d R = rotation_from_rpy(0, 0, std::numbers::pi / 2);
  EXPECT_NEAR((R * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 0.0, 1e-12);
  // Order: roll first, then pitch, then yaw (extrinsic x, y, z).
  const double r = 0.3, p = -0.2, y = 1.1;
  const Eigen::Matrix3d expected = Eigen::AngleAxisd(y, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                                   Eigen::AngleAxisd(p, Eigen::Vector3d::UnitY()).toRotationMatrix() *
                                   Eigen::AngleAxisd(r, Eigen::Vector3d::UnitX()).toRotationMatrix();
  EXPECT_TRUE(rotation_from_rpy(r, p, y).isApprox(expected, 1e-12));
}

TEST(Pose, RpyRoundTrip) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> a(-3.1, 3.1), b(-1.5, 1.5);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d rpy(a(rng), b(rng), a(rng));
    const Eigen::Vector3d back = rpy_from_rotation(rotation_from_rpy(rpy.x(), rpy.y(), rpy.z()));
    EXPECT_NEAR((back - rpy).norm(), 0.0, 1e-9) << i;
  }
}

TEST(Pose, LookAtPointsTheOpticalAxisAtTheTargetAndKeepsTheImageUpright) {
  Isometry3 T;
  const Eigen::Vector3d eye(0.2, -0.3, 0.5), target(0.5, 0.1, 0.0);
  ASSERT_TRUE(camera_look_at(eye, target, &T));
  EXPECT_TRUE(T.linear().isUnitary(1e-12));
  EXPECT_NEAR(T.linear().determinant(), 1.0, 1e-12);
  const Eigen::Vector3d z = T.linear().col(2), y = T.linear().col(1), x = T.linear().col(0);
  EXPECT_NEAR((z - (target - eye).normalized()).norm(), 0.0, 1e-12);
  EXPECT_LT(y.z(), 0.0);            // image down points to world down
  EXPECT_NEAR(x.z(), 0.0, 1e-12);   // no roll: the image x axis is horizontal
  // The target projects onto the optical axis.
  const Eigen::Vector3d t_c = T.inverse() * target;
  EXPECT_NEAR(t_c.x(), 0.0, 1e-12);
  EXPECT_NEAR(t_c.y(), 0.0, 1e-12);
}

TEST(Pose, LookAtStraightDownPutsTheArmBaseAtTheImageBottom) {
  Isometry3 T;
  ASSERT_TRUE(camera_look_at({0.4, 0, 0.5}, {0.4, 0, 0}, &T));
  EXPECT_NEAR((T.linear().col(1) - Eigen::Vector3d(-1, 0, 0)).norm(), 0.0, 1e-9);
  EXPECT_FALSE(camera_look_at({1, 1, 1}, {1, 1, 1}, &T));
}

TEST(Pose, WrapAngle) {
  EXPECT_NEAR(wrap_angle(3 * std::numbers::pi), std::numbers::pi, 1e-12);
  EXPECT_NEAR(wrap_angle(-std::numbers::pi / 2 - 4 * std::numbers::pi), -std::numbers::pi / 2, 1e-12);
  EXPECT_NEAR(wrap_angle(0.25), 0.25, 1e-15);
}
