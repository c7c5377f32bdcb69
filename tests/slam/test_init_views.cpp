#include <gtest/gtest.h>

#include "activemap/slam/nbv/init_views.hpp"

using namespace activemap::slam;

TEST(InitViews, FourTopViewsOneOverEachDeskQuarterLookingAwayFromTheBase) {
  const Eigen::Vector2d lo(0.1, -0.4), hi(0.7, 0.4), centre(0.4, 0.0);
  const auto views = nbv::init_views(lo, hi, 0.0);  // base at the origin, 0.50 m up
  ASSERT_EQ(views.size(), 4u);
  int quarters = 0;
  for (const auto& T : views) {
    const Eigen::Vector3d eye = T.translation();
    EXPECT_NEAR(eye.z(), 0.50, 1e-12);
    const Eigen::Vector3d axis = T.linear().col(2);
    EXPECT_LT(axis.z(), -0.85);  // a top view: within about 30 deg of vertical
    // The optical axis meets the desk 40 % of the way from the centre to a corner ...
    const Eigen::Vector3d hit = eye + axis * (-eye.z() / axis.z());
    const Eigen::Vector2d d = (hit.head<2>() - centre).cwiseAbs();
    EXPECT_NEAR(d.x(), 0.12, 1e-9);
    EXPECT_NEAR(d.y(), 0.16, 1e-9);
    // ... from an eye over the point halfway between that target and the base.
    EXPECT_NEAR((eye.head<2>() - 0.5 * hit.head<2>()).norm(), 0.0, 1e-9);
    // ... and the camera looks away from the arm base at the origin.
    EXPECT_GT(hit.head<2>().norm(), eye.head<2>().norm());
    quarters |= 1 << ((hit.x() > centre.x() ? 1 : 0) + (hit.y() > 0.0 ? 2 : 0));
  }
  EXPECT_EQ(quarters, 0b1111);  // one view over each quarter of the desk
}
