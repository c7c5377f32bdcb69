// The world follows the map: objects added, moved and removed.
#include <gtest/gtest.h>

#include "world_fixtures.hpp"

namespace activemap::physics {
namespace {

constexpr double kH = 1.0 / 240;

void run(World& world, double seconds) {
  for (int i = 0; i < static_cast<int>(seconds / kH); ++i) world.step(kH);
}

TEST(WorldSyncMap, AddsMovesAndRemovesStaticObjects) {
  slam::ObjectMap map = test::desk_map();
  // A 10 cm tall block; a small box will rest on it.
  map.objects.push_back(test::map_object(3, slam::ObjectShape::cuboid, {0, 0, 0.05}, {0.05, 0.05, 0.05}));
  map.objects.push_back(test::map_object(4, slam::ObjectShape::cylinder, {0.3, 0, 0.04}, {0.03, 0.03, 0.04}));
  World world;
  world.sync_map(map);
  EXPECT_TRUE(world.has_body(kDeskId));
  EXPECT_TRUE(world.has_body(map_body_id(3)));
  EXPECT_TRUE(world.has_body(map_body_id(4)));
  EXPECT_NEAR((world.T_world_body(map_body_id(4)).translation() - Eigen::Vector3d(0.3, 0, 0.04)).norm(), 0, 1e-12);
  EXPECT_NEAR(world.volume_m3(map_body_id(4)), M_PI * 0.03 * 0.03 * 0.08, 1e-9);

  const BodyId box = world.add_virtual_body(test::box_hull({0.02, 0.02, 0.02}), 500.0, test::at(0, 0, 0.125));
  run(world, 2.5);  // long enough for Bullet to put it to sleep
  EXPECT_NEAR(world.T_world_body(box).translation().z(), 0.12, 2e-3);

  // Moved: the cylinder goes to y = 0.2, turned; the world follows.
  map.objects[1].centre = {0.3, 0.2, 0.04};
  map.objects[1].rpy = {0, 0, 0.5};
  world.sync_map(map);
  const Eigen::Isometry3d T = world.T_world_body(map_body_id(4));
  EXPECT_NEAR((T.translation() - Eigen::Vector3d(0.3, 0.2, 0.04)).norm(), 0, 1e-12);
  EXPECT_NEAR(Eigen::AngleAxisd(T.linear()).angle(), 0.5, 1e-12);

  // Removed: the block under the box goes; the box falls to the desk.
  map.objects.erase(map.objects.begin());
  world.sync_map(map);
  EXPECT_FALSE(world.has_body(map_body_id(3)));
  EXPECT_TRUE(world.has_body(map_body_id(4)));
  run(world, 1.0);
  EXPECT_NEAR(world.T_world_body(box).translation().z(), 0.02, 2e-3);

  // Added back (new id, taller): it appears; a box dropped on it rests on its top.
  map.objects.push_back(test::map_object(9, slam::ObjectShape::cuboid, {-0.3, 0, 0.1}, {0.05, 0.05, 0.1}));
  world.sync_map(map);
  const BodyId on_top = world.add_virtual_body(test::box_hull({0.02, 0.02, 0.02}), 500.0, test::at(-0.3, 0, 0.25));
  run(world, 1.5);
  EXPECT_NEAR(world.T_world_body(on_top).translation().z(), 0.22, 2e-3);
}

TEST(WorldSyncMap, ResizedObjectPushesItsNeighbourUp) {
  slam::ObjectMap map = test::desk_map();
  map.objects.push_back(test::map_object(1, slam::ObjectShape::cuboid, {0, 0, 0.02}, {0.05, 0.05, 0.02}));
  World world;
  world.sync_map(map);
  const BodyId box = world.add_virtual_body(test::box_hull({0.02, 0.02, 0.02}), 500.0, test::at(0, 0, 0.065));
  run(world, 1.0);
  EXPECT_NEAR(world.T_world_body(box).translation().z(), 0.06, 2e-3);
  // The map refines the block 1 cm taller: the box ends up on the new top.
  map.objects[0].centre.z() = 0.025;
  map.objects[0].half_extents.z() = 0.025;
  world.sync_map(map);
  run(world, 1.0);
  EXPECT_NEAR(world.T_world_body(box).translation().z(), 0.07, 2e-3);
}

TEST(WorldSyncMap, UnchangedMapKeepsContacts) {
  slam::ObjectMap map = test::desk_map();
  World world;
  world.sync_map(map);
  const BodyId box = world.add_virtual_body(test::box_hull({0.02, 0.02, 0.02}), 500.0, test::at(0, 0, 0.02));
  int new_contacts = 0;
  world.on_contact([&](const Contact& c) { new_contacts += c.is_new ? 1 : 0; });
  run(world, 0.5);
  const int before = new_contacts;
  world.sync_map(map);  // the same map again: nothing rebuilt
  run(world, 0.5);
  EXPECT_EQ(new_contacts, before);
  EXPECT_GE(before, 1);
  EXPECT_NEAR(world.T_world_body(box).translation().z(), 0.02, 1e-3);
}

}  // namespace
}  // namespace activemap::physics
