// ROS 1 bags written with RosbagWriter and read back by RosbagFrameSource: images, depth in
// metres from 32FC1 and 16UC1, intrinsics, timestamps, pairing by timestamp, stride, custom
// topics; frames rendered by the simulator; every kind of bad bag a clear error naming the
// problem, and a frame that cannot be decoded a bad frame while the others are read.
#include <gtest/gtest.h>

#include <fstream>
#include <opencv2/imgproc.hpp>

#include "activemap/hw/replay/rosbag_frame_source.hpp"
#include "activemap/hw/replay/rosbag_writer.hpp"
#include "activemap/hw/replay/sim_sequence.hpp"
#include "activemap/hw/sim/scene_loader.hpp"
#include "common/synthetic_bag.hpp"
#include "common/temp_dir.hpp"

using namespace activemap;
using namespace activemap::hw::replay;
namespace at = activemap::testing;
using activemap::hw::FrameRead;
using at::SyntheticBag;
using at::TempDir;

namespace {
double max_abs_diff(const cv::Mat& a, const cv::Mat& b) { return cv::norm(a, b, cv::NORM_INF); }

Status open_error(const std::filesystem::path& bag, const RosbagReaderOptions& o = {}) {
  auto s = RosbagFrameSource::open(bag, o);
  return s ? Status() : s.status();
}
}  // namespace

TEST(RosbagFrameSource, ReadsBackColourMetricDepthIntrinsicsAndTimestamps) {
  TempDir d;
  for (const char* depth_encoding : {"32FC1", "16UC1"}) {
    SyntheticBag b;
    b.encodings.depth = depth_encoding;
    const auto bag = d.path() / (std::string("frames_") + depth_encoding + ".bag");
    const auto written = at::write_synthetic_bag(bag, b);
    EXPECT_FALSE(std::filesystem::exists(bag.string() + ".part"));
    auto src = RosbagFrameSource::open(bag, {});
    ASSERT_TRUE(src) << src.why();
    EXPECT_EQ(src->size(), std::optional<size_t>(4));
    EXPECT_EQ(src->name(), "bag:" + bag.string());
    EXPECT_EQ(src->intrinsics().fx, 60.0);
    EXPECT_EQ(src->intrinsics().fy, 61.0);
    EXPECT_EQ(src->intrinsics().cx, 31.5);
    EXPECT_EQ(src->intrinsics().cy, 23.0);
    EXPECT_EQ(src->intrinsics().width, 64);
    EXPECT_EQ(src->intrinsics().height, 48);
    EXPECT_EQ(src->topics().size(), 3u);
    for (size_t i = 0; i < written.size(); ++i) {
      const FrameRead r = src->next();
      ASSERT_TRUE(r.ok()) << r.why;
      EXPECT_EQ(r.index, i);
      EXPECT_EQ(r.frame.index, i);
      EXPECT_NEAR(r.frame.timestamp, written[i].timestamp, 1e-6);
      EXPECT_NEAR(r.frame.depth_time_offset, 0.007, 1e-6);
      ASSERT_EQ(r.frame.bgr.type(), CV_8UC3);
      EXPECT_EQ(max_abs_diff(r.frame.bgr, written[i].bgr), 0.0);  // rgb8 is lossless
      ASSERT_EQ(r.frame.depth.type(), CV_32F);
      // 32FC1 is exact; 16UC1 holds whole millimetres.
      EXPECT_LE(max_abs_diff(r.frame.depth, written[i].depth),
                std::string(depth_encoding) == "32FC1" ? 0.0 : 5.01e-4)
          << depth_encoding;
      EXPECT_EQ(r.frame.depth.at<float>(1, 1), 0.0f);  // the hole stays no depth
      EXPECT_NEAR(r.frame.depth.at<float>(10, 20), 0.5 + 0.2 + 0.1 * i, 5e-4);
      EXPECT_EQ(r.frame.K.fx, 60.0);
      EXPECT_TRUE(hw::check_frame(r.frame).ok()) << hw::check_frame(r.frame).why();
    }
    const FrameRead end = src->next();
    EXPECT_EQ(end.kind, FrameRead::Kind::kEnd);
    EXPECT_NE(end.why.find("4 frames"), std::string::npos);
  }
}

TEST(RosbagFrameSource, Lz4CompressedBagsAreRead) {
  TempDir d;
  SyntheticBag b;
  b.frames = 3;
  b.lz4 = true;
  const auto bag = d.path() / "lz4.bag";
  const auto written = at::write_synthetic_bag(bag, b);
  b.lz4 = false;
  at::write_synthetic_bag(d.path() / "plain.bag", b);
  EXPECT_LT(std::filesystem::file_size(bag),
            std::filesystem::file_size(d.path() / "plain.bag"));  // the depth ramp compresses
  auto src = RosbagFrameSource::open(bag, {});
  ASSERT_TRUE(src) << src.why();
  ASSERT_EQ(src->size(), std::optional<size_t>(3));
  for (const auto& f : written) {
    const FrameRead r = src->next();
    ASSERT_TRUE(r.ok()) << r.why;
    EXPECT_EQ(max_abs_diff(r.frame.bgr, f.bgr), 0.0);
    EXPECT_EQ(max_abs_diff(r.frame.depth, f.depth), 0.0);
  }
}

TEST(RosbagFrameSource, Mono8AndBgr8ColourAreRead) {
  TempDir d;
  SyntheticBag b;
  b.frames = 2;
  b.encodings.colour = "mono8";
  const auto mono = at::write_synthetic_bag(d.path() / "mono.bag", b);
  auto src = RosbagFrameSource::open(d.path() / "mono.bag", {});
  ASSERT_TRUE(src) << src.why();
  const FrameRead r = src->next();
  ASSERT_TRUE(r.ok()) << r.why;
  cv::Mat grey;
  cv::cvtColor(mono[0].bgr, grey, cv::COLOR_BGR2GRAY);
  for (int c = 0; c < 3; ++c) {
    cv::Mat ch;
    cv::extractChannel(r.frame.bgr, ch, c);
    EXPECT_EQ(max_abs_diff(ch, grey), 0.0);
  }
  b.encodings.colour = "bgr8";
  const auto bgr = at::write_synthetic_bag(d.path() / "bgr.bag", b);
  auto src2 = RosbagFrameSource::open(d.path() / "bgr.bag", {});
  ASSERT_TRUE(src2) << src2.why();
  EXPECT_EQ(max_abs_diff(src2->next().frame.bgr, bgr[0].bgr), 0.0);
}

TEST(RosbagFrameSource, PairsByNearestTimestampWithinTheToleranceAndSkipsTheRest) {
  TempDir d;
  SyntheticBag b;
  b.frames = 6;
  auto frames = at::synthetic_frames(b);
  frames[2].depth_time_offset = 0.03;  // 30 ms off: beyond the default 20 ms
  frames[4].depth_time_offset = -0.012;
  const auto bag = d.path() / "offsets.bag";
  at::write_bag(bag, frames, b.topics, b.encodings);
  auto src = RosbagFrameSource::open(bag, {});
  ASSERT_TRUE(src) << src.why();
  // Colour 2's depth is 30 ms away (and 3.3 ms before colour 3, which it is paired with):
  // colour 2 goes unpaired.
  ASSERT_EQ(src->size(), std::optional<size_t>(5));
  EXPECT_NEAR(src->pairs()[2].t_rgb, frames[3].timestamp, 1e-6);
  EXPECT_NEAR(src->pairs()[3].t_depth - src->pairs()[3].t_rgb, -0.012, 1e-6);
  bool warned = false;
  for (const auto& w : src->warnings())
    warned = warned || w.find("1 of 6 colour images") != std::string::npos;
  EXPECT_TRUE(warned);
  // A tighter tolerance pairs fewer; stride and max_frames thin the pairs.
  RosbagReaderOptions tight;
  tight.max_dt_s = 0.005;
  EXPECT_EQ(RosbagFrameSource::open(bag, tight)->size(),
            std::optional<size_t>(1));  // colour 3, 3.3 ms
  tight.max_dt_s = 0.002;
  auto t = RosbagFrameSource::open(bag, tight);
  ASSERT_FALSE(t);
  EXPECT_NE(t.why().find("within 2.0 ms"), std::string::npos) << t.why();
  tight.max_dt_s = 0.01;
  EXPECT_EQ(RosbagFrameSource::open(bag, tight)->size(), std::optional<size_t>(4));
  RosbagReaderOptions thin;
  thin.stride = 2;
  EXPECT_EQ(RosbagFrameSource::open(bag, thin)->size(), std::optional<size_t>(3));
  thin.max_frames = 2;
  EXPECT_EQ(RosbagFrameSource::open(bag, thin)->size(), std::optional<size_t>(2));
  // skip() passes a frame by.
  EXPECT_TRUE(src->skip());
  const FrameRead r = src->next();
  ASSERT_TRUE(r.ok()) << r.why;
  EXPECT_EQ(r.index, 1u);
}

TEST(RosbagFrameSource, TopicsComeFromTheOptions) {
  TempDir d;
  SyntheticBag b;
  b.frames = 2;
  b.topics = {"/cam/color/image_raw", "/cam/aligned_depth_to_color/image_raw",
              "/cam/color/camera_info"};
  b.encodings.depth = "16UC1";
  const auto bag = d.path() / "realsense.bag";
  at::write_synthetic_bag(bag, b);
  const Status defaults = open_error(bag);
  ASSERT_FALSE(defaults.ok());
  EXPECT_EQ(defaults.kind(), ErrorKind::kBadInput);
  EXPECT_NE(defaults.why().find("no colour topic /camera/rgb/image_color"), std::string::npos)
      << defaults.why();
  EXPECT_NE(defaults.why().find("/cam/color/image_raw (sensor_msgs/Image, 2 messages)"),
            std::string::npos)
      << defaults.why();
  RosbagReaderOptions o;
  o.topics = b.topics;
  auto src = RosbagFrameSource::open(bag, o);
  ASSERT_TRUE(src) << src.why();
  EXPECT_EQ(src->size(), std::optional<size_t>(2));
}

TEST(RosbagFrameSource, GivenIntrinsicsReplaceTheCameraInfoAndNeedNone) {
  TempDir d;
  SyntheticBag b;
  b.frames = 2;
  b.topics.info = "/unused/camera_info";
  at::write_synthetic_bag(d.path() / "no_info.bag", b);
  RosbagReaderOptions o;
  o.intrinsics = slam::PinholeCamera{640, 480, 517.3, 516.5, 318.6, 255.3};
  o.distortion = {0.2624, -0.9531, -0.0054, 0.0026, 1.1633};
  auto src = RosbagFrameSource::open(d.path() / "no_info.bag", o);
  ASSERT_TRUE(src) << src.why();
  EXPECT_EQ(src->intrinsics().fx, 517.3);
  EXPECT_EQ(src->intrinsics().width, 64);  // the images' size
  const FrameRead r = src->next();
  ASSERT_TRUE(r.ok()) << r.why;
  EXPECT_EQ(r.frame.K.cy, 255.3);
  EXPECT_EQ(r.frame.distortion, o.distortion);
  o.intrinsics->fx = 0.0;
  EXPECT_FALSE(RosbagFrameSource::open(d.path() / "no_info.bag", o));
}

TEST(RosbagFrameSource, BadBagsAreBadInputNamingTheProblem) {
  TempDir d;
  auto expect_error = [](const Status& s, const std::string& words) {
    ASSERT_FALSE(s.ok()) << words;
    EXPECT_EQ(s.kind(), ErrorKind::kBadInput);
    EXPECT_NE(s.why().find(words), std::string::npos) << s.why();
  };
  expect_error(open_error(d.path() / "none.bag"), "no such file");
  expect_error(open_error(d.write("notes.bag", "not a bag at all\n")), "not a ROS 1 bag");
  // Truncated: half of a good bag (its index is at the end).
  const auto good = d.path() / "good.bag";
  at::write_synthetic_bag(good);
  const auto size = std::filesystem::file_size(good);
  const auto cut = d.path() / "truncated.bag";
  std::filesystem::copy_file(good, cut);
  std::filesystem::resize_file(cut, size / 2);
  expect_error(open_error(cut), "truncated");
  // A missing topic names the ones the bag has.
  SyntheticBag b;
  b.frames = 2;
  b.topics.info = "/camera/rgb/info";
  at::write_synthetic_bag(d.path() / "no_info.bag", b);
  expect_error(open_error(d.path() / "no_info.bag"),
               "no camera info topic /camera/rgb/camera_info; the bag has");
  expect_error(open_error(d.path() / "no_info.bag"),
               "/camera/rgb/info (sensor_msgs/CameraInfo, 2 messages)");
  // A topic of the wrong type.
  RosbagReaderOptions swapped;
  swapped.topics.info = swapped.topics.depth;
  expect_error(open_error(good, swapped), "holds sensor_msgs/Image, not sensor_msgs/CameraInfo");
  // Depth as 8-bit: the encoding is named.
  {
    auto w = RosbagWriter::create(d.path() / "depth8.bag");
    ASSERT_TRUE(w) << w.why();
    const auto frames = at::synthetic_frames(b);
    RosImage depth8 = ros_from_bgr(frames[0].bgr, "mono8", frames[0].timestamp);
    depth8.encoding = "8UC1";
    const RosbagTopics t;
    ASSERT_TRUE(w->write(t.rgb, ros_from_bgr(frames[0].bgr, "rgb8", frames[0].timestamp)).ok());
    ASSERT_TRUE(w->write(t.depth, depth8).ok());
    ASSERT_TRUE(
        w->write(t.info, ros_from_camera(frames[0].K, frames[0].distortion, frames[0].timestamp))
            .ok());
    ASSERT_TRUE(w->close().ok());
  }
  expect_error(open_error(d.path() / "depth8.bag"), "encoding '8UC1'");
  // An uncalibrated camera info.
  {
    auto w = RosbagWriter::create(d.path() / "uncalibrated.bag");
    ASSERT_TRUE(w) << w.why();
    const auto frames = at::synthetic_frames(b);
    const RosbagTopics t;
    RosCameraInfo info = ros_from_camera(frames[0].K, frames[0].distortion, frames[0].timestamp);
    info.K = {};
    ASSERT_TRUE(w->write(t.rgb, ros_from_bgr(frames[0].bgr, "rgb8", frames[0].timestamp)).ok());
    ASSERT_TRUE(
        w->write(t.depth, ros_from_depth_m(frames[0].depth, "32FC1", frames[0].timestamp)).ok());
    ASSERT_TRUE(w->write(t.info, info).ok());
    ASSERT_TRUE(w->close().ok());
  }
  expect_error(open_error(d.path() / "uncalibrated.bag"), "uncalibrated");
}

TEST(RosbagFrameSource, AFrameThatCannotBeDecodedIsABadFrameAndTheOthersAreRead) {
  TempDir d;
  SyntheticBag b;
  b.frames = 3;
  const auto frames = at::synthetic_frames(b);
  const auto bag = d.path() / "short.bag";
  {
    auto w = RosbagWriter::create(bag);
    ASSERT_TRUE(w) << w.why();
    for (size_t i = 0; i < frames.size(); ++i) {
      RosImage depth = ros_from_depth_m(frames[i].depth, "32FC1", frames[i].timestamp + 0.005);
      if (i == 1) depth.data.resize(depth.data.size() / 2);  // half the pixels missing
      ASSERT_TRUE(
          w->write(b.topics.rgb, ros_from_bgr(frames[i].bgr, "rgb8", frames[i].timestamp)).ok());
      ASSERT_TRUE(w->write(b.topics.depth, depth).ok());
    }
    ASSERT_TRUE(
        w->write(b.topics.info, ros_from_camera(frames[0].K, {}, frames[0].timestamp)).ok());
    ASSERT_TRUE(w->close().ok());
  }
  auto src = RosbagFrameSource::open(bag, {});
  ASSERT_TRUE(src) << src.why();
  ASSERT_EQ(src->size(), std::optional<size_t>(3));
  EXPECT_TRUE(src->next().ok());
  const FrameRead bad = src->next();
  EXPECT_EQ(bad.kind, FrameRead::Kind::kBad);
  EXPECT_NE(bad.why.find("frame 1"), std::string::npos) << bad.why;
  EXPECT_NE(bad.why.find("bytes of data"), std::string::npos) << bad.why;
  EXPECT_TRUE(src->next().ok());
  EXPECT_EQ(src->next().kind, FrameRead::Kind::kEnd);
}

TEST(RosbagWriter, AnUnclosedBagLeavesNoFileAndAZeroStampIsRefused) {
  TempDir d;
  const auto bag = d.path() / "unclosed.bag";
  {
    auto w = RosbagWriter::create(bag);
    ASSERT_TRUE(w) << w.why();
    RosImage im = ros_from_bgr(cv::Mat(2, 2, CV_8UC3, cv::Scalar(1, 2, 3)), "rgb8", 0.0);
    const Status s = w->write("/x", im);
    EXPECT_EQ(s.kind(), ErrorKind::kBadInput);
    im.header.set_stamp(1.0);
    EXPECT_TRUE(w->write("/x", im).ok());
  }
  EXPECT_FALSE(std::filesystem::exists(bag));
  EXPECT_FALSE(std::filesystem::exists(bag.string() + ".part"));
  EXPECT_FALSE(RosbagWriter::create(d.path() / "no" / "such" / "dir.bag"));
}

TEST(RosbagFrameSource, SimulatorFramesRoundTrip) {
  const auto scene = hw::sim::load_scene_or_throw(std::filesystem::path(ACTIVEMAP_SOURCE_DIR) /
                                                  "assets/scenes/default.yaml");
  SimSequenceOptions so;
  so.frames = 3;
  SimSequence seq(scene, so);
  std::vector<slam::RgbdFrame> frames;
  for (FrameRead r = seq.next(); r.kind != FrameRead::Kind::kEnd; r = seq.next()) {
    ASSERT_TRUE(r.ok()) << r.why;
    r.frame.timestamp += 1.0;  // bag times must be positive
    frames.push_back(r.frame);
  }
  ASSERT_EQ(frames.size(), 3u);
  TempDir d;
  const auto bag = d.path() / "sim.bag";
  at::write_bag(bag, frames, {}, {"rgb8", "16UC1"});
  auto src = RosbagFrameSource::open(bag, {});
  ASSERT_TRUE(src) << src.why();
  ASSERT_EQ(src->size(), std::optional<size_t>(3));
  EXPECT_EQ(src->intrinsics().fx, frames[0].K.fx);
  EXPECT_EQ(src->intrinsics().width, frames[0].K.width);
  for (const auto& f : frames) {
    const FrameRead r = src->next();
    ASSERT_TRUE(r.ok()) << r.why;
    EXPECT_NEAR(r.frame.timestamp, f.timestamp, 1e-6);
    EXPECT_EQ(max_abs_diff(r.frame.bgr, f.bgr), 0.0);
    EXPECT_LE(max_abs_diff(r.frame.depth, f.depth),
              5.01e-4);           // whole millimetres (+ float rounding)
    EXPECT_FALSE(r.frame.prior);  // a bag carries no arm prior
  }
}
