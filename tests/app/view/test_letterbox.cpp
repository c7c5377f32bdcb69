// The letterbox: the image fits the window with one scale, centred, bars on two sides;
// window <-> image pixels invert each other; the bars map to no image pixel.
#include <gtest/gtest.h>

#include "letterbox.hpp"

namespace activemap::app::view {
namespace {

TEST(Letterbox, SameSizeIsTheIdentity) {
  const Letterbox b = fit_letterbox(640, 480, 640, 480);
  EXPECT_EQ(b.x, 0);
  EXPECT_EQ(b.y, 0);
  EXPECT_EQ(b.width, 640);
  EXPECT_EQ(b.height, 480);
  const auto uv = window_to_image(b, 640, 480, {123.0, 45.0});
  ASSERT_TRUE(uv);
  EXPECT_NEAR(uv->x(), 123.0, 1e-12);
  EXPECT_NEAR(uv->y(), 45.0, 1e-12);
}

TEST(Letterbox, WideWindowHasBarsLeftAndRight) {
  const Letterbox b = fit_letterbox(640, 480, 1280, 600);  // scale 1.25: 800 x 600, bars of 240
  EXPECT_DOUBLE_EQ(b.scale, 1.25);
  EXPECT_EQ(b.width, 800);
  EXPECT_EQ(b.height, 600);
  EXPECT_EQ(b.x, 240);
  EXPECT_EQ(b.y, 0);
  EXPECT_FALSE(window_to_image(b, 640, 480, {100.0, 300.0}));   // left bar
  EXPECT_FALSE(window_to_image(b, 640, 480, {1100.0, 300.0}));  // right bar
  // The image's centre (319.5, 239.5) is at the window's centre (639.5, 299.5).
  const auto c = window_to_image(b, 640, 480, {639.5, 299.5});
  ASSERT_TRUE(c);
  EXPECT_NEAR(c->x(), 319.5, 1e-9);
  EXPECT_NEAR(c->y(), 239.5, 1e-9);
  // Corners: the first image pixel's outer edge is the box's edge.
  const Eigen::Vector2d w0 = image_to_window(b, 640, 480, {-0.5, -0.5});
  EXPECT_NEAR(w0.x(), 240 - 0.5, 1e-9);
  EXPECT_NEAR(w0.y(), -0.5, 1e-9);
}

TEST(Letterbox, TallWindowHasBarsAboveAndBelowAndMappingsInvert) {
  const Letterbox b = fit_letterbox(640, 480, 320, 900);  // scale 0.5: 320 x 240, bars of 330
  EXPECT_EQ(b.width, 320);
  EXPECT_EQ(b.height, 240);
  EXPECT_EQ(b.x, 0);
  EXPECT_EQ(b.y, 330);
  EXPECT_FALSE(window_to_image(b, 640, 480, {160.0, 100.0}));
  EXPECT_FALSE(window_to_image(b, 640, 480, {160.0, 800.0}));
  for (const Eigen::Vector2d& p : {Eigen::Vector2d(0, 0), Eigen::Vector2d(639, 479), Eigen::Vector2d(200.25, 77.5)}) {
    const auto back = window_to_image(b, 640, 480, image_to_window(b, 640, 480, p));
    ASSERT_TRUE(back) << p.transpose();
    EXPECT_NEAR((*back - p).norm(), 0.0, 1e-9) << p.transpose();
  }
}

TEST(Letterbox, DegenerateSizesGiveAnEmptyBox) {
  const Letterbox b = fit_letterbox(0, 480, 640, 480);
  EXPECT_EQ(b.width, 0);
  EXPECT_FALSE(window_to_image(b, 0, 480, {1.0, 1.0}));
}

}  // namespace
}  // namespace activemap::app::view
