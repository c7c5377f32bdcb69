#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "activemap/slam/geometry/footprint.hpp"

using namespace activemap::slam;

TEST(Footprint, RectanglesOverlapOnlyWhenTheyIntersect) {
  const OrientedRect2 a{{0, 0}, 0.0, {0.05, 0.05}};
  EXPECT_TRUE(convex_polygons_overlap(rect_polygon(a), rect_polygon({{0.09, 0}, 0.0, {0.05, 0.05}})));
  EXPECT_FALSE(convex_polygons_overlap(rect_polygon(a), rect_polygon({{0.11, 0}, 0.0, {0.05, 0.05}})));
  // A 45 deg square whose corner would reach in along the diagonal: separated by the
  // diagonal axis, although the axis-aligned bounds overlap.
  const double d = 0.05 + 0.05 * std::sqrt(2.0) + 0.001;
  const OrientedRect2 diamond{{d / std::sqrt(2.0), d / std::sqrt(2.0)}, std::numbers::pi / 4, {0.05, 0.05}};
  EXPECT_FALSE(convex_polygons_overlap(rect_polygon(a), rect_polygon(diamond)));
}

TEST(Footprint, DiscsOverlapByCentreDistance) {
  EXPECT_TRUE(convex_polygons_overlap(disc_polygon({0, 0}, 0.04), disc_polygon({0.079, 0}, 0.04)));
  EXPECT_FALSE(convex_polygons_overlap(disc_polygon({0, 0}, 0.04), disc_polygon({0.0815, 0}, 0.04), 1e-3));
}

TEST(Footprint, InsideBox) {
  EXPECT_TRUE(polygon_inside_box(rect_polygon({{0.3, 0}, 0.3, {0.05, 0.02}}), {0.1, -0.4}, {0.7, 0.4}));
  EXPECT_FALSE(polygon_inside_box(rect_polygon({{0.68, 0}, 0.0, {0.05, 0.02}}), {0.1, -0.4}, {0.7, 0.4}));
}

TEST(Footprint, ConvexHullOfASquareWithInnerPoints) {
  std::vector<Eigen::Vector2d> pts = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5, 0.5}, {0.2, 0.7}, {0.5, 0}};
  const Polygon2 h = convex_hull(pts);
  ASSERT_EQ(h.size(), 4u);
  double area = 0;
  for (size_t i = 0; i < h.size(); ++i) {
    const auto& p = h[i];
    const auto& q = h[(i + 1) % h.size()];
    area += p.x() * q.y() - q.x() * p.y();
  }
  EXPECT_NEAR(0.5 * area, 1.0, 1e-12);  // counter-clockwise: positive area
}

TEST(Footprint, MinAreaRectRecoversARotatedRectangle) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (double yaw : {0.0, 0.3, -0.6, 1.2}) {
    const OrientedRect2 truth{{0.4, -0.1}, yaw, {0.08, 0.03}};
    const Polygon2 corners = rect_polygon(truth);
    std::vector<Eigen::Vector2d> pts(corners.begin(), corners.end());
    const Eigen::Vector2d ax(std::cos(yaw), std::sin(yaw)), ay(-std::sin(yaw), std::cos(yaw));
    for (int i = 0; i < 300; ++i)
      pts.push_back(truth.centre + u(rng) * 0.08 * ax + u(rng) * 0.03 * ay);
    const OrientedRect2 r = min_area_rect(pts);
    EXPECT_NEAR((r.centre - truth.centre).norm(), 0.0, 1e-9);
    // Same rectangle modulo 90 deg: compare the canonical form.
    double expect_yaw = yaw;
    Eigen::Vector2d expect_half = truth.half_extent;
    while (expect_yaw >= std::numbers::pi / 4) {
      expect_yaw -= std::numbers::pi / 2;
      expect_half = {expect_half.y(), expect_half.x()};
    }
    EXPECT_NEAR(r.yaw, expect_yaw, 1e-9) << yaw;
    EXPECT_NEAR((r.half_extent - expect_half).norm(), 0.0, 1e-9) << yaw;
  }
}
