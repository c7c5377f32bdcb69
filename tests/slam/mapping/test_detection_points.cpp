#include <gtest/gtest.h>

#include "activemap/slam/mapping/detection_points.hpp"

using namespace activemap::slam;

namespace {
// A camera 0.5 m above the table looking straight down at a 10 cm cube standing on it:
// depth 0.4 m on the cube's top, 0.5 m on the table, one far outlier pixel.
RgbdFrame scene_frame(Isometry3* T_world_camera) {
  RgbdFrame f;
  f.K = PinholeCamera{};
  f.depth = cv::Mat(480, 640, CV_32FC1, cv::Scalar(0.5f));
  camera_look_at({0.4, 0, 0.5}, {0.4, 0, 0}, T_world_camera);
  for (int v = 0; v < 480; ++v)
    for (int u = 0; u < 640; ++u) {
      const Eigen::Vector3d ray = f.K.backproject(u, v, 1.0);
      if (std::abs(ray.x() * 0.4) <= 0.05 && std::abs(ray.y() * 0.4) <= 0.05) f.depth.at<float>(v, u) = 0.4f;
    }
  f.depth.at<float>(240, 320) = 2.5f;                 // a far outlier in the middle
  f.depth.at<float>(242, 322) = std::nanf("");        // a NaN
  return f;
}
}  // namespace

TEST(DetectionPoints, KeepsTheObjectAndDropsTableAndFarPoints) {
  Isometry3 T;
  const RgbdFrame f = scene_frame(&T);
  Detection d;
  d.class_name = "block";
  // A box a bit larger than the cube's image (the cube's top spans 0.1 m at 0.4 m: 131 px).
  d.x1 = 320 - 80;
  d.x2 = 320 + 80;
  d.y1 = 240 - 80;
  d.y2 = 240 + 80;
  const TablePlane table;  // z = 0
  const DetectionPoints p = detection_points(f, T, d, table);
  ASSERT_FALSE(p.points_world.empty()) << p.why_empty;
  for (const auto& x : p.points_world) {
    EXPECT_NEAR(x.z(), 0.1, 1e-6);  // the cube's top; table points and the outlier are gone
    EXPECT_LE(std::abs(x.x() - 0.4), 0.0501);
  }
  EXPECT_GT(p.points_world.size(), 3000u);
  EXPECT_EQ(p.valid_depth, p.pixels_in_box - 1);  // the NaN
}

TEST(DetectionPoints, EmptyCasesSayWhy) {
  Isometry3 T;
  RgbdFrame f = scene_frame(&T);
  Detection outside;
  outside.x1 = 700;
  outside.x2 = 800;
  outside.y1 = 10;
  outside.y2 = 20;
  EXPECT_NE(detection_points(f, T, outside, TablePlane{}).why_empty.find("outside"), std::string::npos);
  Detection nan_box;
  nan_box.x1 = std::nan("");
  EXPECT_FALSE(detection_points(f, T, nan_box, TablePlane{}).why_empty.empty());
  f.depth.setTo(0.0f);
  Detection d;
  d.x1 = 100;
  d.x2 = 200;
  d.y1 = 100;
  d.y2 = 200;
  const auto p = detection_points(f, T, d, TablePlane{});
  EXPECT_TRUE(p.points_world.empty());
  EXPECT_NE(p.why_empty.find("no valid depth"), std::string::npos);
}

// Two objects side by side on the table seen from above: the detection box of the cube
// (tops at 0.4 m) also takes in part of a taller neighbour (top at 0.3 m) on its right. With
// no mask, the box segmentation keeps the cube's region only.
TEST(DetectionPoints, WithoutAMaskTheRegionThatFillsTheBoxStays) {
  Isometry3 T;
  RgbdFrame f = scene_frame(&T);
  f.depth.at<float>(240, 320) = 0.4f;
  f.depth.at<float>(242, 322) = 0.4f;
  // The neighbour: the top of a 0.2 m tall block whose left edge reaches 15 px into the box.
  for (int v = 170; v <= 310; ++v)
    for (int u = 376; u < 480; ++u) f.depth.at<float>(v, u) = 0.3f;
  Detection d;
  d.class_name = "block";
  d.x1 = 320 - 70;
  d.x2 = 320 + 70;
  d.y1 = 240 - 70;
  d.y2 = 240 + 70;
  DetectionPointsOptions plain;
  plain.segment_box = false;
  const DetectionPoints mixed = detection_points(f, T, d, TablePlane{}, plain);
  int high = 0;
  for (const auto& x : mixed.points_world) high += x.z() > 0.15;
  ASSERT_GT(high, 100) << "the neighbour must reach into the box for this test";
  const DetectionPoints p = detection_points(f, T, d, TablePlane{});
  ASSERT_FALSE(p.points_world.empty()) << p.why_empty;
  for (const auto& x : p.points_world) EXPECT_NEAR(x.z(), 0.1, 1e-6);
  EXPECT_EQ(p.points_world.size() + static_cast<size_t>(high), mixed.points_world.size());
}

TEST(BoxSegmentation, PicksTheRegionFillingTheBoxAndKeepsAllWithoutRegions) {
  std::vector<BoxSample> s;
  // A 20 x 20 sample object at 0.5 m filling the box, a 4 x 20 strip at 0.8 m on the left.
  for (int gy = 0; gy < 20; ++gy)
    for (int gx = 0; gx < 24; ++gx) s.push_back({100 + 2 * gx, 100 + 2 * gy, gx < 4 ? 0.8 : 0.5});
  const auto keep = segment_box(s, 100, 100, 146, 138, 2);
  ASSERT_EQ(keep.size(), s.size());
  for (size_t i = 0; i < s.size(); ++i) EXPECT_EQ(keep[i] != 0, s[i].z < 0.6) << i;
  // Three lone samples: no region of 8, all kept.
  const std::vector<BoxSample> few{{0, 0, 0.5}, {4, 0, 0.9}, {8, 0, 1.3}};
  for (char k : segment_box(few, 0, 0, 8, 0, 2)) EXPECT_EQ(k, 1);
}
