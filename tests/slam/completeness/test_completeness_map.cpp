// Surface-grid updates of a cuboid on synthetic depth images (SPEC 3).
#include <gtest/gtest.h>

#include <numbers>

#include "activemap/slam/completeness/completeness_map.hpp"
#include "synthetic_scene.hpp"

using namespace activemap::slam;
using namespace activemap::slam::completeness;
using synthetic::box_object;
using synthetic::look_at;
using synthetic::render;
using synthetic::solid_of;

namespace {

// A 10 cm cube standing on the table at (0.4, 0, 0): 100 top cells, 4 x 100 side cells.
MapObject cube(int id = 1) { return box_object(id, {0.4, 0.0, 0.05}, {0.05, 0.05, 0.05}); }

ObjectMap map_of(std::vector<MapObject> objects) {
  ObjectMap m;
  m.objects = std::move(objects);
  return m;
}

const Isometry3 kTop = look_at({0.4, 0.0, 0.5}, {0.4, 0.0, 0.0});
// From +x, level with the cube's middle: only the +x side faces the camera.
const Isometry3 kSideX = look_at({0.9, 0.0, 0.05}, {0.4, 0.0, 0.05});

}  // namespace

TEST(CompletenessMap, NewObjectStartsUnknownAtTheMaximumEntropy) {
  CompletenessMap grids;
  const ObjectMap map = map_of({cube()});
  RgbdFrame empty;
  grids.update(map, empty, kTop);  // lays out the grid, updates nothing
  const auto s = grids.stats(1);
  ASSERT_TRUE(s);
  EXPECT_EQ(s->cells, 500);
  EXPECT_EQ(s->unknown, 500);
  EXPECT_NEAR(s->entropy, 500 * std::numbers::ln2, 1e-3);
  EXPECT_NEAR(s->normalised_entropy, std::numbers::ln2, 1e-6);
  EXPECT_EQ(s->occupied_ratio, 0.0);
}

TEST(CompletenessMap, TopViewMarksTheTopOccupiedAndLeavesTheSidesUnknown) {
  CompletenessMap grids;
  const ObjectMap map = map_of({cube()});
  grids.update(map, render({solid_of(cube())}, kTop), kTop);
  const auto s = grids.stats(1);
  ASSERT_TRUE(s);
  EXPECT_EQ(s->occupied, 100);
  EXPECT_EQ(s->free, 0);
  EXPECT_EQ(s->unknown, 400);
  EXPECT_NEAR(s->occupied_ratio, 0.2, 1e-12);
  // One +0.85 step: p = 0.7006, H = 0.6109 per top cell.
  const double p = 1.0 / (1.0 + std::exp(-0.85));
  EXPECT_NEAR(s->entropy, 100 * cell_entropy(p) + 400 * std::numbers::ln2, 1e-3);
}

TEST(CompletenessMap, RepeatedViewsClampTheLogOdds) {
  CompletenessMap grids;
  const ObjectMap map = map_of({cube()});
  const RgbdFrame f = render({solid_of(cube())}, kTop);
  for (int i = 0; i < 10; ++i) grids.update(map, f, kTop);
  const auto s = grids.stats(1);
  const double p = 1.0 / (1.0 + std::exp(-3.5));  // clamped at +3.5
  EXPECT_NEAR(s->entropy, 100 * cell_entropy(p) + 400 * std::numbers::ln2, 1e-3);
}

TEST(CompletenessMap, SideViewThenUpdatesThatSide) {
  CompletenessMap grids;
  const ObjectMap map = map_of({cube()});
  grids.update(map, render({solid_of(cube())}, kTop), kTop);
  grids.update(map, render({solid_of(cube())}, kSideX), kSideX);
  const auto s = grids.stats(1);
  EXPECT_EQ(s->occupied, 200);  // top + the +x side
  EXPECT_EQ(s->unknown, 300);   // the other three sides
}

TEST(CompletenessMap, SeenThroughCellsBecomeFree) {
  // The map's cube is 2 cm too tall: from above the sensor sees the real top 2 cm below
  // the map's top cells, so the camera sees through them.
  CompletenessMap grids;
  const MapObject tall = box_object(1, {0.4, 0.0, 0.06}, {0.05, 0.05, 0.06});
  grids.update(map_of({tall}), render({solid_of(cube())}, kTop), kTop);
  const auto s = grids.stats(1);
  EXPECT_EQ(s->free, 100);
  EXPECT_EQ(s->occupied, 0);
}

TEST(CompletenessMap, CellsBehindANearerSensorDepthAreNotUpdated) {
  // Something not in the map (a plate 10 cm above the cube) hides the cube's half y < 0.
  CompletenessMap grids;
  const synthetic::Solid plate{false, {0.4, -0.1, 0.2}, {0.1, 0.1, 0.005}};
  grids.update(map_of({cube()}), render({solid_of(cube()), plate}, kTop), kTop);
  const auto s = grids.stats(1);
  EXPECT_EQ(s->occupied, 50);  // the y > 0 half of the top only
  EXPECT_EQ(s->free, 0);
  EXPECT_EQ(s->unknown, 450);
}

TEST(CompletenessMap, CellsBehindAnotherMapSolidAreNotUpdated) {
  // A second map object stands between the side camera and the cube's +x side; the depth
  // image (rendered without it) would otherwise mark that side.
  const MapObject blocker = box_object(2, {0.65, 0.0, 0.05}, {0.05, 0.05, 0.05});
  const RgbdFrame f = render({solid_of(cube())}, kSideX);
  {
    CompletenessMap grids;
    grids.update(map_of({cube()}), f, kSideX);
    EXPECT_EQ(grids.stats(1)->occupied, 100);  // without the blocker: the +x side
  }
  CompletenessMap grids;
  grids.update(map_of({cube(), blocker}), f, kSideX);
  EXPECT_EQ(grids.stats(1)->unknown, 500);
  // The blocker's own +x side is seen through where the sensor sees the cube or the table
  // further away (its upper cells look at the empty sky: no depth, no update).
  EXPECT_EQ(grids.stats(2)->occupied, 0);
  EXPECT_GT(grids.stats(2)->free, 40);
}

TEST(CompletenessMap, CarriesCellsOverWhenTheCubeGrowsByOneCentimetre) {
  CompletenessMap grids;
  grids.update(map_of({cube()}), render({solid_of(cube())}, kTop), kTop);
  grids.update(map_of({cube()}), render({solid_of(cube())}, kSideX), kSideX);
  // The cube grows to 11 cm, still standing on the table: its top rises by 1 cm.
  const MapObject grown = box_object(1, {0.4, 0.0, 0.055}, {0.055, 0.055, 0.055});
  grids.update(map_of({grown}), RgbdFrame{}, kTop);  // re-grid only
  const auto s = grids.stats(1);
  ASSERT_TRUE(s);
  EXPECT_EQ(s->cells, 121 * 5);
  // The whole new top took the old top's values; so did the +x side except its new top row
  // (1 cm above the old top row and 0.5 cm aside: more than one cell away, new surface).
  EXPECT_EQ(s->occupied, 121 + 110);
  EXPECT_EQ(s->unknown, 3 * 121 + 11);
}

TEST(CompletenessMap, CarryOverFollowsPositionNotFaceLabels) {
  // The same cube re-estimated with yaw + 90 deg: its +x face is now labelled +y in the
  // object frame, but the cells stay where they are in the world.
  CompletenessMap grids;
  grids.update(map_of({cube()}), render({solid_of(cube())}, kSideX), kSideX);
  MapObject turned = cube();
  turned.rpy.z() = std::numbers::pi / 2;
  grids.update(map_of({turned}), RgbdFrame{}, kTop);
  EXPECT_EQ(grids.stats(1)->occupied, 100);
  // And the side camera keeps marking the same cells.
  grids.update(map_of({turned}), render({solid_of(cube())}, kSideX), kSideX);
  EXPECT_EQ(grids.stats(1)->occupied, 100);
}

TEST(CompletenessMap, ObjectsGoneFromTheMapLoseTheirGrids) {
  CompletenessMap grids;
  grids.update(map_of({cube(1), box_object(2, {0.2, 0.2, 0.05}, {0.05, 0.05, 0.05})}), RgbdFrame{}, kTop);
  EXPECT_EQ(grids.stats().size(), 2u);
  grids.update(map_of({cube(1)}), RgbdFrame{}, kTop);
  ASSERT_EQ(grids.stats().size(), 1u);
  EXPECT_EQ(grids.stats()[0].object_id, 1);
  EXPECT_FALSE(grids.stats(2));
}

TEST(CompletenessMap, AnnotateWritesEntropyAndCompletenessIntoTheMap) {
  CompletenessMap grids;
  ObjectMap map = map_of({cube()});
  grids.update(map, render({solid_of(cube())}, kTop), kTop);
  grids.annotate(map);
  const auto s = grids.stats(1);
  EXPECT_DOUBLE_EQ(map.objects[0].entropy, s->entropy);
  EXPECT_DOUBLE_EQ(map.objects[0].completeness, 0.2);
}

TEST(CompletenessMap, CopiesKeepTheirOwnGrids) {
  CompletenessMap a;
  const ObjectMap map = map_of({cube()});
  a.update(map, RgbdFrame{}, kTop);
  CompletenessMap b = a;
  b.update(map, render({solid_of(cube())}, kTop), kTop);
  EXPECT_EQ(a.stats(1)->occupied, 0);
  EXPECT_EQ(b.stats(1)->occupied, 100);
}

TEST(CompletenessMap, RotatedCuboidFacesAreVisibleByOrientation) {
  // A cuboid yawed 45 deg seen from +x at mid height: two side faces face the camera at
  // 45 deg (the test renderer draws axis-aligned boxes only, so this checks predict()).
  MapObject o = box_object(1, {0.4, 0.0, 0.05}, {0.05, 0.03, 0.05});
  o.rpy.z() = std::numbers::pi / 4;
  CompletenessMap grids;
  const ObjectMap map = map_of({o});
  grids.update(map, RgbdFrame{}, kTop);
  const auto pv = grids.predict(map, kSideX, PinholeCamera{});
  ASSERT_EQ(pv.size(), 1u);
  EXPECT_EQ(pv[0].visible_cells, 60 + 100);  // the +x (6 x 10 cells) and -y (10 x 10) faces
}
