#include "activemap/hw/live/live_frame_assembly.hpp"

#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <string>

namespace activemap::hw::live {

namespace {
std::string size_text(int w, int h) { return std::to_string(w) + "x" + std::to_string(h); }
}  // namespace

Result<cv::Mat> depth_to_metres(const DepthImageView& d) {
  if (!d.depth || d.width <= 0 || d.height <= 0)
    return Status::bad_input("depth image is empty (" + size_text(d.width, d.height) + ")");
  if (d.stride_bytes < 2 * d.width || d.stride_bytes % 2 != 0)
    return Status::bad_input("depth image stride " + std::to_string(d.stride_bytes) +
                             " bytes is not a whole row of " + std::to_string(d.width) +
                             " 16-bit pixels");
  if (!(d.metres_per_unit > 0.0) || !std::isfinite(d.metres_per_unit))
    return Status::bad_input("depth unit must be > 0 m, got " + std::to_string(d.metres_per_unit));
  // A header over the driver's buffer (not copied), converted into a new CV_32F buffer:
  // 0 * unit = 0, so "no depth" stays 0.
  const cv::Mat raw(d.height, d.width, CV_16UC1, const_cast<uint16_t*>(d.depth),
                    static_cast<size_t>(d.stride_bytes));
  cv::Mat metres;
  raw.convertTo(metres, CV_32F, d.metres_per_unit);
  return metres;
}

Result<slam::RgbdFrame> assemble_live_frame(const ColourImageView& c, const DepthImageView& d,
                                            const slam::PinholeCamera& K,
                                            const std::array<double, 5>& distortion,
                                            uint64_t index) {
  if (!c.rgb || c.width <= 0 || c.height <= 0)
    return Status::bad_input("colour image is empty (" + size_text(c.width, c.height) + ")");
  if (c.stride_bytes < 3 * c.width)
    return Status::bad_input("colour image stride " + std::to_string(c.stride_bytes) +
                             " bytes is shorter than a row of " + std::to_string(c.width) +
                             " RGB pixels");
  auto metres = depth_to_metres(d);
  if (!metres) return metres.status();
  // Same aspect ratio (integer cross-multiplication: 320x240 against 640x480 is fine).
  if (static_cast<int64_t>(d.width) * c.height != static_cast<int64_t>(d.height) * c.width)
    return Status::bad_input("depth image " + size_text(d.width, d.height) +
                             " does not cover colour image " + size_text(c.width, c.height) +
                             " (another aspect ratio: not registered to it)");
  slam::RgbdFrame f;
  f.index = index;
  f.timestamp = static_cast<double>(c.timestamp_us) * 1e-6;
  f.depth_time_offset =
      (static_cast<double>(d.timestamp_us) - static_cast<double>(c.timestamp_us)) * 1e-6;  // signed
  const cv::Mat rgb(c.height, c.width, CV_8UC3, const_cast<uint8_t*>(c.rgb),
                    static_cast<size_t>(c.stride_bytes));
  cv::cvtColor(rgb, f.bgr, cv::COLOR_RGB2BGR);  // a new buffer
  if (d.width == c.width)
    f.depth = std::move(*metres);
  else
    cv::resize(*metres, f.depth, cv::Size(c.width, c.height), 0, 0,
               cv::INTER_NEAREST);  // never blends 0 with depth
  f.K = K;
  f.K.width = c.width;
  f.K.height = c.height;
  f.distortion = distortion;
  return f;
}

Result<slam::PinholeCamera> intrinsics_from_field_of_view(int width, int height, double hfov_rad,
                                                          double vfov_rad) {
  if (width <= 0 || height <= 0)
    return Status::bad_input("image size " + size_text(width, height) + " is not positive");
  auto in_range = [](double a) { return std::isfinite(a) && a > 0.0 && a < std::numbers::pi; };
  if (!in_range(hfov_rad) || !in_range(vfov_rad))
    return Status::bad_input("field of view " + std::to_string(hfov_rad) + " x " +
                             std::to_string(vfov_rad) + " rad is not in (0, pi)");
  slam::PinholeCamera K;
  K.width = width;
  K.height = height;
  K.fx = 0.5 * width / std::tan(0.5 * hfov_rad);
  K.fy = 0.5 * height / std::tan(0.5 * vfov_rad);
  K.cx = 0.5 * (width - 1);
  K.cy = 0.5 * (height - 1);
  return K;
}

}  // namespace activemap::hw::live
