// Recycled images: a released image's buffer is handed out again for the next image of the
// same byte size (no fresh pages), images of other sizes get their own, an image kept alive
// is never handed out twice, and copies share the buffer until the last one goes.
#include <gtest/gtest.h>

#include "activemap/render/recycled_images.hpp"

namespace activemap::render {
namespace {

TEST(RecycledImages, AReleasedBufferIsReusedForTheSameSizeAndALiveOneNever) {
  const uchar* first = nullptr;
  {
    cv::Mat a = recycled_image(48, 64, CV_32FC1);
    ASSERT_EQ(a.rows, 48);
    ASSERT_EQ(a.cols, 64);
    ASSERT_EQ(a.type(), CV_32FC1);
    ASSERT_TRUE(a.isContinuous());
    a.setTo(1.5f);
    first = a.data;
  }
  const size_t held = recycled_image_bytes_held();
  EXPECT_GE(held, 48u * 64u * sizeof(float));
  cv::Mat b = recycled_image(48, 64, CV_32FC1);  // same bytes: the released buffer
  EXPECT_EQ(b.data, first);
  EXPECT_EQ(recycled_image_bytes_held(), held - 48u * 64u * sizeof(float));
  cv::Mat c = recycled_image(48, 64, CV_32FC1);  // b is alive: another buffer
  EXPECT_NE(c.data, b.data);
  cv::Mat d = recycled_image(48, 64, CV_8UC3);  // other bytes: not b's nor c's
  EXPECT_NE(d.data, b.data);
  EXPECT_NE(d.data, c.data);
  b.setTo(2.0f);
  c.setTo(3.0f);
  EXPECT_EQ(b.at<float>(47, 63), 2.0f);  // distinct buffers: no writes through each other
  EXPECT_EQ(c.at<float>(0, 0), 3.0f);
}

TEST(RecycledImages, ACopyKeepsTheBufferUntilTheLastCopyGoes) {
  cv::Mat keep;
  const uchar* data = nullptr;
  {
    cv::Mat a = recycled_image(30, 40, CV_16UC1);
    a.setTo(7);
    keep = a;  // shares the buffer
    data = a.data;
  }
  cv::Mat other = recycled_image(30, 40, CV_16UC1);  // `keep` still holds it
  EXPECT_NE(other.data, data);
  EXPECT_EQ(keep.at<uint16_t>(29, 39), 7);
  keep.release();
  cv::Mat again = recycled_image(30, 40, CV_16UC1);
  EXPECT_EQ(again.data, data);
  const cv::Mat cloned = again.clone();  // a clone is an ordinary image
  EXPECT_NE(cloned.data, data);
}

}  // namespace
}  // namespace activemap::render
