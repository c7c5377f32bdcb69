#include "activemap/hw/replay/rosbag_writer.hpp"

#include <rosbag/bag.h>

#include "ros_message_traits.hpp"

namespace activemap::hw::replay {

namespace fs = std::filesystem;

struct RosbagWriter::Bag {
  rosbag::Bag bag;
  fs::path part;
  bool open = false;
};

RosbagWriter::RosbagWriter() = default;
RosbagWriter::RosbagWriter(RosbagWriter&&) noexcept = default;
RosbagWriter& RosbagWriter::operator=(RosbagWriter&&) noexcept = default;

RosbagWriter::~RosbagWriter() {
  if (!bag_ || !bag_->open) return;
  try {
    bag_->bag.close();
  } catch (const std::exception&) {
  }
  std::error_code ec;
  fs::remove(bag_->part, ec);
}

Result<RosbagWriter> RosbagWriter::create(const fs::path& file, bool lz4) {
  RosbagWriter w;
  w.file_ = file;
  w.bag_ = std::make_unique<Bag>();
  w.bag_->part = file.string() + ".part";
  try {
    w.bag_->bag.open(w.bag_->part.string(), rosbag::bagmode::Write);
    if (lz4) w.bag_->bag.setCompression(rosbag::compression::LZ4);
  } catch (const std::exception& e) {
    return Status::failure(file.string() + ": cannot write a bag (" + e.what() + ")");
  }
  w.bag_->open = true;
  return w;
}

namespace {
template <class Message>
Status write_message(rosbag::Bag& bag, bool open, const std::string& topic, const Message& m) {
  if (!open) return Status::failure("the bag is closed");
  if (m.header.sec == 0 && m.header.nsec == 0)
    return Status::bad_input(topic + ": a message needs a positive header stamp");
  try {
    bag.write(topic, ros::Time(m.header.sec, m.header.nsec), m);
  } catch (const std::exception& e) {
    return Status::failure(topic + ": " + e.what());
  }
  return {};
}
}  // namespace

Status RosbagWriter::write(const std::string& topic, const RosImage& image) {
  if (!bag_) return Status::failure("the bag is closed");
  return write_message(bag_->bag, bag_->open, topic, image);
}

Status RosbagWriter::write(const std::string& topic, const RosCameraInfo& info) {
  if (!bag_) return Status::failure("the bag is closed");
  return write_message(bag_->bag, bag_->open, topic, info);
}

Status RosbagWriter::write_frame(const slam::RgbdFrame& f, const RosbagTopics& topics,
                                 const RosbagFrameEncodings& enc) {
  if (f.bgr.type() != CV_8UC3 || f.depth.type() != CV_32FC1)
    return Status::bad_input("write_frame: the frame's images are not CV_8UC3 and CV_32F");
  if (!(f.timestamp > 0.0) || !(f.timestamp + f.depth_time_offset > 0.0))
    return Status::bad_input("write_frame: the frame's timestamps must be positive");
  if (enc.colour != "rgb8" && enc.colour != "bgr8" && enc.colour != "mono8")
    return Status::bad_input("write_frame: colour encoding '" + enc.colour +
                             "' is not rgb8, bgr8 or mono8");
  if (!is_depth_encoding(enc.depth))
    return Status::bad_input("write_frame: depth encoding '" + enc.depth +
                             "' is not 16UC1 or 32FC1");
  Status s = write(topics.rgb, ros_from_bgr(f.bgr, enc.colour, f.timestamp));
  if (s)
    s = write(topics.depth,
              ros_from_depth_m(f.depth, enc.depth, f.timestamp + f.depth_time_offset));
  if (s) s = write(topics.info, ros_from_camera(f.K, f.distortion, f.timestamp));
  return s;
}

Status RosbagWriter::close() {
  if (!bag_ || !bag_->open) return Status::failure(file_.string() + ": the bag is already closed");
  try {
    bag_->bag.close();
  } catch (const std::exception& e) {
    return Status::failure(file_.string() + ": " + e.what());
  }
  bag_->open = false;
  std::error_code ec;
  fs::rename(bag_->part, file_, ec);
  if (ec)
    return Status::failure(file_.string() + ": cannot rename " + bag_->part.string() + " (" +
                           ec.message() + ")");
  return {};
}

}  // namespace activemap::hw::replay
