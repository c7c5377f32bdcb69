#include "activemap/hw/sim/sensor_noise.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "activemap/hw/sim/sensor_noise_normal_stream.hpp"
#include "activemap/render/recycled_images.hpp"
#include "activemap/hw/sim/sensor_noise_reference.hpp"
#include "sensor_noise_depth_row.hpp"

// Bit for bit the model of sensor_noise_reference.cpp (tests/hw/test_sensor_noise_fast.cpp
// checks it), faster: one pass over the image, a row at a time (edges, range, noise), the
// normal draws of NormalStream in a row buffer instead of whole-image matrices, and the same
// double arithmetic without the libm call of std::round.

namespace activemap::hw::sim {

double depth_sigma(const SensorNoiseSpec& s, double z) {
  const double dz = z - s.depth_sigma_z0;
  return s.depth_sigma_a + s.depth_sigma_b * dz * dz;
}

double depth_quantum(const SensorNoiseSpec& s, double fx, double z) {
  if (s.disparity_step_px <= 0.0) return 0.0;
  return z * z * s.disparity_step_px / (fx * s.baseline_m);
}

namespace {
// One row of invalidate_depth (the border rows stand in for their missing neighbours).
void invalidate_row(const cv::Mat& depth, int v, const SensorNoiseSpec& s, float* out) {
  const float* row = depth.ptr<float>(v);
  const float* up = v > 0 ? depth.ptr<float>(v - 1) : row;
  const float* down = v + 1 < depth.rows ? depth.ptr<float>(v + 1) : row;
  detail::invalidate_depth_row(up, row, down, depth.cols, s.min_range_m, s.max_range_m, s.edge_threshold_m,
                               s.edge_threshold_rel, out);
}
}  // namespace

cv::Mat invalidate_depth(const cv::Mat& depth, const SensorNoiseSpec& s) {
  CV_Assert(depth.type() == CV_32FC1);
  cv::Mat out(depth.size(), CV_32FC1);
  for (int v = 0; v < depth.rows; ++v) invalidate_row(depth, v, s, out.ptr<float>(v));
  return out;
}

cv::Mat apply_depth_noise(const cv::Mat& depth, const SensorNoiseSpec& s, double fx, uint64_t seed) {
  CV_Assert(depth.type() == CV_32FC1);
  // A NaN step quantises nothing yet makes the quantum NaN: only the reference does that case.
  if (std::isnan(s.disparity_step_px)) return reference::apply_depth_noise(depth, s, fx, seed);
  const int H = depth.rows, W = depth.cols;
  cv::Mat out = render::recycled_image(H, W, CV_32FC1);
  NormalStream normal(seed);  // the draws of cv::RNG(seed).fill(NORMAL, 0, 1), row by row
  std::vector<float> n(static_cast<size_t>(W));
  detail::DepthRowModel m;
  m.sigma_a = s.depth_sigma_a;
  m.sigma_b = s.depth_sigma_b;
  m.sigma_z0 = s.depth_sigma_z0;
  m.fb = fx * s.baseline_m;
  m.step = s.disparity_step_px;
  m.quantise = m.step > 0.0;
  m.min_z = s.min_range_m;
  m.max_z = s.max_range_m;
  std::vector<float> valid(static_cast<size_t>(W));
  for (int v = 0; v < H; ++v) {
    invalidate_row(depth, v, s, valid.data());
    normal.fill(n.data(), W);
    detail::depth_noise_row(valid.data(), n.data(), W, m, out.ptr<float>(v));
  }
  return out;
}

cv::Mat apply_rgb_noise(const cv::Mat& bgr, const SensorNoiseSpec& s, uint64_t seed) {
  CV_Assert(bgr.type() == CV_8UC3);
  if (s.rgb_sigma <= 0.0) return bgr.clone();
  const int H = bgr.rows, W3 = bgr.cols * 3;
  cv::Mat out = render::recycled_image(H, bgr.cols, CV_8UC3);
  NormalStream normal(seed);
  std::vector<float> n(static_cast<size_t>(W3));
  const float sigma = static_cast<float>(s.rgb_sigma);  // cv::RNG::fill's float parameters
  // level + noise, rounded to nearest (ties to even, as convertTo) and saturated; the
  // magic-number rint is exact while |level + noise| < 2^22 (a normal draw is below 30).
  const bool magic_ok = 30.0 * s.rgb_sigma + 256.0 < 4194304.0;
  for (int v = 0; v < H; ++v) {
    const uint8_t* in = bgr.ptr<uint8_t>(v);
    uint8_t* o = out.ptr<uint8_t>(v);
    normal.fill(n.data(), W3);
    if (magic_ok) {
      for (int i = 0; i < W3; ++i) {
        const float x = static_cast<float>(in[i]) + (n[i] * sigma + 0.0f);
        const float r = (x + 12582912.0f) - 12582912.0f;
        o[i] = static_cast<uint8_t>(std::clamp(r, 0.0f, 255.0f));
      }
    } else {
      for (int i = 0; i < W3; ++i)
        o[i] = cv::saturate_cast<uint8_t>(static_cast<float>(in[i]) + (n[i] * sigma + 0.0f));
    }
  }
  return out;
}

}  // namespace activemap::hw::sim
