// The OpenNI2 frame source through OpenNI2 itself, no mock: without a device attached (the
// clean "no device" path of list_devices() and open()), and on OpenNI2's own test device
// "Dummy" (libDummyDevice: 320x240 RGB888 colour and DEPTH_1_MM depth at 30 Hz, timestamps
// frame * 33000 us, depth row 0 at 2000 mm, colour pixel (0, 0) blue 255; no field of
// view, no registration).
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <filesystem>

#include "activemap/hw/live/openni2_frame_source.hpp"

namespace {
using namespace activemap;
using namespace activemap::hw::live;

bool dummy_driver_installed() { return std::filesystem::exists(OPENNI2_DUMMY_DRIVER); }

OpenNi2Options dummy_options() {
  OpenNi2Options o;
  o.device = "Dummy";
  o.intrinsics = slam::PinholeCamera{0, 0, 290.0, 291.0, 159.5, 119.5};
  return o;
}

TEST(OpenNi2Devices, WithoutADeviceTheListIsEmptyAndOpeningSaysSo) {
  const DeviceList list = list_devices();
  if (!list.devices.empty())
    GTEST_SKIP() << "an OpenNI2 device is attached: " << list.devices[0].uri;
  for (const std::string device : {"", "0", "2"}) {
    OpenNi2Options o;
    o.device = device;
    const auto source = OpenNi2FrameSource::open(o);
    ASSERT_FALSE(source.ok()) << device;
    EXPECT_EQ(source.status().kind(), ErrorKind::kBadInput);
    EXPECT_EQ(source.why().rfind("no OpenNI2 device connected", 0), 0u) << source.why();
  }
}

TEST(OpenNi2Devices, AnUnknownUriIsBadInputNamingIt) {
  OpenNi2Options o;
  o.device = "1d27/0601@9/99";
  const auto source = OpenNi2FrameSource::open(o);
  ASSERT_FALSE(source.ok());
  EXPECT_EQ(source.status().kind(), ErrorKind::kBadInput);
  EXPECT_NE(source.why().find("cannot open OpenNI2 device 1d27/0601@9/99"), std::string::npos)
      << source.why();
}

TEST(OpenNi2FrameSource, DummyDeviceGivesMetricDepthBgrColourAndDeviceTimes) {
  if (!dummy_driver_installed()) GTEST_SKIP() << "no " << OPENNI2_DUMMY_DRIVER;
  auto source = OpenNi2FrameSource::open(dummy_options());
  ASSERT_TRUE(source.ok()) << source.why();
  auto& s = **source;
  EXPECT_NE(s.name().find("openni2:Dummy"), std::string::npos) << s.name();
  EXPECT_NE(s.name().find("320x240@30"), std::string::npos) << s.name();
  EXPECT_FALSE(s.registered());  // the dummy driver has no registration, and says so
  ASSERT_FALSE(s.warnings().empty());
  EXPECT_EQ(s.intrinsics().width, 320);
  EXPECT_EQ(s.intrinsics().fx, 290.0);
  std::vector<slam::RgbdFrame> frames;
  for (int i = 0; i < 5; ++i) {
    hw::FrameRead r = s.next();
    ASSERT_EQ(r.kind, hw::FrameRead::Kind::kFrame) << r.why;
    EXPECT_EQ(r.index, static_cast<uint64_t>(i));
    EXPECT_TRUE(hw::check_frame(r.frame).ok()) << hw::check_frame(r.frame).why();
    frames.push_back(std::move(r.frame));
  }
  for (size_t i = 0; i < frames.size(); ++i) {
    const slam::RgbdFrame& f = frames[i];
    ASSERT_EQ(f.bgr.cols, 320);
    ASSERT_EQ(f.depth.rows, 240);
    EXPECT_EQ(f.K.fy, 291.0);
    // Row 0 of the dummy's depth is 2000 mm: 2 m, in every kept frame (its own buffer).
    for (int x = 0; x < 320; x += 40)
      EXPECT_FLOAT_EQ(f.depth.at<float>(0, x), 2.0f) << i << " " << x;
    // Its colour pixel (0, 0) is blue only: B = 255 first in BGR.
    EXPECT_EQ(f.bgr.at<cv::Vec3b>(0, 0), cv::Vec3b(255, 0, 0)) << i;
    // The device stamps both images frame * 33 ms: paired, no offset; times in seconds.
    EXPECT_DOUBLE_EQ(f.depth_time_offset, 0.0);
    EXPECT_NEAR(std::fmod(f.timestamp + 1e-9, 0.033), 0.0, 1e-6) << f.timestamp;
    if (i > 0) {
      EXPECT_GT(f.timestamp, frames[i - 1].timestamp);
      EXPECT_NE(f.depth.data, frames[i - 1].depth.data);
    }
  }
  // Away from row 0 and the moving disc the dummy has no depth: 0 stays 0.
  int zeros = 0;
  for (int y = 1; y < 240; ++y) zeros += frames[0].depth.at<float>(y, 319 - y / 2) == 0.0f;
  EXPECT_GT(zeros, 200);
}

TEST(OpenNi2FrameSource, DummyDeviceEndsAfterMaxFramesAndOnAStopRequest) {
  if (!dummy_driver_installed()) GTEST_SKIP() << "no " << OPENNI2_DUMMY_DRIVER;
  OpenNi2Options o = dummy_options();
  o.max_frames = 3;
  std::atomic<bool> stop{false};
  o.stop = &stop;
  {
    auto source = OpenNi2FrameSource::open(o);
    ASSERT_TRUE(source.ok()) << source.why();
    auto& s = **source;
    EXPECT_TRUE(s.end_reason().empty());
    for (int i = 0; i < 3; ++i) ASSERT_EQ(s.next().kind, hw::FrameRead::Kind::kFrame);
    const hw::FrameRead end = s.next();
    EXPECT_EQ(end.kind, hw::FrameRead::Kind::kEnd);
    EXPECT_EQ(end.why, "3 frames (max_frames)");
    EXPECT_EQ(s.end_reason(), end.why);
  }  // closed before the device is opened again

  o.max_frames = 0;
  auto again = OpenNi2FrameSource::open(o);
  ASSERT_TRUE(again.ok()) << again.why();
  ASSERT_EQ((*again)->next().kind, hw::FrameRead::Kind::kFrame);
  stop.store(true);
  const auto t0 = std::chrono::steady_clock::now();
  const hw::FrameRead end = (*again)->next();
  const double waited_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(end.kind, hw::FrameRead::Kind::kEnd);
  EXPECT_EQ(end.why, "interrupted");
  EXPECT_LT(waited_s, 0.5);
  EXPECT_EQ((*again)->next().kind, hw::FrameRead::Kind::kEnd);  // and stays ended
}

TEST(OpenNi2FrameSource, DummyDeviceWaitsAreBoundedBadFramesThenTheEnd) {
  if (!dummy_driver_installed()) GTEST_SKIP() << "no " << OPENNI2_DUMMY_DRIVER;
  // 1 ms waits on a 30 Hz device: most find no colour + depth pair (a bad frame that says
  // so, the source goes on); the third in a row ends the source.
  OpenNi2Options o = dummy_options();
  o.timeout_ms = 1;
  o.timeouts_to_end = 3;
  auto source = OpenNi2FrameSource::open(o);
  ASSERT_TRUE(source.ok()) << source.why();
  int bad = 0;
  hw::FrameRead r;
  for (int i = 0; i < 200; ++i) {
    r = (*source)->next();
    if (r.kind == hw::FrameRead::Kind::kEnd) break;
    if (r.kind == hw::FrameRead::Kind::kBad) {
      EXPECT_EQ(r.why, "no frame within 1 ms");
      ++bad;
    }
  }
  ASSERT_EQ(r.kind, hw::FrameRead::Kind::kEnd) << "200 reads without an end";
  EXPECT_EQ(r.why, "no frame from Dummy for 3 x 1 ms");
  EXPECT_GE(bad, 2);  // the third timeout in a row is the end
}

TEST(OpenNi2FrameSource, DummyDeviceWithoutAFieldOfViewNeedsIntrinsics) {
  if (!dummy_driver_installed()) GTEST_SKIP() << "no " << OPENNI2_DUMMY_DRIVER;
  OpenNi2Options o;
  o.device = "Dummy";
  const auto source = OpenNi2FrameSource::open(o);
  ASSERT_FALSE(source.ok());
  EXPECT_EQ(source.status().kind(), ErrorKind::kBadInput);
  EXPECT_NE(source.why().find("--intrinsics"), std::string::npos) << source.why();
}

TEST(OpenNi2FrameSource, RefusesOptionsThatCannotWork) {
  OpenNi2Options o = dummy_options();
  o.timeout_ms = 0;
  EXPECT_EQ(OpenNi2FrameSource::open(o).status().kind(), ErrorKind::kBadInput);
  o = dummy_options();
  o.max_frames = -1;
  EXPECT_EQ(OpenNi2FrameSource::open(o).status().kind(), ErrorKind::kBadInput);
}

}  // namespace
