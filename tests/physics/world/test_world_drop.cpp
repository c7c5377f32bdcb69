// Issue 7's collision test: a box dropped 20 cm above a mapped cylinder hits its rim,
// tips off and comes to rest flat on the desk beside it; it never sinks more than 2 mm
// into the cylinder or the desk, and the total energy never grows.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "world_fixtures.hpp"

namespace activemap::physics {
namespace {

constexpr double kG = 9.81;
constexpr double kH = 1.0 / 240;

struct DropResult {
  double deepest_m = 0.0;
  double energy_growth_J = 0.0;  // largest E(t) - min over earlier E
  double drop_energy_J = 0.0;    // m g h of the fall
  bool hit_cylinder = false, hit_desk = false;
  Eigen::Isometry3d T_world_box = Eigen::Isometry3d::Identity();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();
};

DropResult drop_box_on_cylinder(const VirtualBodyShape& box_shape, double box_half_m) {
  // The cylinder: radius 4 cm, 12 cm tall, standing on the desk at the origin.
  const double r = 0.04, hh = 0.06;
  slam::ObjectMap map = test::desk_map();
  map.objects.push_back(test::map_object(7, slam::ObjectShape::cylinder, {0, 0, hh}, {r, r, hh}));
  World world;
  world.sync_map(map);
  // The box's centre 1 cm outside the rim, its bottom 20 cm above the cylinder's top.
  const BodyId box = world.add_virtual_body(box_shape, 600.0, test::at(r + 0.01, 0.0, 2 * hh + 0.2 + box_half_m));
  DropResult out;
  out.drop_energy_J = world.mass_kg(box) * kG * 0.2;
  world.on_contact([&](const Contact& c) {
    EXPECT_LT(c.a, c.b);
    if (c.a == map_body_id(7) || c.b == map_body_id(7)) out.hit_cylinder = true;
    if (c.a == kDeskId) {
      out.hit_desk = true;
      EXPECT_GT(c.normal_world.z(), 0.9);  // from the desk up into the box
    }
  });
  double lowest_energy = world.kinetic_energy_J() + world.potential_energy_J();
  for (int i = 0; i < 240 * 4; ++i) {
    world.step(kH);
    out.deepest_m = std::max(out.deepest_m, world.max_penetration_m());
    const double e = world.kinetic_energy_J() + world.potential_energy_J();
    out.energy_growth_J = std::max(out.energy_growth_J, e - lowest_energy);
    lowest_energy = std::min(lowest_energy, e);
  }
  out.T_world_box = world.T_world_body(box);
  out.velocity = world.linear_velocity(box);
  out.angular_velocity = world.angular_velocity(box);
  return out;
}

void expect_rests_on_desk_beside_cylinder(const DropResult& d, double half) {
  ::testing::Test::RecordProperty("deepest_mm", std::to_string(d.deepest_m * 1e3));
  ::testing::Test::RecordProperty("energy_growth_percent", std::to_string(100 * d.energy_growth_J / d.drop_energy_J));
  EXPECT_TRUE(d.hit_cylinder);
  EXPECT_TRUE(d.hit_desk);
  EXPECT_LT(d.deepest_m, 2e-3);
  EXPECT_LT(d.energy_growth_J, 0.01 * d.drop_energy_J);
  // On the desk: centre one half extent up, one face down (some box axis vertical).
  const Eigen::Vector3d c = d.T_world_box.translation();
  EXPECT_NEAR(c.z(), half, 1.5e-3);
  EXPECT_GT(d.T_world_box.linear().row(2).cwiseAbs().maxCoeff(), 0.999);
  // Beside the cylinder: its footprint outside the cylinder's (radius 4 cm).
  EXPECT_GT(c.head<2>().norm(), 0.04 + half - 1e-3);
  // At rest.
  EXPECT_LT(d.velocity.norm(), 1e-3);
  EXPECT_LT(d.angular_velocity.norm(), 1e-2);
}

TEST(WorldDrop, HullBoxOntoMappedCylinderRestsOnTheDesk) {
  const double half = 0.02;
  const DropResult d = drop_box_on_cylinder(test::box_hull({half, half, half}), half);
  expect_rests_on_desk_beside_cylinder(d, half);
}

TEST(WorldDrop, CompoundBoxOntoMappedCylinderRestsOnTheDesk) {
  const double half = 0.02;
  const DropResult d = drop_box_on_cylinder(test::box_compound({half, half, half}), half);
  expect_rests_on_desk_beside_cylinder(d, half);
}

TEST(WorldDrop, SameDropTwiceGivesTheSamePose) {
  const DropResult a = drop_box_on_cylinder(test::box_hull({0.02, 0.02, 0.02}), 0.02);
  const DropResult b = drop_box_on_cylinder(test::box_hull({0.02, 0.02, 0.02}), 0.02);
  EXPECT_EQ(a.T_world_box.matrix(), b.T_world_box.matrix());
}

}  // namespace
}  // namespace activemap::physics
