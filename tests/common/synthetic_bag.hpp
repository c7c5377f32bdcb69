#pragma once
// Small ROS 1 bags for the tests: synthetic RGB-D frames (a seeded random colour pattern, a
// depth ramp from 0.5 m with a hole) written with hw::replay::RosbagWriter.
#include <cstdint>
#include <filesystem>
#include <opencv2/core.hpp>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "activemap/hw/replay/rosbag_writer.hpp"

namespace activemap::testing {

struct SyntheticBag {
  int frames = 4;
  int width = 64, height = 48;  // px
  double t0_s = 100.0, period_s = 1.0 / 30.0;
  double depth_offset_s = 0.007;  // depth stamp - colour stamp
  uint64_t seed = 1;
  hw::replay::RosbagTopics topics;
  hw::replay::RosbagFrameEncodings encodings;
  bool lz4 = false;  // compressed chunks
};

inline std::vector<slam::RgbdFrame> synthetic_frames(const SyntheticBag& b) {
  std::mt19937_64 rng(b.seed);
  std::uniform_int_distribution<int> byte(0, 255);
  std::vector<slam::RgbdFrame> out;
  for (int i = 0; i < b.frames; ++i) {
    slam::RgbdFrame f;
    f.index = static_cast<uint64_t>(i);
    f.timestamp = b.t0_s + i * b.period_s;
    f.depth_time_offset = b.depth_offset_s;
    f.bgr.create(b.height, b.width, CV_8UC3);
    for (int r = 0; r < b.height; ++r)
      for (int c = 0; c < b.width; ++c)
        f.bgr.at<cv::Vec3b>(r, c) =
            cv::Vec3b(static_cast<uint8_t>(byte(rng)), static_cast<uint8_t>(byte(rng)),
                      static_cast<uint8_t>(byte(rng)));
    f.depth.create(b.height, b.width, CV_32F);
    for (int r = 0; r < b.height; ++r)
      for (int c = 0; c < b.width; ++c) f.depth.at<float>(r, c) = 0.5f + 0.01f * c + 0.1f * i;
    f.depth(cv::Rect(0, 0, 4, 4)).setTo(0.0f);  // no depth there
    f.K.width = b.width;
    f.K.height = b.height;
    f.K.fx = 60.0;
    f.K.fy = 61.0;
    f.K.cx = 31.5;
    f.K.cy = 23.0;
    out.push_back(f);
  }
  return out;
}

inline void write_bag(const std::filesystem::path& file, const std::vector<slam::RgbdFrame>& frames,
                      const hw::replay::RosbagTopics& topics,
                      const hw::replay::RosbagFrameEncodings& enc, bool lz4 = false) {
  auto w = hw::replay::RosbagWriter::create(file, lz4);
  if (!w) throw std::runtime_error(w.why());
  for (const auto& f : frames) {
    const Status s = w->write_frame(f, topics, enc);
    if (!s) throw std::runtime_error(s.why());
  }
  const Status s = w->close();
  if (!s) throw std::runtime_error(s.why());
}

inline std::vector<slam::RgbdFrame> write_synthetic_bag(const std::filesystem::path& file,
                                                        const SyntheticBag& b = {}) {
  auto frames = synthetic_frames(b);
  write_bag(file, frames, b.topics, b.encodings, b.lz4);
  return frames;
}

}  // namespace activemap::testing
