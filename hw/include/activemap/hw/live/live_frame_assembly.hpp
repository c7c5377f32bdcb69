#pragma once
// The device-independent half of a live RGB-D camera: a colour and a depth image as a
// driver hands them over (row-strided buffers it owns, device-clock timestamps) into an
// slam::RgbdFrame that owns its own buffers (colour CV_8UC3 BGR, depth CV_32F metres,
// 0 = no depth), and the pinhole intrinsics of a camera known by its field of view.
// hw::live::OpenNi2FrameSource uses it; it is tested with synthetic buffers, no device.
#include <array>
#include <cstdint>

#include "activemap/slam/frames/rgbd_frame.hpp"
#include "activemap/slam/geometry/pinhole_camera.hpp"
#include "activemap/slam/status.hpp"

namespace activemap::hw::live {

// An 8-bit RGB image (R, G, B per pixel) in a driver's buffer.
struct ColourImageView {
  const uint8_t* rgb = nullptr;
  int width = 0;              // px
  int height = 0;             // px
  int stride_bytes = 0;       // bytes from one row to the next (>= 3 * width)
  uint64_t timestamp_us = 0;  // device clock, microseconds
};

// A 16-bit depth image in a driver's buffer: depth along the optical axis in units of
// `metres_per_unit` (OpenNI2 DEPTH_1_MM: 0.001, DEPTH_100_UM: 0.0001); 0 = no depth.
struct DepthImageView {
  const uint16_t* depth = nullptr;
  int width = 0;
  int height = 0;
  int stride_bytes = 0;  // >= 2 * width
  double metres_per_unit = 0.001;
  uint64_t timestamp_us = 0;
};

// The depth image in metres (CV_32F, its own buffer): value * metres_per_unit, 0 stays 0.
// Bad input when the view is empty, its stride too short or the unit not positive.
Result<cv::Mat> depth_to_metres(const DepthImageView& depth);

// One frame from a colour and a depth image registered to it: BGR colour, depth in metres
// at the colour image's size (a depth image of the same aspect ratio but another size is
// resized nearest-neighbour: the registered depth of a lower depth mode), timestamp = the
// colour image's (s), depth_time_offset = depth - colour (s), K at the colour size. The
// frame owns its buffers. Bad input when a view is empty or malformed or the aspect ratios
// differ (depth that is not registered to this colour image).
Result<slam::RgbdFrame> assemble_live_frame(const ColourImageView& colour,
                                            const DepthImageView& depth,
                                            const slam::PinholeCamera& K,
                                            const std::array<double, 5>& distortion,
                                            uint64_t index);

// The pinhole intrinsics of a width x height image spanning hfov x vfov (rad): fx =
// (width / 2) / tan(hfov / 2), fy likewise, principal point at the image centre
// ((width - 1) / 2, (height - 1) / 2: pixel centres at integer coordinates). Bad input when
// a size is not positive or a field of view is not in (0, pi).
Result<slam::PinholeCamera> intrinsics_from_field_of_view(int width, int height, double hfov_rad,
                                                          double vfov_rad);

}  // namespace activemap::hw::live
