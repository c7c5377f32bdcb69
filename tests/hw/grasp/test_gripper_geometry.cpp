// The gripper measured from the URDF. Independent answer: the finger-tip meshes placed by
// hand (URDF joint origins, finger joints 0) in a Python script give inner faces of the
// distal links at ee x = +-0.0610 m, the hand's lower face at ee z = -0.0396 m and the
// finger tips reaching ee z = +0.0024 m.
#include <gtest/gtest.h>

#include "grasp_test_util.hpp"

namespace activemap::hw::grasp {
namespace {

TEST(GripperGeometry, MicoOpeningAndPadsFromTheUrdf) {
  const GripperGeometry& g = test::mico_gripper();
  EXPECT_NEAR(g.max_opening_m, 0.1220, 0.001);
  EXPECT_NEAR(g.palm_max.z(), -0.0396, 0.001);
  EXPECT_NEAR(g.pad_front_z_m, 0.0024, 0.001);
  EXPECT_GT(g.pad_length_m, 0.03);
  EXPECT_GT(g.pad_width_m, 0.015);
  EXPECT_LE(g.pad_thickness_m, 0.015);
  // The hand is symmetric about the approach axis along the closing direction.
  EXPECT_NEAR(g.palm_min.x(), -g.palm_max.x(), 1e-3);
}

}  // namespace
}  // namespace activemap::hw::grasp
