#include <gtest/gtest.h>

#include "activemap/slam/objects/image_box.hpp"
#include "activemap/slam/objects/motion_iou.hpp"
#include "activemap/slam/objects/projected_iou.hpp"
#include "synthetic.hpp"

using namespace activemap::slam;
using namespace activemap::slam::objects;

TEST(BoxIou, KnownValues) {
  EXPECT_DOUBLE_EQ(box_iou({0, 0, 10, 10}, {0, 0, 10, 10}), 1.0);
  EXPECT_DOUBLE_EQ(box_iou({0, 0, 10, 10}, {5, 0, 15, 10}), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(box_iou({0, 0, 10, 10}, {20, 20, 30, 30}), 0.0);
  EXPECT_DOUBLE_EQ(box_iou({0, 0, 10, 10}, {2, 2, 7, 7}), 0.25);
  EXPECT_DOUBLE_EQ(box_iou({0, 0, 10, 10}, {std::nan(""), 0, 10, 10}), 0.0);
  EXPECT_DOUBLE_EQ(box_iou({0, 0, 10, 10}, {10, 10, 0, 0}), 0.0);  // inverted: invalid
}

TEST(MotionIou, ConstantVelocityPrediction) {
  const ImageBox t2{100, 100, 150, 150}, t1{110, 100, 160, 150};
  const ImageBox now{120, 100, 170, 150};  // moved 10 px again
  EXPECT_EQ(predict_box(t1, t2).x1, 120);
  const auto r = motion_iou_test(now, t1, t2);
  EXPECT_TRUE(r.used_prediction);
  EXPECT_DOUBLE_EQ(r.iou, 1.0);
  EXPECT_TRUE(r.pass);
  // Against B(t-1) alone the IoU is 40/60 = 0.667 > 0.5: passes the one-frame rule too.
  const auto one = motion_iou_test(now, t1, std::nullopt);
  EXPECT_FALSE(one.used_prediction);
  EXPECT_NEAR(one.iou, 2000.0 / 3000.0, 1e-12);
  EXPECT_TRUE(one.pass);
  // IoU 0.55: passes the one-frame rule (> 0.5), fails the two-frame rule (> 0.6).
  const ImageBox base{0, 0, 100, 100};
  const double shift = 100.0 * (1 - 0.55) / (1 + 0.55);  // IoU = (100-s)/(100+s)
  const ImageBox moved{shift, 0, 100 + shift, 100};
  EXPECT_TRUE(motion_iou_test(moved, base, std::nullopt).pass);
  EXPECT_FALSE(motion_iou_test(moved, base, base).pass);
  EXPECT_FALSE(motion_iou_test(moved, std::nullopt, base).pass);
}

TEST(ProjectedIou, CuboidAndPointsProjectOntoTheDetection) {
  const PinholeCamera cam;
  const auto box = test::upright_box({0.4, 0, 0.05}, 0.3, {0.05, 0.04, 0.05});
  const Isometry3 T = test::look_at({0.0, 0.0, 0.4}, box.centre);
  const auto proj = project_box_corners(box, T, cam);
  ASSERT_TRUE(proj);
  const auto r = projected_iou_test(proj, *proj);
  EXPECT_TRUE(r.pass);
  EXPECT_DOUBLE_EQ(r.iou, 1.0);
  const auto pts = test::face_points(box, 200, 0.0, 1);
  const auto pbox = project_points_box(pts, T, cam);
  ASSERT_TRUE(pbox);
  EXPECT_GT(box_iou(*pbox, *proj), 0.8);
  // A detection elsewhere in the image fails.
  EXPECT_FALSE(projected_iou_test(proj, ImageBox{0, 0, 20, 20}).pass);
  // Nothing in front of the camera.
  const Isometry3 away = test::look_at({0.0, 0.0, 0.4}, {-1.0, 0.0, 0.4});
  EXPECT_FALSE(project_box_corners(box, away, cam).has_value());
  EXPECT_FALSE(projected_iou_test(std::nullopt, {0, 0, 10, 10}).projected);
}
