#pragma once
// The RGB-D sensor model of SPEC section 7, applied to a clean rendered frame:
// - depth: invalid (0) at depth discontinuities and outside [min_range, max_range];
//   Gaussian noise and disparity quantisation (d = fx b / z, rounded to a step of
//   disparity_step_px) such that the TOTAL standard deviation at depth z equals
//   sigma(z) = a + b (z - z0)^2: the Gaussian part has variance sigma(z)^2 - q(z)^2 / 12,
//   q(z) = z^2 step / (fx b) being the depth quantum (0 when the quantum alone exceeds it);
// - RGB: additive Gaussian noise per channel.
// All noise is drawn from OpenCV's cv::RNG seeded by the caller, one fill per image.
#include <cstdint>
#include <opencv2/core.hpp>

#include "activemap/hw/sim/scene.hpp"

namespace activemap::hw::sim {

// sigma(z) = a + b (z - z0)^2, metres.
double depth_sigma(const SensorNoiseSpec& s, double z_m);
// Depth quantum of the disparity quantisation at depth z (m); 0 when quantisation is off.
double depth_quantum(const SensorNoiseSpec& s, double fx_px, double z_m);

// Sets to 0 the pixels whose depth jumps to a 4-neighbour by more than
// max(edge_threshold_m, edge_threshold_rel * z), next to nothing (0), or out of range.
cv::Mat invalidate_depth(const cv::Mat& depth_m, const SensorNoiseSpec& s);

// Full depth model on a CV_32F depth image (metres, 0 = invalid). Returns a new image.
cv::Mat apply_depth_noise(const cv::Mat& depth_m, const SensorNoiseSpec& s, double fx_px,
                          uint64_t seed);

// Gaussian noise of sigma s.rgb_sigma (8-bit levels) on a CV_8UC3 image.
cv::Mat apply_rgb_noise(const cv::Mat& bgr, const SensorNoiseSpec& s, uint64_t seed);

}  // namespace activemap::hw::sim
