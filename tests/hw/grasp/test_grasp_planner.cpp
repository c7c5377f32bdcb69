// The grasp planner on hand-made maps with known answers: a box's grasp is centred on it
// and closes across its narrow side; cylinders close across the diameter; an object out of
// the arm's reach and one wider than the gripper come back with a reason.
#include <gtest/gtest.h>

#include <cmath>

#include "activemap/hw/grasp/grasp_planner.hpp"
#include "grasp_test_util.hpp"

namespace activemap::hw::grasp {
namespace {

using slam::ObjectShape;

slam::ObjectMap map_of(std::vector<slam::MapObject> objects) {
  slam::ObjectMap m;
  m.objects = std::move(objects);
  return m;
}

// The point midway between the pads at the grasp (world).
Eigen::Vector3d pad_centre(const GraspCandidate& c, const GripperGeometry& g) {
  return c.T_world_ee_grasp * Eigen::Vector3d(0.0, g.pad_centre_y_m, g.pad_front_z_m - 0.5 * g.pad_length_m);
}

TEST(GraspPlanner, BoxGraspIsCentredAndAcrossTheNarrowSide) {
  // 5 cm along its own x, 9 cm along y, 6 cm tall, turned 30 deg: the fingers must close
  // along the box's x axis, (cos 30, sin 30), at its centre.
  const double yaw = 30 * test::kDeg;
  const auto box = test::standing(1, "block", ObjectShape::cuboid, 0.40, 0.10, yaw, {0.05, 0.09, 0.06});
  GraspPlanner& planner = test::planner();
  const GraspPlan plan = planner.plan(map_of({box}), 0, test::mico().home());
  ASSERT_TRUE(plan.ok) << plan.why;
  const GraspCandidate& c = plan.chosen();
  EXPECT_EQ(c.kind, GraspKind::kTopPinch);
  const Eigen::Vector3d closing = c.T_world_ee_grasp.linear().col(0);
  const Eigen::Vector3d approach = c.T_world_ee_grasp.linear().col(2);
  EXPECT_GT(std::abs(closing.dot(Eigen::Vector3d(std::cos(yaw), std::sin(yaw), 0))), 0.9999);
  EXPECT_GT(approach.dot(Eigen::Vector3d(0, 0, -1)), 0.9999);
  const Eigen::Vector3d mid = pad_centre(c, planner.gripper());
  EXPECT_NEAR(mid.x(), 0.40, 1e-6);
  EXPECT_NEAR(mid.y(), 0.10, 1e-6);
  // The fingertips 3.5 cm below the top (6 cm; the deep grip comes first): at 2.5 cm.
  const Eigen::Vector3d tip = c.T_world_ee_grasp * Eigen::Vector3d(0, 0, c.pad_front_z_m);
  EXPECT_NEAR(tip.z(), 0.025, 1e-6);
  EXPECT_NEAR(c.width_m, 0.05, 1e-9);
  EXPECT_NEAR(c.margin_m, 0.5 * (planner.gripper().max_opening_m - 0.05), 1e-9);
  // Pre-grasp 10 cm straight above, lift 10 cm above the grasp.
  const Eigen::Vector3d up = c.T_world_ee_pregrasp.translation() - c.T_world_ee_grasp.translation();
  EXPECT_NEAR((up - Eigen::Vector3d(0, 0, 0.10)).norm(), 0.0, 1e-9);
  // The joints found really put the hand there (FK of the planned joints).
  EXPECT_LT((test::mico().T_world_ee(c.q_grasp).translation() - c.T_world_ee_grasp.translation()).norm(), 1e-3);
  EXPECT_LT((test::mico().T_world_ee(c.q_pregrasp).translation() - c.T_world_ee_pregrasp.translation()).norm(), 1e-3);
  ASSERT_FALSE(c.approach.empty());
  EXPECT_LT(test::mico().distance(c.approach.q.back(), c.q_pregrasp), 1e-9);
}

TEST(GraspPlanner, CylinderTopPinchClosesAcrossTheDiameter) {
  const auto can = test::standing(2, "can", ObjectShape::cylinder, 0.45, -0.10, 0.0, {0.066, 0.066, 0.12});
  GraspPlanner& planner = test::planner();
  const GraspPlan plan = planner.plan(map_of({can}), 0, test::mico().home());
  ASSERT_TRUE(plan.ok) << plan.why;
  const GraspCandidate& c = plan.chosen();
  EXPECT_EQ(c.kind, GraspKind::kTopPinch);
  EXPECT_NEAR(c.width_m, 0.066, 1e-9);
  const Eigen::Vector3d mid = pad_centre(c, planner.gripper());
  EXPECT_NEAR(std::hypot(mid.x() - 0.45, mid.y() + 0.10), 0.0, 1e-6);
  // Side candidates exist: first 5 at 60 % of the height (7.2 cm) with a horizontal
  // approach, then the same pitched 25 deg down, then both at 80 % (9.6 cm).
  std::vector<const GraspCandidate*> sides;
  for (const auto& k : plan.candidates)
    if (k.kind == GraspKind::kSide) sides.push_back(&k);
  ASSERT_EQ(sides.size(), 20u);
  for (size_t i = 0; i < sides.size(); ++i) {
    const bool pitched = (i / 5) % 2 == 1;
    const double approach_z = sides[i]->T_world_ee_grasp.linear().col(2).z();
    EXPECT_NEAR(approach_z, pitched ? -std::sin(25 * test::kDeg) : 0.0, 1e-9) << i;
    EXPECT_NEAR(sides[i]->tilt_rad, pitched ? 25 * test::kDeg : 0.0, 1e-9) << i;
    // The pads on the axis at that height when level; a pitched hand's pads sit within 1.5 cm.
    EXPECT_NEAR(pad_centre(*sides[i], planner.gripper()).z(), i < 10 ? 0.072 : 0.096, pitched ? 0.015 : 1e-6) << i;
  }
}

TEST(GraspPlanner, NeighbourClearanceRanksTheClosingDirection) {
  // A can with a box 12 cm away along world y: the fingers should close along world x,
  // away from the box (the clearance along y would be small).
  const auto can = test::standing(1, "can", ObjectShape::cylinder, 0.45, 0.0, 0.0, {0.06, 0.06, 0.10});
  const auto wall = test::standing(2, "box", ObjectShape::cuboid, 0.45, 0.13, 0.0, {0.20, 0.04, 0.05});
  GraspPlanner& planner = test::planner();
  const GraspPlan plan = planner.plan(map_of({can, wall}), 0, test::mico().home());
  ASSERT_TRUE(plan.ok) << plan.why;
  const Eigen::Vector3d closing = plan.chosen().T_world_ee_grasp.linear().col(0);
  EXPECT_GT(std::abs(closing.x()), 0.9);
  EXPECT_GT(plan.chosen().clearance_m, 0.05);
}

TEST(GraspPlanner, UnreachableObjectGivesAReason) {
  const auto far = test::standing(1, "block", ObjectShape::cuboid, 1.30, 0.0, 0.0, {0.05, 0.05, 0.05});
  GraspPlanner& planner = test::planner();
  const GraspPlan plan = planner.plan(map_of({far}), 0, test::mico().home());
  EXPECT_FALSE(plan.ok);
  EXPECT_NE(plan.why.find("unreachable"), std::string::npos) << plan.why;
}

TEST(GraspPlanner, ObjectWiderThanTheGripperIsRejected) {
  const auto bowl = test::standing(1, "bowl", ObjectShape::cylinder, 0.40, 0.0, 0.0, {0.15, 0.15, 0.06});
  const auto book = test::standing(2, "book", ObjectShape::cuboid, 0.40, 0.2, 0.4, {0.15, 0.21, 0.03});
  GraspPlanner& planner = test::planner();
  for (size_t i : {0u, 1u}) {
    const GraspPlan plan = planner.plan(map_of({bowl, book}), i, test::mico().home());
    EXPECT_FALSE(plan.ok);
    EXPECT_NE(plan.why.find("too wide"), std::string::npos) << plan.why;
    EXPECT_NE(plan.why.find("15.0 cm"), std::string::npos) << plan.why;
  }
}

TEST(GraspPlanner, BlockedByNeighboursOnBothSides) {
  // A thin box between two tall ones 3 cm away on both sides of its narrow axis: the open
  // fingers (12 cm apart) cannot go down.
  const auto mid = test::standing(1, "box", ObjectShape::cuboid, 0.45, 0.0, 0.0, {0.04, 0.10, 0.10});
  const auto left = test::standing(2, "box", ObjectShape::cuboid, 0.40, 0.0, 0.0, {0.04, 0.20, 0.15});
  const auto right = test::standing(3, "box", ObjectShape::cuboid, 0.50, 0.0, 0.0, {0.04, 0.20, 0.15});
  GraspPlanner& planner = test::planner();
  const GraspPlan plan = planner.plan(map_of({mid, left, right}), 0, test::mico().home());
  EXPECT_FALSE(plan.ok);
  EXPECT_NE(plan.why.find("collision"), std::string::npos) << plan.why;
}

TEST(GraspPlanner, SquareBoxIsTriedAcrossEitherSideALongBoxAcrossItsNarrowSideOnly) {
  // A 5 x 5.5 cm box (square up to the map's error): both horizontal axes close; a 5 x 7 cm
  // box: only its 5 cm side. Either way the vertical pinches close level.
  GraspPlanner& planner = test::planner();
  for (double wide : {0.055, 0.07}) {
    const auto box = test::standing(1, "block", ObjectShape::cuboid, 0.40, 0.0, 0.0, {0.05, wide, 0.05});
    bool across_x = false, across_y = false;
    for (const auto& c : planner.candidate_poses(box, 0.0)) {
      if (c.tilt_rad > 1e-6) continue;
      const Eigen::Vector3d closing = c.T_world_ee_grasp.linear().col(0);
      if (std::abs(closing.x()) > 0.95) across_x = true;
      if (std::abs(closing.y()) > 0.95) across_y = true;
      EXPECT_NEAR(c.width_m, std::abs(closing.y()) > 0.95 ? wide : 0.05, 1e-9);
    }
    EXPECT_TRUE(across_x) << wide;
    EXPECT_EQ(across_y, wide < 0.06) << wide;
  }
}

TEST(GraspPlanner, FarBlockIsReachedWithTheHandLeaningOutward) {
  // 63 cm from the base (scene4's block1): no straight-down pinch reaches it, a level pinch
  // leaning outward does (the lean square to the closing axis).
  const auto block = test::standing(1, "block", ObjectShape::cuboid, 0.627, -0.049, 20 * test::kDeg, {0.05, 0.05, 0.05});
  GraspPlanner& planner = test::planner();
  const GraspPlan plan = planner.plan(map_of({block}), 0, test::mico().home());
  ASSERT_TRUE(plan.ok) << plan.why;
  const GraspCandidate& c = plan.chosen();
  EXPECT_GE(c.tilt_rad, 39 * test::kDeg);
  const Eigen::Vector3d approach = c.T_world_ee_grasp.linear().col(2);
  EXPECT_GT(approach.head<2>().dot(Eigen::Vector2d(0.627, -0.049).normalized()), 0.0);  // leaning away from the base
  EXPECT_LT(std::abs(c.T_world_ee_grasp.linear()(2, 0)), std::sin(10 * test::kDeg));  // the pinch about level
  for (const auto& k : plan.candidates)
    if (k.kind == GraspKind::kTopPinch && k.tilt_rad < 1e-6 && !k.why.empty()) {
      EXPECT_NE(k.why.find("unreachable"), std::string::npos) << k.why;
    }
}

TEST(GraspPlanner, TallBottleBetweenNeighboursIsPickedFromAbove) {
  // Scene7's bottle: 22 cm tall, a tall box 1 cm to one side; its pre-grasp 10 cm above the
  // top is at the edge of the MICO's workspace (the straight line up from the grasp needs
  // the step-by-step IK; 1 deg of IK tolerance missed it).
  const auto bottle = test::standing(2, "bottle", ObjectShape::cylinder, 0.42, 0.08, 0.0, {0.07, 0.07, 0.22});
  const auto box = test::standing(1, "box", ObjectShape::cuboid, 0.42, 0.0, 0.0, {0.16, 0.07, 0.22});
  GraspPlanner& planner = test::planner();
  const GraspPlan plan = planner.plan(map_of({box, bottle}), 1, test::mico().home());
  ASSERT_TRUE(plan.ok) << plan.why;
  const GraspCandidate& c = plan.chosen();
  EXPECT_EQ(c.kind, GraspKind::kTopPinch);
  // The fingers close along world x, away from the box.
  EXPECT_GT(std::abs(c.T_world_ee_grasp.linear()(0, 0)), 0.95);
  EXPECT_LT((test::mico().T_world_ee(c.q_pregrasp).translation() - c.T_world_ee_pregrasp.translation()).norm(), 0.002);
}

TEST(GraspPlanner, FarMugBehindALowBookIsTakenByAHigherSideGrasp) {
  // Scene4's mug1, 63 cm from the base, with the flat book (3 cm) between it and the arm:
  // the level side grasp at 60 % of its height brings the forearm down onto the book; a
  // side grasp higher up (80 %) or pitched down clears it.
  const auto mug = test::standing(1, "mug", ObjectShape::cylinder, 0.576, -0.26, 0.0, {0.09, 0.09, 0.095});
  const auto book = test::standing(2, "book", ObjectShape::cuboid, 0.356, -0.183, 45 * test::kDeg, {0.15, 0.21, 0.03});
  GraspPlanner& planner = test::planner();
  const GraspPlan plan = planner.plan(map_of({mug, book}), 0, test::mico().home());
  ASSERT_TRUE(plan.ok) << plan.why;
  const GraspCandidate& c = plan.chosen();
  ASSERT_EQ(c.kind, GraspKind::kSide);
  const double pad_z = pad_centre(c, test::mico_gripper()).z();
  const bool higher = pad_z > 0.7 * 0.095, pitched = c.tilt_rad > 10 * test::kDeg;
  EXPECT_TRUE(higher || pitched) << "pads at " << pad_z << " m, pitch " << c.tilt_rad;
  // The level ones at 60 % were tried and failed.
  int level_60 = 0;
  for (const auto& k : plan.candidates)
    if (k.kind == GraspKind::kSide && k.tilt_rad < 1e-9 && std::abs(pad_centre(k, test::mico_gripper()).z() - 0.057) < 0.003 &&
        !k.why.empty())
      ++level_60;
  EXPECT_GT(level_60, 0);
}

TEST(GraspPlanner, BadTargetIndexThrows) {
  GraspPlanner& planner = test::planner();
  EXPECT_THROW(planner.plan(slam::ObjectMap{}, 0, test::mico().home()), std::out_of_range);
}

}  // namespace
}  // namespace activemap::hw::grasp
