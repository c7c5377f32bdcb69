#pragma once
// The sensor noise model as first written (whole-image cv::RNG fills, one pixel at a time in
// double): the reference the fast model of sensor_noise.hpp must equal bit for bit. For
// tests and benchmarks only.
#include <cstdint>
#include <opencv2/core.hpp>

#include "activemap/hw/sim/scene.hpp"

namespace activemap::hw::sim::reference {

cv::Mat invalidate_depth(const cv::Mat& depth_m, const SensorNoiseSpec& s);
cv::Mat apply_depth_noise(const cv::Mat& depth_m, const SensorNoiseSpec& s, double fx_px, uint64_t seed);
cv::Mat apply_rgb_noise(const cv::Mat& bgr, const SensorNoiseSpec& s, uint64_t seed);

}  // namespace activemap::hw::sim::reference
