// Bags written by Debian's generated sensor_msgs types are read by RosbagFrameSource, and
// bags written by RosbagWriter are read by sensor_msgs: the hand-written serialisers
// (hw/src/replay/ros_message_traits.hpp) match the real messages byte for byte.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>

#include "activemap/hw/replay/rosbag_frame_source.hpp"
#include "common/synthetic_bag.hpp"
#include "common/temp_dir.hpp"

using namespace activemap;
namespace at = activemap::testing;

namespace {
std::string run_tool(const std::string& args, int* status) {
  FILE* p = popen((std::string(SENSOR_MSGS_BAG_TOOL) + " " + args + " 2>&1").c_str(), "r");
  std::string out;
  if (!p) return out;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) out.append(buf.data(), n);
  *status = pclose(p);
  return out;
}
}  // namespace

TEST(SensorMsgsInterop, BagsOfTheRealMessagesAreRead) {
  at::TempDir d;
  const auto bag = d.path() / "sensor_msgs.bag";
  int status = -1;
  const std::string out = run_tool("write " + bag.string(), &status);
  ASSERT_EQ(status, 0) << out;
  auto src = hw::replay::RosbagFrameSource::open(bag, {});
  ASSERT_TRUE(src) << src.why();
  ASSERT_EQ(src->size(), std::optional<size_t>(2));
  EXPECT_EQ(src->intrinsics().fx, 5.0);
  EXPECT_EQ(src->intrinsics().fy, 6.0);
  EXPECT_EQ(src->intrinsics().cx, 1.5);
  EXPECT_EQ(src->intrinsics().cy, 1.0);
  EXPECT_EQ(src->distortion(), (std::array<double, 5>{0.1, -0.2, 0.0, 0.0, 0.05}));
  for (int i = 0; i < 2; ++i) {
    const hw::FrameRead r = src->next();
    ASSERT_TRUE(r.ok()) << r.why;
    EXPECT_NEAR(r.frame.timestamp, 50.0 + 0.1 * i, 1e-6);
    EXPECT_NEAR(r.frame.depth_time_offset, 0.004, 1e-6);
    // rgb8 byte k = 10 i + k: pixel (row 1, col 2) starts at byte 18; BGR order here.
    EXPECT_EQ(r.frame.bgr.at<cv::Vec3b>(1, 2),
              cv::Vec3b(uint8_t(10 * i + 20), uint8_t(10 * i + 19), uint8_t(10 * i + 18)));
    EXPECT_FLOAT_EQ(r.frame.depth.at<float>(2, 3), 1.0f + 0.25f * 11 + i);
  }
}

TEST(SensorMsgsInterop, BagsOfRosbagWriterAreReadByTheRealMessages) {
  at::TempDir d;
  const auto bag = d.path() / "writer.bag";
  at::SyntheticBag b;
  b.frames = 2;
  b.encodings.depth = "16UC1";
  const auto frames = at::write_synthetic_bag(bag, b);
  int status = -1;
  const std::string out = run_tool("read " + bag.string(), &status);
  ASSERT_EQ(status, 0) << out;
  unsigned rgb_sum = 0;
  for (int r = 0; r < 48; ++r)
    for (int c = 0; c < 64; ++c)
      for (int k = 0; k < 3; ++k) rgb_sum += frames[0].bgr.at<cv::Vec3b>(r, c)[k];
  char line[200];
  std::snprintf(line, sizeof line,
                "image /camera/rgb/image_color t 100.000000 64x48 rgb8 step 192 bytes 9216 sum %u",
                rgb_sum);
  EXPECT_NE(out.find(line), std::string::npos) << line << "\n" << out;
  EXPECT_NE(out.find("image /camera/depth/image t 100.007000 64x48 16UC1 step 128 bytes 6144"),
            std::string::npos)
      << out;
  EXPECT_NE(out.find("info /camera/rgb/camera_info t 100.000000 64x48 plumb_bob D 5 fx 60.000 fy "
                     "61.000 cx 31.500 "
                     "cy 23.000"),
            std::string::npos)
      << out;
  EXPECT_EQ(out.find("other"), std::string::npos) << out;
}
