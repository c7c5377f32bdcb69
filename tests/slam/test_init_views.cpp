#include <gtest/gtest.h>

#include "activemap/slam/nbv/init_views.hpp"

using namespace activemap::slam;

TEST(InitViews, FourTiltedTopViewsOneOverEachDeskQuarter) {
  const Eigen::Vector2d lo(0.1, -0.4), hi(0.7, 0.4);
  const auto views = nbv::init_views(lo, hi, 0.0, 0.45);
  ASSERT_EQ(views.size(), 4u);
  int quarters = 0;
  for (const auto& T : views) {
    const Eigen::Vector3d eye = T.translation();
    EXPECT_NEAR(eye.z(), 0.45, 1e-12);
    EXPECT_TRUE(eye.x() > lo.x() && eye.x() < hi.x() && eye.y() > lo.y() && eye.y() < hi.y());
    const Eigen::Vector3d axis = T.linear().col(2);
    EXPECT_LT(axis.z(), -0.8);  // mostly looking down
    // The optical axis meets the desk nearer the centre than the eye is.
    const Eigen::Vector3d hit = eye + axis * (-eye.z() / axis.z());
    EXPECT_LT((hit.head<2>() - Eigen::Vector2d(0.4, 0)).norm(), (eye.head<2>() - Eigen::Vector2d(0.4, 0)).norm());
    quarters |= 1 << ((eye.x() > 0.4 ? 1 : 0) + (eye.y() > 0.0 ? 2 : 0));
  }
  EXPECT_EQ(quarters, 0b1111);  // one view over each quarter of the desk
}
