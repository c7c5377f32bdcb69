// Click -> surface point: the depth back-projection when the pixel has a measurement, else
// the nearest of the map's solids and the table plane along the pixel's ray; analytic
// answers for a camera looking straight down and a tilted one.
#include <gtest/gtest.h>

#include <cmath>

#include "surface_pick.hpp"

namespace activemap::app::view {
namespace {

// A camera 1 m above the table z = 0, looking straight down (camera z = world -z).
slam::Isometry3 looking_down(double height) {
  slam::Isometry3 T = slam::Isometry3::Identity();
  T.linear() << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  T.translation() = Eigen::Vector3d(0.0, 0.0, height);
  return T;
}

slam::MapObject box_at(int id, const Eigen::Vector3d& centre, const Eigen::Vector3d& half, slam::ObjectShape shape) {
  slam::MapObject o;
  o.id = id;
  o.class_name = "box";
  o.shape = shape;
  o.centre = centre;
  o.half_extents = half;
  o.observations = 3;
  return o;
}

TEST(SurfacePick, TablePlaneUnderThePixelWithoutDepth) {
  const slam::PinholeCamera K;  // 640 x 480, f 525, c (319.5, 239.5)
  const slam::ObjectMap map;    // table z = 0
  const auto hit = surface_at_pixel(K, looking_down(1.0), cv::Mat(), map, 319.5 + 105.0, 239.5, {});
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->source, SurfaceHit::Source::table);
  EXPECT_NEAR((hit->point_world - Eigen::Vector3d(0.2, 0.0, 0.0)).norm(), 0.0, 1e-12);  // 105 / 525 m
  EXPECT_NEAR(hit->range_m, std::hypot(1.0, 0.2), 1e-12);
}

TEST(SurfacePick, DepthWinsWhereMeasured) {
  const slam::PinholeCamera K;
  slam::ObjectMap map;
  cv::Mat depth(480, 640, CV_32FC1, cv::Scalar(0.0f));
  depth.at<float>(100, 400) = 0.8f;  // something 0.8 m away that the map lacks
  const auto hit = surface_at_pixel(K, looking_down(1.0), depth, map, 400.0, 100.0, {});
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->source, SurfaceHit::Source::depth);
  EXPECT_NEAR(hit->point_world.z(), 0.2, 1e-6);
  EXPECT_NEAR(hit->point_world.x(), (400.0 - 319.5) / 525.0 * 0.8, 1e-6);
  EXPECT_NEAR(hit->point_world.y(), -(100.0 - 239.5) / 525.0 * 0.8, 1e-6);
  // No measurement at the next pixel (0), one out of range, and depth turned off: the table.
  EXPECT_EQ(surface_at_pixel(K, looking_down(1.0), depth, map, 401.0, 100.0, {})->source, SurfaceHit::Source::table);
  depth.at<float>(100, 402) = 50.0f;
  EXPECT_EQ(surface_at_pixel(K, looking_down(1.0), depth, map, 402.0, 100.0, {})->source, SurfaceHit::Source::table);
  SurfacePickOptions no_depth;
  no_depth.use_depth = false;
  EXPECT_EQ(surface_at_pixel(K, looking_down(1.0), depth, map, 400.0, 100.0, no_depth)->source,
            SurfaceHit::Source::table);
}

TEST(SurfacePick, NearestMapSolidBeforeTheTable) {
  const slam::PinholeCamera K;
  slam::ObjectMap map;
  map.objects.push_back(box_at(7, {0.0, 0.0, 0.05}, {0.05, 0.05, 0.05}, slam::ObjectShape::cuboid));   // 10 cm cube
  map.objects.push_back(box_at(9, {0.0, 0.0, 0.10}, {0.02, 0.02, 0.10}, slam::ObjectShape::cylinder));  // 20 cm tall post
  // The optical axis: the post's top (z 0.2) is nearer than the cube's (z 0.1).
  const auto top = surface_at_pixel(K, looking_down(1.0), cv::Mat(), map, 319.5, 239.5, {});
  ASSERT_TRUE(top);
  EXPECT_EQ(top->source, SurfaceHit::Source::map_object);
  EXPECT_EQ(top->object_id, 9);
  EXPECT_NEAR(top->point_world.z(), 0.2, 1e-9);
  // 3 cm off the axis (at the cube's top, 0.9 m away: 0.03 / 0.9 * 525 px): beside the post, on the cube.
  const double du = 0.03 / 0.9 * 525.0;
  const auto cube = surface_at_pixel(K, looking_down(1.0), cv::Mat(), map, 319.5 + du, 239.5, {});
  ASSERT_TRUE(cube);
  EXPECT_EQ(cube->object_id, 7);
  EXPECT_NEAR((cube->point_world - Eigen::Vector3d(0.03, 0.0, 0.1)).norm(), 0.0, 1e-9);
  // Far off: the table.
  EXPECT_EQ(surface_at_pixel(K, looking_down(1.0), cv::Mat(), map, 600.0, 239.5, {})->source,
            SurfaceHit::Source::table);
}

TEST(SurfacePick, CylinderSideSeenFromTheSide) {
  // A camera at x = -1 looking along +x (camera z = world x, camera y = world -z).
  slam::Isometry3 T = slam::Isometry3::Identity();
  T.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  T.translation() = Eigen::Vector3d(-1.0, 0.0, 0.1);
  const slam::PinholeCamera K;
  slam::ObjectMap map;
  map.objects.push_back(box_at(3, {0.0, 0.0, 0.1}, {0.04, 0.04, 0.1}, slam::ObjectShape::cylinder));
  const auto hit = surface_at_pixel(K, T, cv::Mat(), map, 319.5, 239.5, {});
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->object_id, 3);
  EXPECT_NEAR((hit->point_world - Eigen::Vector3d(-0.04, 0.0, 0.1)).norm(), 0.0, 1e-9);
  // Looking level above the cylinder's top (z 0.2) at a camera height of 0.3: nothing (no table ahead).
  T.translation().z() = 0.3;
  EXPECT_FALSE(surface_at_pixel(K, T, cv::Mat(), map, 319.5, 200.0, {}));
}

TEST(SurfacePick, OutsideTheImageOrInsideASolidIsNoHit) {
  const slam::PinholeCamera K;
  slam::ObjectMap map;
  EXPECT_FALSE(surface_at_pixel(K, looking_down(1.0), cv::Mat(), map, -3.0, 10.0, {}));
  EXPECT_FALSE(surface_at_pixel(K, looking_down(1.0), cv::Mat(), map, 10.0, 480.0, {}));
  EXPECT_FALSE(surface_at_pixel(K, looking_down(1.0), cv::Mat(), map, NAN, 10.0, {}));
  const slam::MapObject around = box_at(1, {0.0, 0.0, 1.0}, {0.2, 0.2, 0.2}, slam::ObjectShape::cuboid);
  EXPECT_FALSE(ray_hits_object({0.0, 0.0, 1.0}, {0.0, 0.0, -1.0}, around));  // starts inside
  EXPECT_TRUE(ray_hits_object({0.0, 0.0, 2.0}, {0.0, 0.0, -1.0}, around));
  EXPECT_FALSE(ray_hits_object({0.0, 0.0, 2.0}, {0.0, 0.0, 1.0}, around));   // behind
}

}  // namespace
}  // namespace activemap::app::view
