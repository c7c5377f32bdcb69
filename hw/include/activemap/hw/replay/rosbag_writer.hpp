#pragma once
// Writes a ROS 1 bag (rosbag_storage; uncompressed or LZ4 chunks) of sensor_msgs/Image and
// sensor_msgs/CameraInfo messages: what RosbagFrameSource reads, and what ROS tools read
// (the same data types and MD5 sums as sensor_msgs). The bag is written to FILE.part and
// renamed to FILE by close(), so an interrupted run leaves no half-written bag behind.
// Each message's bag time is its header stamp (which must be positive).
#include <filesystem>
#include <memory>
#include <string>

#include "activemap/hw/replay/ros_image_messages.hpp"
#include "activemap/hw/replay/rosbag_frame_source.hpp"
#include "activemap/slam/frames/rgbd_frame.hpp"
#include "activemap/slam/status.hpp"

namespace activemap::hw::replay {

struct RosbagFrameEncodings {
  std::string colour = "rgb8";  // rgb8 | bgr8 | mono8
  std::string depth = "32FC1";  // 32FC1 (metres) | 16UC1 (millimetres)
};

class RosbagWriter {
 public:
  // A failure when FILE.part cannot be created.
  static Result<RosbagWriter> create(const std::filesystem::path& file, bool lz4 = false);
  RosbagWriter(RosbagWriter&&) noexcept;
  RosbagWriter& operator=(RosbagWriter&&) noexcept;
  ~RosbagWriter();  // without close(): FILE.part is removed

  Status write(const std::string& topic, const RosImage& image);
  Status write(const std::string& topic, const RosCameraInfo& info);
  // A frame as colour (at frame.timestamp), depth (at timestamp + depth_time_offset) and
  // camera info (at timestamp) messages on `topics`.
  Status write_frame(const slam::RgbdFrame& frame, const RosbagTopics& topics,
                     const RosbagFrameEncodings& encodings = {});
  // Finishes the bag (its index) and renames it into place.
  Status close();

 private:
  struct Bag;
  RosbagWriter();
  std::filesystem::path file_;
  std::unique_ptr<Bag> bag_;
};

}  // namespace activemap::hw::replay
