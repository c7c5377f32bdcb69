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

TEST(GripperGeometry, PreshapedFingersOpenAsAsked) {
  for (double want : {0.10, 0.085, 0.07}) {
    const double q = finger_joint_for_opening(test::mico(), want);
    EXPECT_GT(q, 0.0);
    const GripperGeometry g = gripper_geometry(preshaped_model(test::mico(), q));
    EXPECT_GE(g.max_opening_m, want - 1e-6);
    EXPECT_LT(g.max_opening_m, want + 0.001);
    // Closing, the distal tips curl forward along the approach axis.
    EXPECT_GT(g.pad_front_z_m, test::mico_gripper().pad_front_z_m);
  }
  // The chain itself does not change: the same end-effector pose.
  const arm::ArmModel shaped = preshaped_model(test::mico(), 0.5);
  const arm::JointVector q = test::mico().home();
  EXPECT_LT((shaped.T_base_ee(q).matrix() - test::mico().T_base_ee(q).matrix()).norm(), 1e-12);
  EXPECT_EQ(finger_joint_for_opening(test::mico(), 0.2), 0.0);  // wider than open: fully open
}

}  // namespace
}  // namespace activemap::hw::grasp
