// The device-independent half of the live camera: 16-bit depth units -> metres, colour +
// depth driver buffers (row padding, RGB order, device-clock microseconds) -> an RgbdFrame
// the sessions accept, and pinhole intrinsics from a field of view.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "activemap/hw/frame_source.hpp"
#include "activemap/hw/live/live_frame_assembly.hpp"

namespace {
using namespace activemap;
using namespace activemap::hw::live;

// A w x h RGB buffer with `pad` bytes after each row; pixel (x, y) = (x, y, x + y) mod 256.
std::vector<uint8_t> rgb_buffer(int w, int h, int pad) {
  std::vector<uint8_t> b(static_cast<size_t>((3 * w + pad) * h), 0xEE);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      uint8_t* p = &b[static_cast<size_t>(y * (3 * w + pad) + 3 * x)];
      p[0] = static_cast<uint8_t>(x);
      p[1] = static_cast<uint8_t>(y);
      p[2] = static_cast<uint8_t>(x + y);
    }
  return b;
}

// A w x h depth buffer with `pad_px` padding pixels per row; value = 500 + 10 x + y, 0 on
// the diagonal x == y (no depth), the padding 0xFFFF.
std::vector<uint16_t> depth_buffer(int w, int h, int pad_px) {
  std::vector<uint16_t> b(static_cast<size_t>((w + pad_px) * h), 0xFFFF);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      b[static_cast<size_t>(y * (w + pad_px) + x)] =
          x == y ? 0 : static_cast<uint16_t>(500 + 10 * x + y);
  return b;
}

slam::PinholeCamera camera() { return slam::PinholeCamera{0, 0, 300.0, 310.0, 15.5, 11.5}; }

TEST(DepthToMetres, ScalesEveryPixelByItsUnitAndKeepsZeroAsNoDepth) {
  const int w = 7, h = 5;
  const auto buf = depth_buffer(w, h, 3);
  for (const double unit : {1e-3, 1e-4}) {
    const auto m = depth_to_metres({buf.data(), w, h, 2 * (w + 3), unit, 0});
    ASSERT_TRUE(m.ok()) << m.why();
    ASSERT_EQ(m->type(), CV_32F);
    ASSERT_EQ(m->cols, w);
    ASSERT_EQ(m->rows, h);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const double want = x == y ? 0.0 : (500 + 10 * x + y) * unit;
        EXPECT_NEAR(m->at<float>(y, x), want, 1e-6) << x << "," << y;
      }
  }
}

TEST(DepthToMetres, RefusesAnEmptyViewAShortStrideAndABadUnit) {
  const auto buf = depth_buffer(4, 4, 0);
  EXPECT_EQ(depth_to_metres({nullptr, 4, 4, 8, 1e-3, 0}).status().kind(), ErrorKind::kBadInput);
  EXPECT_EQ(depth_to_metres({buf.data(), 4, 4, 6, 1e-3, 0}).status().kind(), ErrorKind::kBadInput);
  EXPECT_EQ(depth_to_metres({buf.data(), 4, 4, 8, 0.0, 0}).status().kind(), ErrorKind::kBadInput);
  EXPECT_EQ(depth_to_metres({buf.data(), 4, 4, 8, std::nan(""), 0}).status().kind(),
            ErrorKind::kBadInput);
}

TEST(AssembleLiveFrame, PaddedRgbAndMillimetresBecomeAFrameTheSessionsAccept) {
  const int w = 32, h = 24;
  const auto rgb = rgb_buffer(w, h, 5);
  const auto depth = depth_buffer(w, h, 4);
  const ColourImageView c{rgb.data(), w, h, 3 * w + 5, 1'000'033'000};
  const DepthImageView d{depth.data(), w, h, 2 * (w + 4), 1e-3, 1'000'041'000};
  const std::array<double, 5> dist{0.1, -0.2, 0.0, 0.0, 0.05};
  auto f = assemble_live_frame(c, d, camera(), dist, 7);
  ASSERT_TRUE(f.ok()) << f.why();
  EXPECT_TRUE(hw::check_frame(*f).ok()) << hw::check_frame(*f).why();
  EXPECT_EQ(f->index, 7u);
  EXPECT_NEAR(f->timestamp, 1000.033, 1e-9);
  EXPECT_NEAR(f->depth_time_offset, 0.008, 1e-9);
  EXPECT_EQ(f->K.width, w);
  EXPECT_EQ(f->K.height, h);
  EXPECT_EQ(f->K.fx, 300.0);
  EXPECT_EQ(f->distortion, dist);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const cv::Vec3b bgr = f->bgr.at<cv::Vec3b>(y, x);
      EXPECT_EQ(bgr[0], static_cast<uint8_t>(x + y));  // B <- the driver's third byte
      EXPECT_EQ(bgr[1], static_cast<uint8_t>(y));
      EXPECT_EQ(bgr[2], static_cast<uint8_t>(x));
      EXPECT_NEAR(f->depth.at<float>(y, x), x == y ? 0.0 : (500 + 10 * x + y) * 1e-3, 1e-6);
    }
}

TEST(AssembleLiveFrame, TheFrameOwnsItsBuffers) {
  const int w = 8, h = 6;
  auto rgb = rgb_buffer(w, h, 0);
  auto depth = depth_buffer(w, h, 0);
  auto f = assemble_live_frame({rgb.data(), w, h, 3 * w, 0}, {depth.data(), w, h, 2 * w, 1e-3, 0},
                               camera(), {}, 0);
  ASSERT_TRUE(f.ok()) << f.why();
  // The driver reuses its buffers for the next frame: the frame must not change.
  std::fill(rgb.begin(), rgb.end(), uint8_t{0});
  std::fill(depth.begin(), depth.end(), uint16_t{0});
  EXPECT_EQ(f->bgr.at<cv::Vec3b>(2, 5)[2], 5);
  EXPECT_NEAR(f->depth.at<float>(2, 5), (500 + 50 + 2) * 1e-3, 1e-6);
}

TEST(AssembleLiveFrame, DepthOfHalfTheSizeIsResizedNearestAndAnotherAspectRatioRefused) {
  const auto rgb = rgb_buffer(16, 12, 0);
  const auto depth = depth_buffer(8, 6, 0);
  auto f = assemble_live_frame({rgb.data(), 16, 12, 48, 0}, {depth.data(), 8, 6, 16, 1e-3, 0},
                               camera(), {}, 0);
  ASSERT_TRUE(f.ok()) << f.why();
  ASSERT_EQ(f->depth.cols, 16);
  ASSERT_EQ(f->depth.rows, 12);
  for (int y = 0; y < 12; ++y)
    for (int x = 0; x < 16; ++x) {
      const int sx = x / 2, sy = y / 2;  // nearest: each depth pixel covers 2 x 2 colour pixels
      EXPECT_NEAR(f->depth.at<float>(y, x), sx == sy ? 0.0 : (500 + 10 * sx + sy) * 1e-3, 1e-6)
          << x << "," << y;
    }
  const auto wide = depth_buffer(8, 4, 0);
  const auto refused = assemble_live_frame({rgb.data(), 16, 12, 48, 0},
                                           {wide.data(), 8, 4, 16, 1e-3, 0}, camera(), {}, 0);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.status().kind(), ErrorKind::kBadInput);
  EXPECT_NE(refused.why().find("8x4"), std::string::npos) << refused.why();
}

TEST(AssembleLiveFrame, RefusesAnEmptyOrShortColourImage) {
  const auto rgb = rgb_buffer(4, 4, 0);
  const auto depth = depth_buffer(4, 4, 0);
  const DepthImageView d{depth.data(), 4, 4, 8, 1e-3, 0};
  EXPECT_FALSE(assemble_live_frame({nullptr, 4, 4, 12, 0}, d, camera(), {}, 0).ok());
  EXPECT_FALSE(assemble_live_frame({rgb.data(), 4, 4, 11, 0}, d, camera(), {}, 0).ok());
  EXPECT_FALSE(
      assemble_live_frame({rgb.data(), 4, 4, 12, 0}, {nullptr, 4, 4, 8, 1e-3, 0}, camera(), {}, 0)
          .ok());
}

TEST(IntrinsicsFromFieldOfView, TheImageEdgesAreAtHalfTheFieldOfView) {
  // A PrimeSense colour camera: 640x480 over 62.7 x 48.6 deg (what its OpenNI2 driver reports).
  const double hfov = 62.7 * std::numbers::pi / 180, vfov = 48.6 * std::numbers::pi / 180;
  const auto K = intrinsics_from_field_of_view(640, 480, hfov, vfov);
  ASSERT_TRUE(K.ok()) << K.why();
  EXPECT_EQ(K->width, 640);
  EXPECT_EQ(K->height, 480);
  EXPECT_DOUBLE_EQ(K->cx, 319.5);
  EXPECT_DOUBLE_EQ(K->cy, 239.5);
  // A ray at half the horizontal field of view lands on the left / right image border
  // (x = -0.5 and 639.5: the outer edges of the border pixels), likewise vertically.
  const double t = std::tan(0.5 * hfov), s = std::tan(0.5 * vfov);
  EXPECT_NEAR(K->project({t, 0, 1})->x(), 639.5, 1e-9);
  EXPECT_NEAR(K->project({-t, 0, 1})->x(), -0.5, 1e-9);
  EXPECT_NEAR(K->project({0, s, 1})->y(), 479.5, 1e-9);
  EXPECT_NEAR(K->project({0, -s, 1})->y(), -0.5, 1e-9);
  // Near the usual PrimeSense / Kinect colour focal length (about 525 px at 640x480).
  EXPECT_NEAR(K->fx, 525.0, 10.0);
}

TEST(IntrinsicsFromFieldOfView, RefusesNoFieldOfViewAndNoSize) {
  // OpenNI2 reports 0 when a driver does not know its field of view.
  EXPECT_EQ(intrinsics_from_field_of_view(640, 480, 0.0, 0.0).status().kind(),
            ErrorKind::kBadInput);
  EXPECT_FALSE(intrinsics_from_field_of_view(640, 480, std::numbers::pi, 0.8).ok());
  EXPECT_FALSE(intrinsics_from_field_of_view(0, 480, 1.0, 0.8).ok());
  EXPECT_FALSE(intrinsics_from_field_of_view(640, 480, std::nan(""), 0.8).ok());
}

}  // namespace
