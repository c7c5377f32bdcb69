// World::push (issue 20, `activemap view`'s right click): a box at rest on the desk pushed
// sideways slides that way, decelerated by friction, and comes to rest again; a push on a
// free body adds exactly its velocity change; kinematic bodies, unknown ids and non-finite
// pushes are errors.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "world_fixtures.hpp"

namespace activemap::physics {
namespace {

using test::at;
using test::box_hull;

TEST(WorldPush, BoxOnTheDeskSlidesAlongThePushAndStopsAgain) {
  World world;
  slam::TablePlane desk;  // z = 0
  world.set_desk(desk);
  const BodyId id = world.add_virtual_body(box_hull({0.02, 0.02, 0.02}), 500.0, at(0.0, 0.0, 0.0205));
  for (int i = 0; i < 120; ++i) world.step(1.0 / 60);  // settle
  const Eigen::Vector3d p0 = world.T_world_body_latest(id).translation();
  ASSERT_LT(world.linear_velocity(id).norm(), 1e-3);
  world.push(id, {0.6, 0.0, 0.0});
  world.step(1.0 / 240);
  EXPECT_GT(world.linear_velocity(id).x(), 0.5);
  for (int i = 0; i < 180; ++i) world.step(1.0 / 60);  // 3 s
  const Eigen::Vector3d moved = world.T_world_body_latest(id).translation() - p0;
  // Sliding with friction 0.6 from 0.6 m/s: v^2 / (2 mu g) = 3.1 cm (tipping aside).
  EXPECT_GT(moved.x(), 0.015);
  EXPECT_LT(moved.x(), 0.06);
  EXPECT_LT(std::abs(moved.y()), 0.005);
  EXPECT_LT(world.linear_velocity(id).norm(), 1e-2);  // at rest again
}

TEST(WorldPush, AddsTheVelocityChangeToAFreeBody) {
  WorldConfig c;
  c.gravity_mps2 = 0.0;
  World world(c);
  const BodyId id = world.add_virtual_body(box_hull({0.02, 0.02, 0.02}), 500.0, at(0.0, 0.0, 1.0));
  world.push(id, {0.1, -0.2, 0.3});
  world.push(id, {0.1, 0.0, 0.0});
  EXPECT_NEAR((world.linear_velocity(id) - Eigen::Vector3d(0.2, -0.2, 0.3)).norm(), 0.0, 1e-9);
  for (int i = 0; i < 120; ++i) world.step(1.0 / 240);  // 0.5 s
  EXPECT_NEAR((world.T_world_body_latest(id).translation() - Eigen::Vector3d(0.1, -0.1, 1.15)).norm(), 0.0, 1e-6);
}

TEST(WorldPush, RefusesKinematicBodiesUnknownIdsAndNonFinitePushes) {
  World world;
  const BodyId fixed = world.add_virtual_body(box_hull({0.02, 0.02, 0.02}), 500.0, at(0.0, 0.0, 0.3), true);
  const BodyId free = world.add_virtual_body(box_hull({0.02, 0.02, 0.02}), 500.0, at(0.2, 0.0, 0.3));
  EXPECT_THROW(world.push(fixed, {1.0, 0.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(world.push(12345, {1.0, 0.0, 0.0}), std::out_of_range);
  EXPECT_THROW(world.push(free, {std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0}), std::invalid_argument);
}

}  // namespace
}  // namespace activemap::physics
