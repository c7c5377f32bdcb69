// The depth and RGB noise model against its formula.
#include <gtest/gtest.h>

#include <cmath>

#include "activemap/hw/sim/sensor_noise.hpp"

using namespace activemap::hw::sim;

namespace {
double measured_std(const cv::Mat& noisy, double z, int* valid) {
  double sum = 0, sum2 = 0;
  int n = 0;
  for (int v = 0; v < noisy.rows; ++v)
    for (int u = 0; u < noisy.cols; ++u) {
      const float d = noisy.at<float>(v, u);
      if (d <= 0) continue;
      sum += d - z;
      sum2 += (d - z) * (d - z);
      ++n;
    }
  *valid = n;
  const double mean = sum / n;
  return std::sqrt(sum2 / n - mean * mean);
}
}  // namespace

TEST(SensorNoise, SigmaFormula) {
  SensorNoiseSpec s;
  EXPECT_NEAR(depth_sigma(s, 0.4), 0.0012, 1e-12);
  EXPECT_NEAR(depth_sigma(s, 1.0), 0.0012 + 0.0019 * 0.36, 1e-12);
}

TEST(SensorNoise, MeasuredStdMatchesTheFormulaAtHalfAndOneMetre) {
  SensorNoiseSpec s;  // quantisation on: the total must still match the formula
  for (double z : {0.5, 1.0}) {
    const cv::Mat flat(480, 640, CV_32FC1, cv::Scalar(z));
    const cv::Mat noisy = apply_depth_noise(flat, s, 525.0, 17);
    int n = 0;
    const double sd = measured_std(noisy, z, &n);
    EXPECT_GT(n, 300000);  // a flat wall has no edges: all but the border... all valid
    EXPECT_NEAR(sd, depth_sigma(s, z), 0.1 * depth_sigma(s, z)) << "z = " << z;
  }
}

TEST(SensorNoise, DisparityQuantisationPutsDepthsOnTheDisparityGrid) {
  SensorNoiseSpec s;
  s.depth_sigma_a = 0.0;
  s.depth_sigma_b = 0.0;  // no Gaussian part: only quantisation
  const cv::Mat flat(10, 10, CV_32FC1, cv::Scalar(1.0f));
  const cv::Mat q = apply_depth_noise(flat, s, 525.0, 1);
  const double fb = 525.0 * s.baseline_m;
  const double d = fb / q.at<float>(5, 5);
  EXPECT_NEAR(d / s.disparity_step_px, std::round(d / s.disparity_step_px), 1e-3);
  EXPECT_NEAR(q.at<float>(5, 5), 1.0, depth_quantum(s, 525.0, 1.0));
}

TEST(SensorNoise, DepthEdgesAndOutOfRangeAreInvalid) {
  SensorNoiseSpec s;
  cv::Mat d(40, 40, CV_32FC1, cv::Scalar(0.8f));
  d(cv::Rect(20, 0, 20, 40)).setTo(0.6f);  // a 20 cm step at column 20
  d.at<float>(5, 5) = 5.0f;                // beyond max range
  d.at<float>(30, 5) = 0.05f;              // below min range
  const cv::Mat out = invalidate_depth(d, s);
  for (int v = 0; v < 40; ++v) {
    EXPECT_EQ(out.at<float>(v, 19), 0.0f);
    EXPECT_EQ(out.at<float>(v, 20), 0.0f);
    EXPECT_GT(out.at<float>(v, 10), 0.0f) << v;
    EXPECT_GT(out.at<float>(v, 30), 0.0f);
  }
  EXPECT_EQ(out.at<float>(5, 5), 0.0f);
  EXPECT_EQ(out.at<float>(30, 5), 0.0f);
  EXPECT_EQ(out.at<float>(5, 6), 0.0f);  // neighbour of a jump to 5 m
}

TEST(SensorNoise, SeededAndReproducible) {
  SensorNoiseSpec s;
  const cv::Mat flat(48, 64, CV_32FC1, cv::Scalar(0.7f));
  const cv::Mat a = apply_depth_noise(flat, s, 525.0, 99);
  const cv::Mat b = apply_depth_noise(flat, s, 525.0, 99);
  const cv::Mat c = apply_depth_noise(flat, s, 525.0, 100);
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(a, c, cv::NORM_INF), 0.0);
}

TEST(SensorNoise, RgbNoiseHasTheConfiguredSigma) {
  SensorNoiseSpec s;
  s.rgb_sigma = 3.0;
  const cv::Mat grey(200, 200, CV_8UC3, cv::Scalar(128, 128, 128));
  const cv::Mat noisy = apply_rgb_noise(grey, s, 5);
  cv::Mat diff;
  noisy.convertTo(diff, CV_64FC3, 1.0, -128.0);
  cv::Scalar mean, sd;
  cv::meanStdDev(diff.reshape(1), mean, sd);
  EXPECT_NEAR(sd[0], 3.0, 0.15);
  EXPECT_NEAR(mean[0], 0.0, 0.1);
}
