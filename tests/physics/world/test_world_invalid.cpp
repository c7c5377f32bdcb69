// Bad input gets a clear exception and leaves the world as it was.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "world_fixtures.hpp"

namespace activemap::physics {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

template <typename F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(WorldInvalid, VirtualBodies) {
  World world;
  const auto cube = test::box_hull({0.02, 0.02, 0.02});
  Eigen::Isometry3d nan_pose = test::at(0, 0, kNaN);
  EXPECT_NE(error_of([&] { world.add_virtual_body(cube, 500, nan_pose); }).find("pose"), std::string::npos);
  Eigen::Isometry3d sheared = test::at(0, 0, 0);
  sheared.linear()(0, 1) = 0.5;
  EXPECT_NE(error_of([&] { world.add_virtual_body(cube, 500, sheared); }).find("rigid"), std::string::npos);
  EXPECT_NE(error_of([&] { world.add_virtual_body(cube, 0.0, test::at(0, 0, 0)); }).find("density"), std::string::npos);
  EXPECT_NE(error_of([&] { world.add_virtual_body(cube, kNaN, test::at(0, 0, 0)); }).find("density"), std::string::npos);
  EXPECT_NE(error_of([&] { world.add_virtual_body(VirtualBodyShape{}, 500, test::at(0, 0, 0)); }).find("empty"),
            std::string::npos);
  VirtualBodyShape flat;  // four points in a plane: no volume
  flat.points_m = {{0, 0, 0}, {0.1, 0, 0}, {0, 0.1, 0}, {0.1, 0.1, 0}};
  EXPECT_NE(error_of([&] { world.add_virtual_body(flat, 500, test::at(0, 0, 0)); }).find("coplanar"), std::string::npos);
  VirtualBodyShape three;
  three.points_m = {{0, 0, 0}, {0.1, 0, 0}, {0, 0.1, 0}};
  EXPECT_NE(error_of([&] { world.add_virtual_body(three, 500, test::at(0, 0, 0)); }).find("at least 4"), std::string::npos);
  VirtualBodyShape nan_point = cube;
  nan_point.points_m[3].x() = kNaN;
  EXPECT_NE(error_of([&] { world.add_virtual_body(nan_point, 500, test::at(0, 0, 0)); }).find("finite"), std::string::npos);
  EXPECT_NE(error_of([&] { world.add_virtual_body(test::box_compound({0.02, 0.0, 0.02}), 500, test::at(0, 0, 0)); })
                .find("half extent"),
            std::string::npos);
  EXPECT_TRUE(world.virtual_bodies().empty());
  EXPECT_THROW(world.remove_body(1), std::out_of_range);
  EXPECT_THROW(world.mass_kg(42), std::out_of_range);
  EXPECT_NE(error_of([&] { world.step(-1.0); }).find("dt"), std::string::npos);
  EXPECT_NE(error_of([&] { world.step(kNaN); }).find("dt"), std::string::npos);
}

TEST(WorldInvalid, MapObjectsAndDesk) {
  World world;
  slam::ObjectMap good = test::desk_map();
  good.objects.push_back(test::map_object(1, slam::ObjectShape::cuboid, {0, 0, 0.05}, {0.05, 0.05, 0.05}));
  world.sync_map(good);
  auto bad_with = [&](auto change) {
    slam::ObjectMap map = good;
    map.objects.push_back(test::map_object(2, slam::ObjectShape::cylinder, {0.2, 0, 0.05}, {0.03, 0.03, 0.05}));
    change(map);
    return error_of([&] { world.sync_map(map); });
  };
  EXPECT_NE(bad_with([](slam::ObjectMap& m) { m.objects[1].centre.x() = kNaN; }).find("not a valid solid"), std::string::npos);
  EXPECT_NE(bad_with([](slam::ObjectMap& m) { m.objects[1].half_extents.z() = 0.0; }).find("not a valid solid"), std::string::npos);
  EXPECT_NE(bad_with([](slam::ObjectMap& m) { m.objects[1].shape = slam::ObjectShape::unknown; }).find("map object 2"),
            std::string::npos);
  EXPECT_NE(bad_with([](slam::ObjectMap& m) { m.objects[1].id = 1; }).find("twice"), std::string::npos);
  EXPECT_NE(bad_with([](slam::ObjectMap& m) { m.objects[1].id = -3; }).find("outside"), std::string::npos);
  EXPECT_NE(bad_with([](slam::ObjectMap& m) { m.table.normal = Eigen::Vector3d::Zero(); }).find("desk"), std::string::npos);
  // None of the bad maps changed the world.
  EXPECT_FALSE(world.has_body(map_body_id(2)));
  EXPECT_TRUE(world.has_body(map_body_id(1)));
  slam::TablePlane nan_desk;
  nan_desk.d = kNaN;
  EXPECT_NE(error_of([&] { world.set_desk(nan_desk); }).find("desk"), std::string::npos);
}

TEST(WorldInvalid, Config) {
  WorldConfig c;
  c.fixed_step_s = 0.0;
  EXPECT_NE(error_of([&] { World w(c); }).find("fixed_step_s"), std::string::npos);
  c = {};
  c.max_substeps = 0;
  EXPECT_NE(error_of([&] { World w(c); }).find("max_substeps"), std::string::npos);
  c = {};
  c.restitution = 1.5;
  EXPECT_NE(error_of([&] { World w(c); }).find("restitution"), std::string::npos);
}

}  // namespace
}  // namespace activemap::physics
