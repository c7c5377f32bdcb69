#include <gtest/gtest.h>

#include "activemap/hw/sim/sim_detector.hpp"

using namespace activemap::hw::sim;

namespace {
cv::Mat two_objects() {
  cv::Mat ids(120, 160, CV_16UC1, cv::Scalar(0));
  ids(cv::Rect(10, 20, 30, 40)).setTo(1);   // u 10..39, v 20..59
  ids(cv::Rect(100, 0, 40, 25)).setTo(2);   // touches the top border
  ids(cv::Rect(0, 100, 160, 20)).setTo(65535);  // the desk: not an object
  return ids;
}
const std::vector<std::string> kClasses = {"", "cup", "box"};
}  // namespace

TEST(SimDetector, BoxesEqualTheTightPixelBoundsWithNoiseOff) {
  DetectorSpec spec;
  spec.min_pixels = 10;
  const auto dets = detect_from_ids(two_objects(), kClasses, spec, {true, false}, 1);
  ASSERT_EQ(dets.size(), 2u);
  EXPECT_EQ(dets[0].class_name, "cup");
  EXPECT_EQ(dets[0].x1, 10);
  EXPECT_EQ(dets[0].y1, 20);
  EXPECT_EQ(dets[0].x2, 39);
  EXPECT_EQ(dets[0].y2, 59);
  EXPECT_FALSE(dets[0].truncated);
  EXPECT_EQ(cv::countNonZero(dets[0].mask), 30 * 40);
  EXPECT_EQ(dets[1].class_name, "box");
  EXPECT_TRUE(dets[1].truncated);  // touches the image border
}

TEST(SimDetector, JitterStaysWithinItsRangeAndInsideTheImage) {
  DetectorSpec spec;
  spec.min_pixels = 10;
  spec.miss_rate = 0.0;
  spec.confusion_rate = 0.0;
  for (uint64_t seed = 0; seed < 200; ++seed) {
    const auto dets = detect_from_ids(two_objects(), kClasses, spec, {false, true}, seed);
    ASSERT_EQ(dets.size(), 2u);
    const double d[4] = {dets[0].x1 - 10, dets[0].y1 - 20, dets[0].x2 - 39, dets[0].y2 - 59};
    for (double j : d) {
      EXPECT_GE(std::abs(j), 2.0 - 1e-9);
      EXPECT_LE(std::abs(j), 5.0 + 1e-9);
    }
    EXPECT_GE(dets[1].y1, 0.0);  // clipped at the border
    EXPECT_GT(dets[0].score, 0.0);
    EXPECT_LT(dets[0].score, 1.0);
  }
}

TEST(SimDetector, MissRateAndConfusionFollowTheSpec) {
  DetectorSpec spec;
  spec.min_pixels = 10;
  spec.miss_rate = 0.2;
  spec.confusion_rate = 0.3;
  spec.confusions = {{"cup", {"mug"}}, {"box", {"book"}}};
  int reported = 0, confused = 0, total = 0;
  for (uint64_t seed = 0; seed < 2000; ++seed) {
    const auto dets = detect_from_ids(two_objects(), kClasses, spec, {false, true}, seed);
    total += 2;
    reported += static_cast<int>(dets.size());
    for (const auto& d : dets) confused += (d.class_name == "mug" || d.class_name == "book");
  }
  EXPECT_NEAR(1.0 - static_cast<double>(reported) / total, 0.2, 0.03);
  EXPECT_NEAR(static_cast<double>(confused) / reported, 0.3, 0.03);
}

TEST(SimDetector, TooSmallObjectsAreNotDetectedAndSeedsReproduce) {
  DetectorSpec spec;
  spec.min_pixels = 1000;  // object 2 has 1000 pixels, object 1 has 1200
  auto dets = detect_from_ids(two_objects(), kClasses, spec, {false, false}, 1);
  EXPECT_EQ(dets.size(), 2u);
  spec.min_pixels = 1100;
  dets = detect_from_ids(two_objects(), kClasses, spec, {false, false}, 1);
  ASSERT_EQ(dets.size(), 1u);
  EXPECT_EQ(dets[0].class_name, "cup");
  spec.min_pixels = 10;
  const auto a = detect_from_ids(two_objects(), kClasses, spec, {false, true}, 42);
  const auto b = detect_from_ids(two_objects(), kClasses, spec, {false, true}, 42);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].x1, b[i].x1);
}
