#include "activemap/hw/sim/sensor_noise_reference.hpp"

#include <algorithm>
#include <cmath>

#include "activemap/hw/sim/sensor_noise.hpp"

namespace activemap::hw::sim::reference {

cv::Mat invalidate_depth(const cv::Mat& depth, const SensorNoiseSpec& s) {
  CV_Assert(depth.type() == CV_32FC1);
  cv::Mat out = depth.clone();
  const int H = depth.rows, W = depth.cols;
  for (int v = 0; v < H; ++v) {
    const float* row = depth.ptr<float>(v);
    float* o = out.ptr<float>(v);
    for (int u = 0; u < W; ++u) {
      const float z = row[u];
      if (!(z > 0.0f) || !std::isfinite(z) || z < s.min_range_m || z > s.max_range_m) {
        o[u] = 0.0f;
        continue;
      }
      const double thr = std::max(s.edge_threshold_m, s.edge_threshold_rel * z);
      const float nb[4] = {u > 0 ? row[u - 1] : z, u + 1 < W ? row[u + 1] : z,
                           v > 0 ? depth.ptr<float>(v - 1)[u] : z,
                           v + 1 < H ? depth.ptr<float>(v + 1)[u] : z};
      for (float n : nb) {
        if (!(n > 0.0f) || std::abs(n - z) > thr) {
          o[u] = 0.0f;
          break;
        }
      }
    }
  }
  return out;
}

cv::Mat apply_depth_noise(const cv::Mat& depth, const SensorNoiseSpec& s, double fx,
                          uint64_t seed) {
  cv::Mat out = reference::invalidate_depth(depth, s);
  // Standard normal draws for the whole image at once (OpenCV's seeded generator; a
  // per-pixel std::normal_distribution cost a fifth of an exploration's time).
  cv::Mat normal(out.size(), CV_32F);
  cv::RNG(seed).fill(normal, cv::RNG::NORMAL, 0.0, 1.0);
  const double fb = fx * s.baseline_m;
  const double step = s.disparity_step_px;
  for (int v = 0; v < out.rows; ++v) {
    float* o = out.ptr<float>(v);
    const float* n = normal.ptr<float>(v);
    for (int u = 0; u < out.cols; ++u) {
      const double z = o[u];
      if (z <= 0.0) continue;
      const double sigma = depth_sigma(s, z), q = depth_quantum(s, fx, z);
      const double var_gauss = std::max(0.0, sigma * sigma - q * q / 12.0);
      double zn = z + std::sqrt(var_gauss) * n[u];
      if (step > 0.0 && zn > 0.0) {
        const double d = std::round(fb / zn / step) * step;
        zn = d > 0.0 ? fb / d : 0.0;
      }
      o[u] = (zn >= s.min_range_m && zn <= s.max_range_m) ? static_cast<float>(zn) : 0.0f;
    }
  }
  return out;
}

cv::Mat apply_rgb_noise(const cv::Mat& bgr, const SensorNoiseSpec& s, uint64_t seed) {
  CV_Assert(bgr.type() == CV_8UC3);
  if (s.rgb_sigma <= 0.0) return bgr.clone();
  cv::Mat noise(bgr.size(), CV_32FC3);
  cv::RNG(seed).fill(noise, cv::RNG::NORMAL, 0.0, s.rgb_sigma);
  cv::Mat sum, out;
  bgr.convertTo(sum, CV_32FC3);
  sum += noise;
  sum.convertTo(out, CV_8UC3);  // rounded to nearest and saturated, per channel
  return out;
}

}  // namespace activemap::hw::sim::reference
