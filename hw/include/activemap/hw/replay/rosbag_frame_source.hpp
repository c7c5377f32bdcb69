#pragma once
// A ROS 1 bag (rosbag_storage) as an hw::FrameSource (docs/formats.md, "ROS bags"): the
// colour and depth images of two sensor_msgs/Image topics, paired by timestamp, with the
// intrinsics of a sensor_msgs/CameraInfo topic. Defaults are the TUM RGB-D bags' topics.
// open() scans the bag once (each image's header, size and encoding, not its pixels) and
// gives a bad-input error naming what is wrong: no such file, not a bag or a truncated
// one, a missing topic (with the topics the bag has), a topic of the wrong type, an
// encoding it cannot read (which), no or an uncalibrated camera info, nothing paired.
// next() decodes one pair; a message that cannot be decoded is a bad frame with its reason.
#include <array>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "activemap/hw/frame_source.hpp"
#include "activemap/slam/status.hpp"

namespace activemap::hw::replay {

struct RosbagTopics {
  std::string rgb =
      "/camera/rgb/image_color";  // sensor_msgs/Image: rgb8 | bgr8 | mono8 | rgba8 | bgra8
  std::string depth =
      "/camera/depth/image";  // sensor_msgs/Image: 16UC1 (mm) | 32FC1 (m), registered to colour
  std::string info = "/camera/rgb/camera_info";  // sensor_msgs/CameraInfo of the colour camera
};

struct RosbagReaderOptions {
  RosbagTopics topics;
  // Colour and depth are paired one-to-one, in time order, at most this far apart (s): the
  // most pairs, then the least total time difference (the TUM folders' rule). Unpaired
  // images are skipped.
  double max_dt_s = 0.02;
  int stride = 1;      // every stride-th pair
  int max_frames = 0;  // 0 = all
  // Intrinsics that replace the camera info's (e.g. TUM's calibrations: the TUM bags carry
  // the driver's default ones); width and height become the images'. The camera info
  // topic is then not needed.
  std::optional<slam::PinholeCamera> intrinsics;
  std::array<double, 5> distortion{0, 0, 0, 0, 0};  // with `intrinsics`: OpenCV k1 k2 p1 p2 k3
  // Rolling-shutter readout of the colour camera (s, first to last row), set on every
  // frame; 0 = global shutter (unknown camera). A Kinect (TUM's bags): 0.016.
  double rolling_shutter_s = 0.0;
};

// One colour-depth pair: header stamps (s; the bag's receive time when a header has none).
struct RosbagPair {
  double t_rgb = 0.0, t_depth = 0.0;
  size_t rgb_message = 0, depth_message = 0;  // positions on their topics, from 0
};

// A topic of the bag, as rosbag lists it.
struct RosbagTopicInfo {
  std::string topic, datatype;
  size_t messages = 0;
};

class RosbagFrameSource final : public FrameSource {
 public:
  static Result<RosbagFrameSource> open(const std::filesystem::path& file,
                                        const RosbagReaderOptions& options);
  RosbagFrameSource(RosbagFrameSource&&) noexcept;
  RosbagFrameSource& operator=(RosbagFrameSource&&) noexcept;
  ~RosbagFrameSource() override;

  std::string name() const override { return "bag:" + file_.string(); }
  slam::PinholeCamera intrinsics() const override { return K_; }
  FrameRead next() override;
  bool skip() override;
  std::optional<size_t> size() const override { return pairs_.size(); }

  const std::vector<RosbagPair>& pairs() const { return pairs_; }
  const std::vector<RosbagTopicInfo>& topics() const { return topics_; }
  const std::array<double, 5>& distortion() const { return distortion_; }
  // Recoverable problems found by open(): skipped images, an unused distortion model, ...
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  struct Bag;  // the open rosbag::Bag and the index of every image message
  RosbagFrameSource();
  std::filesystem::path file_;
  RosbagReaderOptions options_;
  std::unique_ptr<Bag> bag_;
  std::vector<RosbagPair> pairs_;
  std::vector<RosbagTopicInfo> topics_;
  slam::PinholeCamera K_;
  std::array<double, 5> distortion_{0, 0, 0, 0, 0};
  std::vector<std::string> warnings_;
  size_t cursor_ = 0;
};

// "/a (sensor_msgs/Image, 37 messages), /b (...)": the topics for an error message.
std::string topic_list_text(const std::vector<RosbagTopicInfo>& topics);

}  // namespace activemap::hw::replay
