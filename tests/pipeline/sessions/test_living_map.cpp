// The living map's belief about the object in the hand, on a case whose answer is known: the
// object stays where the map has it during the approach and the closing, moves rigidly with
// the hand once the hand rises from the grasp, and is let go at the placement.
#include <gtest/gtest.h>

#include <numbers>

#include "activemap/pipeline/default_assets.hpp"
#include "activemap/pipeline/living_map.hpp"

namespace activemap::pipeline {
namespace {

slam::Isometry3 hand_at(const Eigen::Vector3d& p, double yaw = 0.0) {
  slam::Isometry3 T = slam::Isometry3::Identity();
  // z (approach) down, then a turn about the world z.
  T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
               Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()).toRotationMatrix();
  T.translation() = p;
  return T;
}

TEST(LivingMap, TheHeldObjectFollowsTheHandFromTheLiftUntilItIsPlaced) {
  auto shapes = default_shape_table();
  ASSERT_TRUE(shapes.ok()) << shapes.why();
  MapBuilder builder(std::move(*shapes), MapBuilderOptions{});
  LivingMap living(builder);
  slam::MapObject box;
  box.id = 4;
  box.class_name = "block";
  box.shape = slam::ObjectShape::cuboid;
  box.centre = {0.4, 0.0, 0.03};
  box.half_extents = {0.03, 0.03, 0.03};
  const slam::Isometry3 grasp = hand_at({0.4, 0.0, 0.05});
  living.set_hand(hand_at({0.4, 0.0, 0.20}));  // the pre-grasp, above the grasp
  living.on_event({ManipulationEvent::Kind::grasp_started, box.id, box, grasp});
  EXPECT_FALSE(living.held()) << "above the grasp before reaching it: the approach";
  living.set_hand(hand_at({0.4, 0.0, 0.10}));
  EXPECT_FALSE(living.held());
  living.set_hand(grasp);
  EXPECT_FALSE(living.held()) << "at the grasp: closing";
  living.set_hand(hand_at({0.4, 0.0, 0.052}));
  EXPECT_FALSE(living.held()) << "2 mm up is not yet a lift";
  living.set_hand(hand_at({0.4, 0.0, 0.06}));
  ASSERT_TRUE(living.held());
  EXPECT_LT((living.held()->centre - Eigen::Vector3d(0.4, 0.0, 0.04)).norm(), 1e-9);
  // Carried 10 cm along y, turned by 30 deg about the vertical: the box turns with the hand
  // about the hand's axis, which passes through the box's centre.
  living.set_hand(hand_at({0.4, 0.1, 0.15}, std::numbers::pi / 6));
  ASSERT_TRUE(living.held());
  EXPECT_LT((living.held()->centre - Eigen::Vector3d(0.4, 0.1, 0.13)).norm(), 1e-9);
  EXPECT_NEAR(living.held()->rpy.z(), std::numbers::pi / 6, 1e-9);
  const slam::ObjectMap now = living.map();
  ASSERT_EQ(now.objects.size(), 1u);
  EXPECT_EQ(now.objects[0].id, box.id);
  slam::MapObject placed = box;
  placed.centre = {0.4, 0.1, 0.03};
  living.on_event({ManipulationEvent::Kind::placed, box.id, placed, {}});
  EXPECT_FALSE(living.held());
  EXPECT_EQ(living.placed_ids(), std::vector<int>{box.id});
}

TEST(LivingMap, AFailedGraspLeavesNothingInTheHand) {
  auto shapes = default_shape_table();
  ASSERT_TRUE(shapes.ok());
  MapBuilder builder(std::move(*shapes), MapBuilderOptions{});
  LivingMap living(builder);
  slam::MapObject can;
  can.id = 2;
  can.centre = {0.45, 0.1, 0.06};
  can.half_extents = {0.033, 0.033, 0.06};
  const slam::Isometry3 grasp = hand_at({0.45, 0.1, 0.1});
  living.on_event({ManipulationEvent::Kind::grasp_started, can.id, can, grasp});
  living.set_hand(grasp);
  living.set_hand(hand_at({0.45, 0.1, 0.2}));
  ASSERT_TRUE(living.held());
  living.on_event({ManipulationEvent::Kind::grasp_failed, can.id, can, {}});
  EXPECT_FALSE(living.held());
  EXPECT_TRUE(living.map().objects.empty());
}

}  // namespace
}  // namespace activemap::pipeline
