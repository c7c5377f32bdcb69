// The fast sensor noise model (row-wise, lane-parallel normal draws) against the reference
// it replaced: the same bits, image for image.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "activemap/hw/sim/sensor_noise.hpp"
#include "activemap/hw/sim/sensor_noise_normal_stream.hpp"
#include "activemap/hw/sim/sensor_noise_reference.hpp"

using namespace activemap::hw::sim;

namespace {
bool same_bits(const cv::Mat& a, const cv::Mat& b) {
  if (a.size() != b.size() || a.type() != b.type()) return false;
  for (int v = 0; v < a.rows; ++v)
    if (std::memcmp(a.ptr(v), b.ptr(v), a.cols * a.elemSize()) != 0) return false;
  return true;
}

int count_different(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat d;
  cv::compare(a.reshape(1), b.reshape(1), d, cv::CMP_NE);
  return cv::countNonZero(d);
}

// A desk-like depth image: a slanted plane, boxes in front (edges), far and near patches
// (out of range), holes, a NaN and an infinity.
cv::Mat test_depth(uint64_t seed) {
  cv::Mat d(480, 640, CV_32FC1);
  cv::RNG rng(seed);
  for (int v = 0; v < d.rows; ++v)
    for (int u = 0; u < d.cols; ++u) d.at<float>(v, u) = static_cast<float>(0.5 + 0.002 * v + 0.0003 * u);
  for (int k = 0; k < 12; ++k) {
    const cv::Rect r(rng.uniform(0, 600), rng.uniform(0, 440), rng.uniform(5, 120), rng.uniform(5, 120));
    d(r & cv::Rect(0, 0, 640, 480)).setTo(rng.uniform(0.05f, 4.0f));
  }
  d(cv::Rect(300, 200, 10, 10)).setTo(0.0f);
  d.at<float>(100, 100) = std::numeric_limits<float>::quiet_NaN();
  d.at<float>(101, 300) = std::numeric_limits<float>::infinity();
  return d;
}
}  // namespace

TEST(NormalStream, SameDrawsAsCvRngFill) {
  for (uint64_t seed : {0ULL, 1ULL, 17ULL, 0xffffffffULL, 0xf8400000ffffffffULL, 0xffffffffffffffffULL,
                        0x123456789abcdefULL, 0xfff00000000000aaULL}) {
    for (int n : {1, 100, 4096, 4097, 640 * 480, 3 * 640 * 480}) {
      cv::Mat expected(1, n, CV_32F), got(1, n, CV_32F);
      cv::RNG(seed).fill(expected, cv::RNG::NORMAL, 0.0, 1.0);
      NormalStream s(seed);
      // in uneven pieces, as rows of different widths would draw them
      for (int i = 0, piece = 1; i < n; i += piece, piece = piece * 3 % 1000 + 1)
        s.fill(got.ptr<float>() + i, std::min(piece, n - i));
      EXPECT_TRUE(same_bits(expected, got)) << "seed " << seed << ", n " << n << ": "
                                            << count_different(expected, got) << " differ";
    }
  }
}

TEST(SensorNoiseFast, DepthEqualsTheReferenceBitForBit) {
  SensorNoiseSpec s;
  for (uint64_t seed : {1ULL, 2ULL, 99ULL, 0xffffffffffffffffULL}) {
    const cv::Mat d = test_depth(seed);
    EXPECT_TRUE(same_bits(invalidate_depth(d, s), reference::invalidate_depth(d, s))) << seed;
    const cv::Mat fast = apply_depth_noise(d, s, 525.0, seed), ref = reference::apply_depth_noise(d, s, 525.0, seed);
    EXPECT_TRUE(same_bits(fast, ref)) << "seed " << seed << ": " << count_different(fast, ref) << " differ";
  }
  SensorNoiseSpec no_quant;  // no disparity quantisation, relative edges, a wider range
  no_quant.disparity_step_px = 0.0;
  no_quant.edge_threshold_rel = 0.05;
  no_quant.max_range_m = 10.0;
  const cv::Mat d = test_depth(5);
  EXPECT_TRUE(same_bits(apply_depth_noise(d, no_quant, 600.0, 5), reference::apply_depth_noise(d, no_quant, 600.0, 5)));
  SensorNoiseSpec coarse;  // a coarse disparity step: many ties and rounding at the grid
  coarse.disparity_step_px = 1.0;
  coarse.depth_sigma_a = 0.0;
  coarse.depth_sigma_b = 0.0;
  EXPECT_TRUE(same_bits(apply_depth_noise(d, coarse, 525.0, 3), reference::apply_depth_noise(d, coarse, 525.0, 3)));
}

TEST(SensorNoiseFast, RgbEqualsTheReferenceBitForBit) {
  cv::Mat bgr(480, 640, CV_8UC3);
  cv::RNG(4).fill(bgr, cv::RNG::UNIFORM, 0, 256);
  bgr(cv::Rect(0, 0, 50, 50)).setTo(cv::Scalar(0, 0, 0));        // saturates low
  bgr(cv::Rect(50, 0, 50, 50)).setTo(cv::Scalar(255, 255, 255));  // and high
  for (double sigma : {2.0, 0.5, 40.0, 1e7}) {  // 1e7: beyond the fast rounding's range
    SensorNoiseSpec s;
    s.rgb_sigma = sigma;
    for (uint64_t seed : {1ULL, 12345ULL}) {
      const cv::Mat fast = apply_rgb_noise(bgr, s, seed), ref = reference::apply_rgb_noise(bgr, s, seed);
      EXPECT_TRUE(same_bits(fast, ref)) << "sigma " << sigma << " seed " << seed << ": "
                                        << count_different(fast, ref) << " differ";
    }
  }
}
