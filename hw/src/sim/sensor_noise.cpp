#include "activemap/hw/sim/sensor_noise.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "activemap/hw/sim/sensor_noise_normal_stream.hpp"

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
// std::round (halves away from zero), exactly, without a library call: the magic-number
// rint (ties to even) on |t| < 2^52, then the ties that went to the even floor go up.
inline double round_half_away(double t) {
  const double a = std::abs(t);
  double r = a < 4503599627370496.0 ? (a + 4503599627370496.0) - 4503599627370496.0 : a;
  if (r - a == -0.5) r += 1.0;
  return std::copysign(r, t);
}

// One row of invalidate_depth: `up`/`down` are the rows above/below (nullptr at the border,
// where the pixel itself stands in for the missing neighbour).
void invalidate_row(const float* up, const float* row, const float* down, int W, const SensorNoiseSpec& s,
                    float* out) {
  for (int u = 0; u < W; ++u) {
    const float z = row[u];
    if (!(z > 0.0f) || !std::isfinite(z) || z < s.min_range_m || z > s.max_range_m) {
      out[u] = 0.0f;
      continue;
    }
    const double thr = std::max(s.edge_threshold_m, s.edge_threshold_rel * z);
    const float nb[4] = {u > 0 ? row[u - 1] : z, u + 1 < W ? row[u + 1] : z, up ? up[u] : z, down ? down[u] : z};
    bool ok = true;
    for (float n : nb) ok &= (n > 0.0f) && !(std::abs(n - z) > thr);
    out[u] = ok ? z : 0.0f;
  }
}
}  // namespace

cv::Mat invalidate_depth(const cv::Mat& depth, const SensorNoiseSpec& s) {
  CV_Assert(depth.type() == CV_32FC1);
  cv::Mat out(depth.size(), CV_32FC1);
  const int H = depth.rows, W = depth.cols;
  for (int v = 0; v < H; ++v)
    invalidate_row(v > 0 ? depth.ptr<float>(v - 1) : nullptr, depth.ptr<float>(v),
                   v + 1 < H ? depth.ptr<float>(v + 1) : nullptr, W, s, out.ptr<float>(v));
  return out;
}

cv::Mat apply_depth_noise(const cv::Mat& depth, const SensorNoiseSpec& s, double fx, uint64_t seed) {
  CV_Assert(depth.type() == CV_32FC1);
  const int H = depth.rows, W = depth.cols;
  cv::Mat out(depth.size(), CV_32FC1);
  NormalStream normal(seed);  // the draws of cv::RNG(seed).fill(NORMAL, 0, 1), row by row
  std::vector<float> n(static_cast<size_t>(W));
  const double fb = fx * s.baseline_m;
  const double step = s.disparity_step_px;
  const bool quantise = step > 0.0;
  const double a = s.depth_sigma_a, b = s.depth_sigma_b, z0 = s.depth_sigma_z0;
  const double min_z = s.min_range_m, max_z = s.max_range_m;
  for (int v = 0; v < H; ++v) {
    float* o = out.ptr<float>(v);
    invalidate_row(v > 0 ? depth.ptr<float>(v - 1) : nullptr, depth.ptr<float>(v),
                   v + 1 < H ? depth.ptr<float>(v + 1) : nullptr, W, s, o);
    normal.fill(n.data(), W);
    for (int u = 0; u < W; ++u) {
      const double z = o[u];
      if (z <= 0.0) continue;
      // depth_sigma and depth_quantum, inlined with the same operations in the same order
      const double dz = z - z0;
      const double sigma = a + b * dz * dz;
      const double q = quantise ? z * z * step / fb : 0.0;
      const double var_gauss = std::max(0.0, sigma * sigma - q * q / 12.0);
      double zn = z + std::sqrt(var_gauss) * n[u];
      if (quantise && zn > 0.0) {
        const double d = round_half_away(fb / zn / step) * step;
        zn = d > 0.0 ? fb / d : 0.0;
      }
      o[u] = (zn >= min_z && zn <= max_z) ? static_cast<float>(zn) : 0.0f;
    }
  }
  return out;
}

cv::Mat apply_rgb_noise(const cv::Mat& bgr, const SensorNoiseSpec& s, uint64_t seed) {
  CV_Assert(bgr.type() == CV_8UC3);
  if (s.rgb_sigma <= 0.0) return bgr.clone();
  const int H = bgr.rows, W3 = bgr.cols * 3;
  cv::Mat out(bgr.size(), CV_8UC3);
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
