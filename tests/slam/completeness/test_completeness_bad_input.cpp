// Bad input gives no crash and no update.
#include <gtest/gtest.h>

#include <limits>

#include "activemap/slam/completeness/completeness_map.hpp"
#include "activemap/slam/nbv/view_utility.hpp"
#include "synthetic_scene.hpp"

using namespace activemap::slam;
using namespace activemap::slam::completeness;
using synthetic::box_object;
using synthetic::look_at;
using synthetic::render;
using synthetic::solid_of;

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
MapObject cube() { return box_object(1, {0.4, 0.0, 0.05}, {0.05, 0.05, 0.05}); }
const Isometry3 kTop = look_at({0.4, 0.0, 0.5}, {0.4, 0.0, 0.0});
ObjectMap map_of(std::vector<MapObject> o) {
  ObjectMap m;
  m.objects = std::move(o);
  return m;
}
}  // namespace

TEST(CompletenessBadInput, EmptyMap) {
  CompletenessMap grids;
  const ObjectMap empty;
  grids.update(empty, render({solid_of(cube())}, kTop), kTop);
  EXPECT_TRUE(grids.stats().empty());
  EXPECT_TRUE(grids.predict(empty, kTop, PinholeCamera{}).empty());
  nbv::VolumeHistory v;
  v.add(empty);
  EXPECT_EQ(nbv::score_view(grids, empty, v, kTop, PinholeCamera{}).utility, 0.0);
  EXPECT_FALSE(nbv::exploration_done(grids, empty, v));
}

TEST(CompletenessBadInput, NaNPose) {
  CompletenessMap grids;
  const ObjectMap map = map_of({cube()});
  Isometry3 bad = kTop;
  bad.translation().x() = kNaN;
  grids.update(map, render({solid_of(cube())}, kTop), bad);
  EXPECT_EQ(grids.stats(1)->unknown, 500);
  EXPECT_TRUE(grids.predict(map, bad, PinholeCamera{}).empty());
  Isometry3 sheared = kTop;
  sheared.linear() *= 2.0;  // not a rotation
  grids.update(map, render({solid_of(cube())}, kTop), sheared);
  EXPECT_EQ(grids.stats(1)->unknown, 500);
}

TEST(CompletenessBadInput, EmptyOrWrongDepth) {
  CompletenessMap grids;
  const ObjectMap map = map_of({cube()});
  RgbdFrame f;
  grids.update(map, f, kTop);
  f.depth = cv::Mat(480, 640, CV_16U, cv::Scalar(400));  // millimetres: not the contract
  grids.update(map, f, kTop);
  f.depth = cv::Mat(240, 320, CV_32F, cv::Scalar(0.4f));  // size differs from K
  grids.update(map, f, kTop);
  f.depth = cv::Mat(480, 640, CV_32F, cv::Scalar(0.0f));  // all invalid
  grids.update(map, f, kTop);
  f.depth = cv::Mat(480, 640, CV_32F, cv::Scalar(kNaN));
  grids.update(map, f, kTop);
  EXPECT_EQ(grids.stats(1)->unknown, 500);
}

TEST(CompletenessBadInput, ZeroSizeOrNaNObjectGetsNoGrid) {
  CompletenessMap grids;
  MapObject flat = box_object(2, {0.2, 0.0, 0.0}, {0.05, 0.05, 0.0});
  MapObject nan = box_object(3, {kNaN, 0.0, 0.0}, {0.05, 0.05, 0.05});
  MapObject unknown_shape = box_object(4, {0.6, 0.0, 0.05}, {0.05, 0.05, 0.05});
  unknown_shape.shape = ObjectShape::unknown;
  const ObjectMap map = map_of({cube(), flat, nan, unknown_shape});
  grids.update(map, render({solid_of(cube())}, kTop), kTop);
  EXPECT_EQ(grids.stats().size(), 1u);
  EXPECT_EQ(grids.stats(1)->occupied, 100);
  EXPECT_EQ(grids.predict(map, kTop, PinholeCamera{}).size(), 1u);
  // An object that turns invalid keeps its old grid untouched.
  ObjectMap later = map;
  later.objects[0].half_extents.z() = 0.0;
  grids.update(later, render({solid_of(cube())}, kTop), kTop);
  EXPECT_EQ(grids.stats(1)->occupied, 100);
}

TEST(CompletenessBadInput, HugeObjectIsCoarsenedNotExploded) {
  CompletenessMap grids;
  const ObjectMap map = map_of({box_object(1, {0, 0, 0}, {1e3, 1e3, 1e3})});
  grids.update(map, RgbdFrame{}, kTop);
  ASSERT_TRUE(grids.stats(1));
  EXPECT_LE(grids.stats(1)->cells, 300000);
}

TEST(CompletenessBadInput, BadIntrinsics) {
  CompletenessMap grids;
  const ObjectMap map = map_of({cube()});
  PinholeCamera K;
  K.fx = 0.0;
  EXPECT_TRUE(grids.predict(map, kTop, K).empty());
  RgbdFrame f = render({solid_of(cube())}, kTop);
  f.K.fy = kNaN;
  grids.update(map, f, kTop);
  EXPECT_EQ(grids.stats(1)->unknown, 500);
}

TEST(CompletenessBadInput, CameraUnderTheTableSeesNothing) {
  CompletenessMap grids;
  const ObjectMap map = map_of({cube()});
  const Isometry3 below = look_at({0.4, 0.0, -0.3}, {0.4, 0.0, 0.05});
  const auto pv = grids.predict(map, below, PinholeCamera{});
  ASSERT_EQ(pv.size(), 1u);
  EXPECT_EQ(pv[0].visible_cells, 0);
}
