#pragma once
// The two ROS 1 messages an RGB-D bag holds, sensor_msgs/Image and sensor_msgs/CameraInfo,
// as plain structs (the fields of their wire format, no ROS headers), and their
// conversions to and from the frames' images and intrinsics (docs/formats.md, "ROS bags"):
//   colour  rgb8 | bgr8 | mono8 | rgba8 | bgra8            -> CV_8UC3 BGR
//   depth   16UC1 (millimetres) | 32FC1 (metres)           -> CV_32F metres, 0 = no depth
//           (NaN, infinite and negative depth -> 0)
//   camera  K -> slam::PinholeCamera; D of the plumb_bob model (k1 k2 t1 t2 k3, OpenCV's
//           order) -> RgbdFrame::distortion; other models' D is ignored with a warning.
// The serialisation itself lives with rosbag_storage (hw/src/replay/ros_message_traits.hpp).
#include <array>
#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "activemap/slam/geometry/pinhole_camera.hpp"
#include "activemap/slam/status.hpp"

namespace activemap::hw::replay {

// std_msgs/Header.
struct RosHeader {
  uint32_t seq = 0;
  uint32_t sec = 0, nsec = 0;  // stamp
  std::string frame_id;
  double stamp_s() const { return sec + nsec * 1e-9; }
  void set_stamp(double t_s);  // t_s >= 0
};

// sensor_msgs/Image.
struct RosImage {
  RosHeader header;
  uint32_t height = 0, width = 0;  // px
  std::string encoding;            // "rgb8", "16UC1", ... (sensor_msgs/image_encodings.h)
  uint8_t is_bigendian = 0;
  uint32_t step = 0;          // bytes per row
  std::vector<uint8_t> data;  // step * height bytes
};

// sensor_msgs/CameraInfo (the region of interest and binning kept as read, not used).
struct RosCameraInfo {
  RosHeader header;
  uint32_t height = 0, width = 0;  // px, the calibrated size
  std::string distortion_model;    // "plumb_bob", "rational_polynomial", ...
  std::vector<double> D;
  std::array<double, 9> K{};  // row-major [fx 0 cx; 0 fy cy; 0 0 1]
  std::array<double, 9> R{};
  std::array<double, 12> P{};
  uint32_t binning_x = 0, binning_y = 0;
  uint32_t roi_x_offset = 0, roi_y_offset = 0, roi_height = 0, roi_width = 0;
  uint8_t roi_do_rectify = 0;
};

// Colour encodings read: rgb8 bgr8 mono8 rgba8 bgra8; depth: 16UC1 32FC1.
bool is_colour_encoding(const std::string& encoding);
bool is_depth_encoding(const std::string& encoding);

// The image as CV_8UC3 BGR (a copy). Bad input for another encoding or a buffer that does not
// hold step * height bytes of width pixels.
Result<cv::Mat> bgr_from_ros(const RosImage& image);
// The depth image as CV_32F metres (a copy; 0 where the sensor gave none).
Result<cv::Mat> depth_m_from_ros(const RosImage& image);

// A CV_8UC3 BGR image as rgb8, bgr8 or mono8 (grey); a CV_32F metre depth image as 32FC1
// (metres) or 16UC1 (millimetres, rounded; 0 for no depth and beyond 65.535 m). Throws
// std::invalid_argument for another encoding or image type (a programmer error).
RosImage ros_from_bgr(const cv::Mat& bgr, const std::string& encoding, double stamp_s);
RosImage ros_from_depth_m(const cv::Mat& depth_m, const std::string& encoding, double stamp_s);

struct CameraFromInfo {
  slam::PinholeCamera K;
  std::array<double, 5> distortion{0, 0, 0, 0, 0};  // OpenCV k1 k2 p1 p2 k3
  std::vector<std::string> warnings;                // a distortion model that is not used
};
// The intrinsics of a camera info; its width and height, when zero, are `image_width` and
// `image_height`. Bad input for an uncalibrated camera (K[0] = 0), non-finite or
// non-positive focal lengths, or a calibrated size that is not the images' size.
Result<CameraFromInfo> camera_from_ros(const RosCameraInfo& info, int image_width,
                                       int image_height);
// A camera info of intrinsics K (plumb_bob with `distortion`, R = I, P = [K | 0]).
RosCameraInfo ros_from_camera(const slam::PinholeCamera& K, const std::array<double, 5>& distortion,
                              double stamp_s);

}  // namespace activemap::hw::replay
