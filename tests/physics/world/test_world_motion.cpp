// Free fall, rest, kinematic bodies, mass, stepping and interpolation.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>

#include "world_fixtures.hpp"

namespace activemap::physics {
namespace {

using test::at;
using test::box_hull;

constexpr double kG = 9.81;
constexpr double kH = 1.0 / 240;

TEST(WorldMotion, MassAndVolumeFromDensity) {
  World world;
  const BodyId hull = world.add_virtual_body(box_hull({0.05, 0.02, 0.01}), 500.0, at(0, 0, 1));
  EXPECT_NEAR(world.volume_m3(hull), 0.1 * 0.04 * 0.02, 1e-12);
  EXPECT_NEAR(world.mass_kg(hull), 500.0 * 0.1 * 0.04 * 0.02, 1e-12);
  // An L of two boxes: 2 cubes (1 cm half) at x = 0 and x = 2 cm, plus one at y = 2 cm.
  VirtualBodyShape l;
  const Eigen::Vector3d h(0.01, 0.01, 0.01);
  l.boxes = {{at(0, 0, 0), h}, {at(0.02, 0, 0), h}, {at(0, 0.02, 0), h}};
  const BodyId lid = world.add_virtual_body(l, 1000.0, at(1, 1, 1));
  EXPECT_NEAR(world.mass_kg(lid), 3 * 1000.0 * 8e-6, 1e-12);
  EXPECT_NEAR((world.centre_of_mass_world(lid) - Eigen::Vector3d(1 + 0.02 / 3, 1 + 0.02 / 3, 1)).norm(), 0.0, 1e-12);
  // The model frame comes back unchanged before any step.
  EXPECT_NEAR((world.T_world_body(lid).matrix() - at(1, 1, 1).matrix()).norm(), 0.0, 1e-12);
  EXPECT_EQ(world.virtual_bodies(), (std::vector<BodyId>{1, 2}));
}

TEST(WorldMotion, OffCentreCompoundKeepsItsModelPose) {
  // The L of three 2 cm cubes, its model origin at one cube's centre (not the centre of
  // mass), laid flat on the desk turned by 30 deg: the model pose comes back exactly and
  // it stays where it lies.
  VirtualBodyShape l;
  const Eigen::Vector3d h(0.01, 0.01, 0.01);
  l.boxes = {{at(0, 0, 0), h}, {at(0.02, 0, 0), h}, {at(0, 0.02, 0), h}};
  World world;
  world.set_desk(test::desk_map().table);
  Eigen::Isometry3d T = at(0.1, 0.2, 0.01);
  T.linear() = Eigen::AngleAxisd(M_PI / 6, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const BodyId id = world.add_virtual_body(l, 800.0, T);
  EXPECT_NEAR((world.T_world_body(id).matrix() - T.matrix()).norm(), 0.0, 1e-12);
  for (int i = 0; i < 480; ++i) world.step(kH);
  EXPECT_NEAR((world.T_world_body(id).matrix() - T.matrix()).norm(), 0.0, 2e-3);
}

TEST(WorldMotion, HullOfManyPointsIgnoresInteriorPoints) {
  // A 32-gon prism (r 3 cm, 10 cm tall) around (0.01, 0, 0.05) in its model frame, plus
  // points inside it (a mesh's interior vertices): the hull is the prism.
  VirtualBodyShape prism;
  const int n = 32;
  const double r = 0.03, hh = 0.05;
  const Eigen::Vector3d c(0.01, 0, 0.05);
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n;
    for (double z : {-hh, hh}) prism.points_m.push_back(c + Eigen::Vector3d(r * std::cos(a), r * std::sin(a), z));
    prism.points_m.push_back(c + 0.5 * Eigen::Vector3d(r * std::cos(3 * a), r * std::sin(a), hh * std::cos(a)));
  }
  World world;
  world.set_desk(test::desk_map().table);
  Eigen::Isometry3d T = at(0.2, 0.1, 0.0);
  T.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const BodyId id = world.add_virtual_body(prism, 900.0, T);
  const double volume = 0.5 * n * r * r * std::sin(2 * M_PI / n) * 2 * hh;
  EXPECT_NEAR(world.volume_m3(id), volume, 1e-12);
  EXPECT_NEAR(world.mass_kg(id), 900.0 * volume, 1e-9);
  EXPECT_NEAR((world.centre_of_mass_world(id) - T * c).norm(), 0.0, 1e-12);
  // Standing on its end face on the desk, it stays there.
  for (int i = 0; i < 240; ++i) world.step(kH);
  EXPECT_NEAR((world.centre_of_mass_world(id) - T * c).norm(), 0.0, 1e-3);
}

TEST(WorldMotion, FreeFallMatchesHalfGTSquared) {
  World world;
  world.set_desk(test::desk_map().table);
  const double z0 = 1.0;
  const BodyId id = world.add_virtual_body(box_hull({0.02, 0.02, 0.02}), 800.0, at(0.1, 0.2, z0));
  bool touched = false;
  world.on_contact([&](const Contact&) { touched = true; });
  const int n = 96;  // 0.4 s: falls 0.785 m, still 0.2 m above the desk
  for (int i = 1; i <= n; ++i) {
    world.step(kH);
    const double t = i * kH;
    const double fallen = z0 - world.T_world_body_latest(id).translation().z();
    // Newton: g t^2 / 2. Bullet integrates semi-implicit Euler (v += g h; x += v h), which
    // falls g h^2 i (i + 1) / 2: ahead of the exact curve by g h t / 2 (< 2.1 mm here).
    EXPECT_NEAR(fallen, 0.5 * kG * t * t, 0.5 * kG * kH * t + 1e-9);
    EXPECT_NEAR(fallen, 0.5 * kG * kH * kH * i * (i + 1), 1e-9);
    EXPECT_NEAR(world.linear_velocity(id).z(), -kG * t, 1e-9);
  }
  EXPECT_FALSE(touched);
  EXPECT_NEAR(world.time_s(), n * kH, 1e-12);
  // Sideways it did not move, nor turn.
  const Eigen::Isometry3d T = world.T_world_body(id);
  EXPECT_NEAR(T.translation().x(), 0.1, 1e-12);
  EXPECT_NEAR(T.translation().y(), 0.2, 1e-12);
  EXPECT_NEAR((T.linear() - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-12);
}

TEST(WorldMotion, BoxOnTheDeskStaysPut) {
  World world;
  world.set_desk(test::desk_map().table);
  const Eigen::Isometry3d start = at(0.3, -0.1, 0.03);  // 6 cm cube, touching the desk
  const BodyId id = world.add_virtual_body(box_hull({0.03, 0.03, 0.03}), 700.0, start);
  double deepest = 0.0;
  for (int i = 0; i < 480; ++i) {
    world.step(kH);
    deepest = std::max(deepest, world.max_penetration_m());
  }
  const Eigen::Isometry3d T = world.T_world_body(id);
  EXPECT_NEAR((T.translation() - start.translation()).norm(), 0.0, 1e-3);
  EXPECT_LT(Eigen::AngleAxisd(T.linear()).angle(), 0.2 * M_PI / 180);
  EXPECT_LT(world.linear_velocity(id).norm(), 1e-3);
  EXPECT_LT(deepest, 2e-3);
}

TEST(WorldMotion, DeskAtTableHeightAndTilted) {
  // A desk 0.7 m up (n = z, d = -0.7): a box dropped on it rests 2 cm above it.
  World world;
  slam::TablePlane high;
  high.d = -0.7;
  world.set_desk(high);
  const BodyId box = world.add_virtual_body(box_hull({0.02, 0.02, 0.02}), 500.0, at(0.1, 0, 0.8));
  for (int i = 0; i < 480; ++i) world.step(kH);
  EXPECT_NEAR(world.T_world_body(box).translation().z(), 0.72, 1e-3);
  EXPECT_NEAR(world.T_world_body(kDeskId).translation().z(), 0.7, 1e-12);

  // Tilted 10 deg about y (the map's plane fit is not exactly level): with friction 0.6 >
  // tan 10 deg a box set on it stays; without friction it slides down the slope (the plane
  // z = -tan(tilt) x falls towards +x).
  const double tilt = 10 * M_PI / 180;
  slam::TablePlane slope;
  slope.normal = Eigen::Vector3d(std::sin(tilt), 0, std::cos(tilt));
  slope.d = 0.0;
  Eigen::Isometry3d on_slope = Eigen::Isometry3d::Identity();
  on_slope.linear() = Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitY()).toRotationMatrix();
  on_slope.translation() = 0.02 * slope.normal;  // a 4 cm cube, face down on the plane
  for (double friction : {0.6, 0.0}) {
    WorldConfig config;
    config.desk_friction = friction;
    World w(config);
    w.set_desk(slope);
    const BodyId id = w.add_virtual_body(box_hull({0.02, 0.02, 0.02}), 500.0, on_slope);
    for (int i = 0; i < 240; ++i) w.step(kH);
    const Eigen::Vector3d moved = w.T_world_body(id).translation() - on_slope.translation();
    if (friction > 0) {
      EXPECT_LT(moved.norm(), 1e-3);
    } else {
      // Frictionless: a = g sin(tilt) along the slope; after 1 s about g sin / 2 = 0.85 m.
      EXPECT_NEAR(moved.norm(), 0.5 * kG * std::sin(tilt) * 1.0, 0.02);
      EXPECT_GT(moved.x(), 0.0);
      EXPECT_NEAR(slope.height_at(w.T_world_body(id).translation()), 0.02, 1e-3);
    }
  }
}

TEST(WorldMotion, KinematicBodyDoesNotMoveAndHoldsOthers) {
  World world;
  world.set_desk(test::desk_map().table);
  // A kinematic slab 10 cm above the desk; a box dropped onto it stays on it.
  const Eigen::Isometry3d slab_pose = at(0, 0, 0.1);
  const BodyId slab = world.add_virtual_body(box_hull({0.1, 0.1, 0.01}), 1000.0, slab_pose, true);
  const BodyId box = world.add_virtual_body(box_hull({0.02, 0.02, 0.02}), 500.0, at(0, 0, 0.2));
  for (int i = 0; i < 720; ++i) world.step(kH);
  EXPECT_NEAR((world.T_world_body(slab).matrix() - slab_pose.matrix()).norm(), 0.0, 1e-12);
  EXPECT_NEAR(world.linear_velocity(slab).norm(), 0.0, 1e-12);
  EXPECT_NEAR(world.T_world_body(box).translation().z(), 0.11 + 0.02, 2e-3);
  EXPECT_GT(world.mass_kg(slab), 0.0);  // nominal mass, though it never moves
  // Its energy is not counted: only the box's.
  EXPECT_NEAR(world.potential_energy_J(), world.mass_kg(box) * kG * world.centre_of_mass_world(box).z(), 1e-12);
}

TEST(WorldMotion, StepCountsFixedStepsAndInterpolates) {
  World world;  // no desk: free fall forever
  const BodyId id = world.add_virtual_body(box_hull({0.02, 0.02, 0.02}), 800.0, at(0, 0, 0.5));
  // The render pose shows the time of the last step minus one step plus what is left in
  // the accumulator: interpolated between the last two steps.
  std::vector<double> z = {0.5};  // z[i]: after internal step i
  for (int i = 1; i <= 5; ++i) {
    world.step(kH);
    z.push_back(world.T_world_body_latest(id).translation().z());
  }
  World again;  // the same body, stepped by other frame lengths
  const BodyId id2 = again.add_virtual_body(box_hull({0.02, 0.02, 0.02}), 800.0, at(0, 0, 0.5));
  again.step(1.0 / 60);  // 4 internal steps, nothing left over
  EXPECT_EQ(again.internal_steps(), 4);
  EXPECT_NEAR(again.T_world_body_latest(id2).translation().z(), z[4], 1e-12);
  EXPECT_NEAR(again.T_world_body(id2).translation().z(), z[3], 1e-12);
  again.step(0.5 * kH);  // half a step: nothing simulated, half way from step 3 to 4
  EXPECT_EQ(again.internal_steps(), 4);
  EXPECT_NEAR(again.T_world_body(id2).translation().z(), 0.5 * (z[3] + z[4]), 1e-12);
  again.step(kH);  // 1.5 steps accumulated: step 5 runs, half a step is left
  EXPECT_EQ(again.internal_steps(), 5);
  EXPECT_NEAR(again.T_world_body(id2).translation().z(), 0.5 * (z[4] + z[5]), 1e-12);
  // Many 1/60 s frames give exactly 4 steps each (no rounding loss).
  World other;
  for (int i = 0; i < 600; ++i) other.step(1.0 / 60);
  EXPECT_EQ(other.internal_steps(), 2400);
  // A long frame is capped at max_substeps.
  world.step(1.0);
  EXPECT_EQ(world.internal_steps(), 5 + WorldConfig{}.max_substeps);
  EXPECT_NEAR(world.time_s(), (5 + WorldConfig{}.max_substeps) * kH, 1e-12);
}

TEST(WorldMotion, SetBodyPoseTeleportsAndStops) {
  World world;
  const BodyId id = world.add_virtual_body(box_hull({0.02, 0.02, 0.02}), 500.0, at(0, 0, 1.0));
  for (int i = 0; i < 48; ++i) world.step(kH);
  ASSERT_LT(world.linear_velocity(id).z(), -1.0);
  Eigen::Isometry3d T = at(0.3, 0.3, 0.5);
  T.linear() = Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitX()).toRotationMatrix();
  world.set_body_pose(id, T);
  EXPECT_NEAR((world.T_world_body(id).matrix() - T.matrix()).norm(), 0.0, 1e-12);  // no smear
  EXPECT_NEAR(world.linear_velocity(id).norm(), 0.0, 1e-12);
  world.step(kH);  // falls again from rest: one Euler step, g h^2
  EXPECT_NEAR(world.T_world_body_latest(id).translation().z(), 0.5 - kG * kH * kH, 1e-9);
  EXPECT_THROW(world.set_body_pose(id, at(0, 0, std::numeric_limits<double>::infinity())), std::invalid_argument);
  EXPECT_THROW(world.set_body_pose(kDeskId, T), std::out_of_range);
}

TEST(WorldMotion, BodyFallingOutOfTheWorldIsRemoved) {
  WorldConfig config;
  config.fall_depth_m = 0.5;
  World world(config);  // no desk: bodies fall until z < -0.5 m, then they are removed
  const BodyId id = world.add_virtual_body(box_hull({0.02, 0.02, 0.02}), 800.0, at(0, 0, 0.1));
  const BodyId stays = world.add_virtual_body(box_hull({0.02, 0.02, 0.02}), 800.0, at(1, 0, 0.1), true);
  bool removed = false;
  for (int i = 0; i < 480 && !removed; ++i) {
    world.step(kH);
    removed = !world.fallen_bodies().empty();
  }
  ASSERT_TRUE(removed);
  EXPECT_EQ(world.fallen_bodies(), (std::vector<BodyId>{id}));
  EXPECT_FALSE(world.has_body(id));
  EXPECT_THROW(world.T_world_body(id), std::out_of_range);
  EXPECT_EQ(world.virtual_bodies(), (std::vector<BodyId>{stays}));
  // Free fall to -0.5 m from 0.1 m takes sqrt(2 * 0.6 / g) = 0.35 s.
  EXPECT_NEAR(world.time_s(), std::sqrt(2 * 0.6 / kG), 2 * kH);
}

TEST(WorldMotion, ContactCallbackMayRemoveTheBody) {
  World world;
  world.set_desk(test::desk_map().table);
  const BodyId doomed = world.add_virtual_body(box_hull({0.02, 0.02, 0.02}), 500.0, at(0, 0, 0.1));
  const BodyId other = world.add_virtual_body(box_hull({0.02, 0.02, 0.02}), 500.0, at(0.2, 0, 0.3));
  std::set<BodyId> touched_new;
  world.on_contact([&](const Contact& c) {
    EXPECT_EQ(c.a, kDeskId);
    if (c.is_new) touched_new.insert(c.b);
    if (c.b == doomed && world.has_body(doomed)) world.remove_body(doomed);
  });
  for (int i = 0; i < 480; ++i) world.step(kH);
  EXPECT_FALSE(world.has_body(doomed));
  EXPECT_TRUE(world.has_body(other));
  EXPECT_NEAR(world.T_world_body(other).translation().z(), 0.02, 1e-3);
  EXPECT_EQ(touched_new, (std::set<BodyId>{doomed, other}));
}

}  // namespace
}  // namespace activemap::physics
