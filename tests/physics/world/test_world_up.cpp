// A world whose up is not +z (a recorded camera's world, up = the table's normal): free
// fall along -up, rest on a desk plane of that normal, the energies along up, bad up.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "world_fixtures.hpp"

namespace activemap::physics {
namespace {

using test::at;
using test::box_hull;

constexpr double kG = 9.81;
constexpr double kH = 1.0 / 240;

// Up tilted 60 deg from +z (about the x axis, then yawed): nothing about it is "z up".
Eigen::Vector3d tilted_up() {
  return (Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(60.0 * M_PI / 180.0, Eigen::Vector3d::UnitX()) *
          Eigen::Vector3d::UnitZ())
      .normalized();
}

TEST(WorldUp, FreeFallIsAlongMinusUp) {
  WorldConfig c;
  const Eigen::Vector3d up = tilted_up();
  c.up_world = 3.0 * up;  // any length
  World world(c);
  const Eigen::Vector3d p0(0.2, -0.1, 0.5);
  const BodyId id =
      world.add_virtual_body(box_hull({0.02, 0.02, 0.02}), 500.0, at(p0.x(), p0.y(), p0.z()));
  const double E0 = world.potential_energy_J();
  for (int i = 0; i < 96; ++i)
    world.step(kH);  // 0.4 s: 0.79 m, less than fall_depth_m below up . x = 0
  const Eigen::Vector3d moved = world.T_world_body_latest(id).translation() - p0;
  // Semi-implicit Euler at h: the drop after N steps is g h^2 N (N + 1) / 2.
  const double expected = kG * kH * kH * 96 * 97 / 2;
  EXPECT_NEAR(moved.dot(-up), expected, 1e-6);
  EXPECT_NEAR((moved - moved.dot(up) * up).norm(), 0.0, 1e-9);  // nothing sideways
  EXPECT_NEAR((world.linear_velocity(id) - (-kG * 96 * kH) * up).norm(), 0.0, 1e-6);
  // Energy: the potential falls by m g (drop along up); kinetic rises by about as much.
  EXPECT_NEAR(E0 - world.potential_energy_J(), world.mass_kg(id) * kG * expected, 1e-9);
  EXPECT_NEAR(world.kinetic_energy_J(), E0 - world.potential_energy_J(),
              0.02 * world.kinetic_energy_J());
}

TEST(WorldUp, BoxDroppedComesToRestOnTheTiltedDesk) {
  WorldConfig c;
  const Eigen::Vector3d up = tilted_up();
  c.up_world = up;
  World world(c);
  slam::TablePlane table;
  table.normal = up;
  table.d = -0.3;  // the plane up . x = 0.3
  world.set_desk(table);
  // A 4 x 4 x 2 cm box, upright along up, 10 cm above a point of the plane.
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), up).toRotationMatrix();
  const Eigen::Vector3d on_plane =
      Eigen::Vector3d(0.1, 0.2, -0.1) - (up.dot(Eigen::Vector3d(0.1, 0.2, -0.1)) - 0.3) * up;
  T.translation() = on_plane + 0.11 * up;
  const BodyId id = world.add_virtual_body(box_hull({0.02, 0.02, 0.01}), 500.0, T);
  for (int i = 0; i < 480; ++i) world.step(kH);
  const Eigen::Isometry3d E = world.T_world_body_latest(id);
  EXPECT_NEAR(table.height_at(E.translation()), 0.01, 1.5e-3);  // its centre 1 cm above the plane
  EXPECT_NEAR((E.translation() - on_plane).dot(up), 0.01, 1.5e-3);
  EXPECT_NEAR((E.translation() - on_plane - 0.01 * up).norm(), 0.0,
              3e-3);                                                   // straight down, no sliding
  EXPECT_GT(E.linear().col(2).dot(up), std::cos(2.0 * M_PI / 180.0));  // still upright
  EXPECT_LT(world.linear_velocity(id).norm(), 0.01);
  // Not a body removed as fallen: "down" is measured along up, not z.
  EXPECT_TRUE(world.has_body(id));
}

TEST(WorldUp, BadUpIsRejected) {
  WorldConfig c;
  c.up_world = Eigen::Vector3d::Zero();
  EXPECT_THROW(World{c}, std::invalid_argument);
  c.up_world = Eigen::Vector3d(0, std::numeric_limits<double>::quiet_NaN(), 1);
  EXPECT_THROW(World{c}, std::invalid_argument);
}

}  // namespace
}  // namespace activemap::physics
