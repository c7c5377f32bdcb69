#include <gtest/gtest.h>

#include "activemap/slam/mapping/occluded_sides.hpp"

using namespace activemap::slam;

namespace {
// A 640 x 480 depth image of the desk sloping away from the camera (0.50 m at the bottom
// row, 0.70 m at the top), an object's box (200..300, 200..280) at 0.55-0.58 m.
cv::Mat desk_with_object() {
  cv::Mat d(480, 640, CV_32F);
  for (int v = 0; v < 480; ++v)
    for (int u = 0; u < 640; ++u) d.at<float>(v, u) = static_cast<float>(0.70 - 0.20 * v / 479.0);
  for (int v = 200; v < 280; ++v)
    for (int u = 200; u < 300; ++u)
      d.at<float>(v, u) = static_cast<float>(0.55 + 0.03 * (280 - v) / 80.0);
  return d;
}
const objects::ImageBox kBox{200, 200, 299, 279};
const std::vector<double> kObjectDepths{0.55, 0.56, 0.57, 0.58, 0.555, 0.565, 0.575};
}  // namespace

TEST(OccludedSides, TheDeskAroundAnObjectOccludesNothing) {
  const auto s = occluded_box_sides(desk_with_object(), kBox, kObjectDepths);
  // The desk just below the box is nearer than the object's middle, but not than its near
  // edge less 2 cm.
  EXPECT_FALSE(s[0] || s[1] || s[2] || s[3]);
}

TEST(OccludedSides, ANearerObjectBesideASideOccludesIt) {
  cv::Mat d = desk_with_object();
  for (int v = 150; v < 300; ++v)
    for (int u = 300; u < 380; ++u) d.at<float>(v, u) = 0.45f;  // a cup in front, right of the box
  const auto s = occluded_box_sides(d, kBox, kObjectDepths);
  EXPECT_FALSE(s[0]);
  EXPECT_FALSE(s[1]);
  EXPECT_TRUE(s[2]);
  EXPECT_FALSE(s[3]);
  // The same cup behind the object (farther) occludes nothing.
  for (int v = 150; v < 300; ++v)
    for (int u = 300; u < 380; ++u) d.at<float>(v, u) = 0.65f;
  EXPECT_FALSE(occluded_box_sides(d, kBox, kObjectDepths)[2]);
}

TEST(OccludedSides, NoDepthOrNoObjectDepthsMarksNothing) {
  const auto a = occluded_box_sides(cv::Mat(), kBox, kObjectDepths);
  const auto b = occluded_box_sides(desk_with_object(), kBox, {});
  const auto c = occluded_box_sides(cv::Mat::zeros(480, 640, CV_32F), kBox, kObjectDepths);
  for (int i = 0; i < 4; ++i) {
    EXPECT_FALSE(a[static_cast<size_t>(i)]);
    EXPECT_FALSE(b[static_cast<size_t>(i)]);
    EXPECT_FALSE(c[static_cast<size_t>(i)]);
  }
  // A box at the image border: the strip outside it is empty.
  const auto e =
      occluded_box_sides(desk_with_object(), objects::ImageBox{0, 0, 639, 479}, kObjectDepths);
  for (int i = 0; i < 4; ++i) EXPECT_FALSE(e[static_cast<size_t>(i)]);
}
