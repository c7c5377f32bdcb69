// sensor_msgs/Image and CameraInfo conversions: every colour encoding to BGR, depth in
// metres from 16UC1 millimetres and 32FC1 metres (NaN, negative -> 0), padded rows and
// big-endian data, short buffers refused, K and plumb_bob distortion from a camera info.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "activemap/hw/replay/ros_image_messages.hpp"

using namespace activemap;
using namespace activemap::hw::replay;

namespace {
cv::Mat pattern(int w, int h) {
  cv::Mat m(h, w, CV_8UC3);
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c)
      m.at<cv::Vec3b>(r, c) = cv::Vec3b(uint8_t(c * 7), uint8_t(r * 11), uint8_t(c + r));
  return m;
}
bool same(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0.0;
}
}  // namespace

TEST(RosImageMessages, ColourRoundTripsThroughRgb8AndBgr8AndMono8IsGrey) {
  const cv::Mat bgr = pattern(5, 4);
  for (const char* enc : {"rgb8", "bgr8"}) {
    const RosImage im = ros_from_bgr(bgr, enc, 1.5);
    EXPECT_EQ(im.encoding, enc);
    EXPECT_EQ(im.step, 15u);
    EXPECT_EQ(im.header.sec, 1u);
    EXPECT_EQ(im.header.nsec, 500000000u);
    auto back = bgr_from_ros(im);
    ASSERT_TRUE(back) << back.why();
    EXPECT_TRUE(same(*back, bgr)) << enc;
  }
  // rgb8 really is R first on the wire.
  EXPECT_EQ(ros_from_bgr(bgr, "rgb8", 1.0).data[0], bgr.at<cv::Vec3b>(0, 0)[2]);
  const RosImage mono = ros_from_bgr(bgr, "mono8", 1.0);
  EXPECT_EQ(mono.step, 5u);
  auto grey = bgr_from_ros(mono);
  ASSERT_TRUE(grey) << grey.why();
  const cv::Vec3b p = grey->at<cv::Vec3b>(2, 3);
  EXPECT_EQ(p[0], p[1]);
  EXPECT_EQ(p[1], p[2]);
  EXPECT_EQ(p[0], mono.data[2 * 5 + 3]);
}

TEST(RosImageMessages, Rgba8AndPaddedRowsAreRead) {
  RosImage im;
  im.width = 2;
  im.height = 2;
  im.encoding = "rgba8";
  im.step = 12;  // 8 bytes of pixels + 4 of padding per row
  im.data = {10, 20, 30, 255, 40, 50, 60, 255, 9, 9, 9, 9,
             70, 80, 90, 255, 1,  2,  3,  255, 9, 9, 9, 9};
  auto bgr = bgr_from_ros(im);
  ASSERT_TRUE(bgr) << bgr.why();
  EXPECT_EQ(bgr->at<cv::Vec3b>(0, 0), cv::Vec3b(30, 20, 10));
  EXPECT_EQ(bgr->at<cv::Vec3b>(1, 1), cv::Vec3b(3, 2, 1));
}

TEST(RosImageMessages, DepthInMetresFrom16UC1MillimetresAnd32FC1Metres) {
  cv::Mat z(3, 4, CV_32F, cv::Scalar(1.2345f));
  z.at<float>(0, 0) = 0.0f;
  z.at<float>(1, 2) = 0.5f;
  const RosImage mm = ros_from_depth_m(z, "16UC1", 2.0);
  EXPECT_EQ(mm.step, 8u);
  auto from_mm = depth_m_from_ros(mm);
  ASSERT_TRUE(from_mm) << from_mm.why();
  EXPECT_EQ(from_mm->type(), CV_32F);
  EXPECT_FLOAT_EQ(from_mm->at<float>(2, 3), 1.235f);  // rounded to the millimetre
  EXPECT_FLOAT_EQ(from_mm->at<float>(1, 2), 0.5f);
  EXPECT_EQ(from_mm->at<float>(0, 0), 0.0f);
  z.at<float>(2, 0) = std::numeric_limits<float>::quiet_NaN();
  z.at<float>(2, 1) = -1.0f;
  z.at<float>(2, 2) = std::numeric_limits<float>::infinity();
  auto from_m = depth_m_from_ros(ros_from_depth_m(z, "32FC1", 2.0));
  ASSERT_TRUE(from_m) << from_m.why();
  EXPECT_FLOAT_EQ(from_m->at<float>(0, 1), 1.2345f);
  EXPECT_EQ(from_m->at<float>(2, 0), 0.0f);  // NaN: no depth
  EXPECT_EQ(from_m->at<float>(2, 1), 0.0f);
  EXPECT_EQ(from_m->at<float>(2, 2), 0.0f);
  EXPECT_EQ(from_m->at<float>(0, 0), 0.0f);
}

TEST(RosImageMessages, BigEndian16UC1IsSwapped) {
  RosImage im;
  im.width = 2;
  im.height = 1;
  im.encoding = "16UC1";
  im.is_bigendian = 1;
  im.step = 4;
  im.data = {0x03, 0xE8, 0x07, 0xD0};  // 1000, 2000 mm
  auto z = depth_m_from_ros(im);
  ASSERT_TRUE(z) << z.why();
  EXPECT_FLOAT_EQ(z->at<float>(0, 0), 1.0f);
  EXPECT_FLOAT_EQ(z->at<float>(0, 1), 2.0f);
}

TEST(RosImageMessages, WrongEncodingsAndShortBuffersAreBadInput) {
  RosImage im = ros_from_bgr(pattern(4, 4), "bgr8", 1.0);
  EXPECT_FALSE(depth_m_from_ros(im));
  EXPECT_NE(depth_m_from_ros(im).why().find("bgr8"), std::string::npos);
  im.encoding = "bayer_rggb8";
  auto r = bgr_from_ros(im);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.status().kind(), ErrorKind::kBadInput);
  EXPECT_NE(r.why().find("bayer_rggb8"), std::string::npos);
  im.encoding = "bgr8";
  im.data.resize(im.data.size() - 1);
  r = bgr_from_ros(im);
  ASSERT_FALSE(r);
  EXPECT_NE(r.why().find("bytes of data"), std::string::npos);
  im = ros_from_bgr(pattern(4, 4), "bgr8", 1.0);
  im.step = 8;  // less than a row of 4 bgr8 pixels
  EXPECT_FALSE(bgr_from_ros(im));
  im.width = 0;
  EXPECT_FALSE(bgr_from_ros(im));
}

TEST(RosImageMessages, CameraInfoGivesIntrinsicsAndPlumbBobDistortion) {
  slam::PinholeCamera K;
  K.width = 640;
  K.height = 480;
  K.fx = 517.3;
  K.fy = 516.5;
  K.cx = 318.6;
  K.cy = 255.3;
  const std::array<double, 5> d{0.2624, -0.9531, -0.0054, 0.0026, 1.1633};
  const RosCameraInfo info = ros_from_camera(K, d, 3.0);
  auto cam = camera_from_ros(info, 640, 480);
  ASSERT_TRUE(cam) << cam.why();
  EXPECT_EQ(cam->K.fx, K.fx);
  EXPECT_EQ(cam->K.fy, K.fy);
  EXPECT_EQ(cam->K.cx, K.cx);
  EXPECT_EQ(cam->K.cy, K.cy);
  EXPECT_EQ(cam->K.width, 640);
  EXPECT_EQ(cam->distortion, d);
  EXPECT_TRUE(cam->warnings.empty());
  // Another model: not used, and said so.
  RosCameraInfo rational = info;
  rational.distortion_model = "rational_polynomial";
  rational.D = {0.1, 0, 0, 0, 0, 0, 0, 0};
  cam = camera_from_ros(rational, 640, 480);
  ASSERT_TRUE(cam) << cam.why();
  EXPECT_EQ(cam->distortion, (std::array<double, 5>{0, 0, 0, 0, 0}));
  ASSERT_EQ(cam->warnings.size(), 1u);
  EXPECT_NE(cam->warnings[0].find("rational_polynomial"), std::string::npos);
  // A size of 0 is the images' size; another size, K = 0 and bad focal lengths are bad input.
  RosCameraInfo unsized = info;
  unsized.width = unsized.height = 0;
  EXPECT_EQ(camera_from_ros(unsized, 320, 240)->K.width, 320);
  EXPECT_FALSE(camera_from_ros(info, 320, 240));
  RosCameraInfo uncalibrated = info;
  uncalibrated.K = {};
  auto u = camera_from_ros(uncalibrated, 640, 480);
  ASSERT_FALSE(u);
  EXPECT_NE(u.why().find("uncalibrated"), std::string::npos);
  RosCameraInfo negative = info;
  negative.K[4] = -1.0;
  EXPECT_FALSE(camera_from_ros(negative, 640, 480));
}

TEST(RosImageMessages, StampsKeepNanoseconds) {
  RosHeader h;
  h.set_stamp(1305031102.175304);
  EXPECT_EQ(h.sec, 1305031102u);
  EXPECT_NEAR(h.nsec, 175304000.0, 1000.0);
  EXPECT_NEAR(h.stamp_s(), 1305031102.175304, 1e-6);
}
