#pragma once
// ROS 1 message traits and serialisers of RosImage and RosCameraInfo
// (activemap/hw/replay/ros_image_messages.hpp), so that rosbag_storage reads and writes them
// as sensor_msgs/Image and sensor_msgs/CameraInfo: the same data type names, MD5 sums and
// wire format as Debian's libsensor-msgs-dev, whose generated headers do not compile as
// C++20 (they use std::allocator<void>::rebind, removed in C++20). RosImageHead reads an
// Image's header, size and encoding only (the open-time scan of a bag). Private to hw/.
#include <ros/message_traits.h>
#include <ros/serialization.h>

#include <cstring>
#include <vector>

#include "activemap/hw/replay/ros_image_messages.hpp"

namespace activemap::hw::replay {

// The first fields of a sensor_msgs/Image (deserialising stops after the encoding).
struct RosImageHead {
  RosHeader header;
  uint32_t height = 0, width = 0;
  std::string encoding;
};

namespace ros_definitions {
inline constexpr const char* kHeader =
    "================================================================================\n"
    "MSG: std_msgs/Header\n"
    "uint32 seq\n"
    "time stamp\n"
    "string frame_id\n";
inline const std::string kImage = std::string(
                                      "Header header\n"
                                      "uint32 height\n"
                                      "uint32 width\n"
                                      "string encoding\n"
                                      "uint8 is_bigendian\n"
                                      "uint32 step\n"
                                      "uint8[] data\n"
                                      "\n") +
                                  kHeader;
inline const std::string kCameraInfo =
    std::string(
        "Header header\n"
        "uint32 height\n"
        "uint32 width\n"
        "string distortion_model\n"
        "float64[] D\n"
        "float64[9]  K\n"
        "float64[9]  R\n"
        "float64[12] P\n"
        "uint32 binning_x\n"
        "uint32 binning_y\n"
        "RegionOfInterest roi\n"
        "\n") +
    kHeader +
    "================================================================================\n"
    "MSG: sensor_msgs/RegionOfInterest\n"
    "uint32 x_offset\n"
    "uint32 y_offset\n"
    "uint32 height\n"
    "uint32 width\n"
    "bool do_rectify\n";
}  // namespace ros_definitions

}  // namespace activemap::hw::replay

namespace ros::message_traits {

#define ACTIVEMAP_ROS_MESSAGE_TRAITS(TYPE, NAME, MD5, DEFINITION) \
  template <>                                                     \
  struct IsMessage<TYPE> : TrueType {};                           \
  template <>                                                     \
  struct IsMessage<const TYPE> : TrueType {};                     \
  template <>                                                     \
  struct HasHeader<TYPE> : TrueType {};                           \
  template <>                                                     \
  struct HasHeader<const TYPE> : TrueType {};                     \
  template <>                                                     \
  struct MD5Sum<TYPE> {                                           \
    static const char* value() { return MD5; }                    \
    static const char* value(const TYPE&) { return value(); }     \
  };                                                              \
  template <>                                                     \
  struct DataType<TYPE> {                                         \
    static const char* value() { return NAME; }                   \
    static const char* value(const TYPE&) { return value(); }     \
  };                                                              \
  template <>                                                     \
  struct Definition<TYPE> {                                       \
    static const char* value() { return DEFINITION; }             \
    static const char* value(const TYPE&) { return value(); }     \
  };

ACTIVEMAP_ROS_MESSAGE_TRAITS(activemap::hw::replay::RosImage, "sensor_msgs/Image",
                             "060021388200f6f0f447d0fcd9c64743",
                             activemap::hw::replay::ros_definitions::kImage.c_str())
ACTIVEMAP_ROS_MESSAGE_TRAITS(activemap::hw::replay::RosImageHead, "sensor_msgs/Image",
                             "060021388200f6f0f447d0fcd9c64743",
                             activemap::hw::replay::ros_definitions::kImage.c_str())
ACTIVEMAP_ROS_MESSAGE_TRAITS(activemap::hw::replay::RosCameraInfo, "sensor_msgs/CameraInfo",
                             "c9a58c1b0b154e0e6da7578cb991d214",
                             activemap::hw::replay::ros_definitions::kCameraInfo.c_str())
#undef ACTIVEMAP_ROS_MESSAGE_TRAITS

}  // namespace ros::message_traits

namespace ros::serialization {

// Variable-length arrays (uint32 count, then the elements, little endian as the host):
// roscpp_serialization's own vector serialiser uses std::allocator::rebind too.
namespace activemap_detail {
template <typename Stream, typename T>
inline void write_array(Stream& stream, const std::vector<T>& v) {
  stream.next(static_cast<uint32_t>(v.size()));
  if (!v.empty())
    std::memcpy(stream.advance(static_cast<uint32_t>(v.size() * sizeof(T))), v.data(),
                v.size() * sizeof(T));
}
template <typename Stream, typename T>
inline void read_array(Stream& stream, std::vector<T>& v) {
  uint32_t n = 0;
  stream.next(n);
  if (static_cast<uint64_t>(n) * sizeof(T) > stream.getLength()) throwStreamOverrun();
  v.resize(n);
  if (n > 0)
    std::memcpy(v.data(), stream.advance(static_cast<uint32_t>(n * sizeof(T))), n * sizeof(T));
}
template <typename T>
inline uint32_t array_length(const std::vector<T>& v) {
  return 4 + static_cast<uint32_t>(v.size() * sizeof(T));
}
}  // namespace activemap_detail

template <>
struct Serializer<activemap::hw::replay::RosHeader> {
  template <typename Stream, typename T>
  inline static void allInOne(Stream& stream, T m) {
    stream.next(m.seq);
    stream.next(m.sec);
    stream.next(m.nsec);
    stream.next(m.frame_id);
  }
  ROS_DECLARE_ALLINONE_SERIALIZER
};

template <>
struct Serializer<activemap::hw::replay::RosImageHead> {
  template <typename Stream, typename T>
  inline static void allInOne(Stream& stream, T m) {
    stream.next(m.header);
    stream.next(m.height);
    stream.next(m.width);
    stream.next(m.encoding);
  }
  ROS_DECLARE_ALLINONE_SERIALIZER
};

template <>
struct Serializer<activemap::hw::replay::RosImage> {
  template <typename Stream, typename T>
  inline static void fields(Stream& stream, T m) {  // everything but the data
    stream.next(m.header);
    stream.next(m.height);
    stream.next(m.width);
    stream.next(m.encoding);
    stream.next(m.is_bigendian);
    stream.next(m.step);
  }
  template <typename Stream>
  inline static void write(Stream& stream, const activemap::hw::replay::RosImage& m) {
    fields<Stream, const activemap::hw::replay::RosImage&>(stream, m);
    activemap_detail::write_array(stream, m.data);
  }
  template <typename Stream>
  inline static void read(Stream& stream, activemap::hw::replay::RosImage& m) {
    fields<Stream, activemap::hw::replay::RosImage&>(stream, m);
    activemap_detail::read_array(stream, m.data);
  }
  inline static uint32_t serializedLength(const activemap::hw::replay::RosImage& m) {
    LStream stream;
    fields<LStream, const activemap::hw::replay::RosImage&>(stream, m);
    return stream.getLength() + activemap_detail::array_length(m.data);
  }
};

template <>
struct Serializer<activemap::hw::replay::RosCameraInfo> {
  template <typename Stream, typename T>
  inline static void head(Stream& stream, T m) {  // up to the distortion model
    stream.next(m.header);
    stream.next(m.height);
    stream.next(m.width);
    stream.next(m.distortion_model);
  }
  template <typename Stream, typename T>
  inline static void tail(Stream& stream, T m) {  // after D; fixed-size arrays have no count
    for (auto& k : m.K) stream.next(k);
    for (auto& r : m.R) stream.next(r);
    for (auto& p : m.P) stream.next(p);
    stream.next(m.binning_x);
    stream.next(m.binning_y);
    stream.next(m.roi_x_offset);
    stream.next(m.roi_y_offset);
    stream.next(m.roi_height);
    stream.next(m.roi_width);
    stream.next(m.roi_do_rectify);
  }
  template <typename Stream>
  inline static void write(Stream& stream, const activemap::hw::replay::RosCameraInfo& m) {
    head<Stream, const activemap::hw::replay::RosCameraInfo&>(stream, m);
    activemap_detail::write_array(stream, m.D);
    tail<Stream, const activemap::hw::replay::RosCameraInfo&>(stream, m);
  }
  template <typename Stream>
  inline static void read(Stream& stream, activemap::hw::replay::RosCameraInfo& m) {
    head<Stream, activemap::hw::replay::RosCameraInfo&>(stream, m);
    activemap_detail::read_array(stream, m.D);
    tail<Stream, activemap::hw::replay::RosCameraInfo&>(stream, m);
  }
  inline static uint32_t serializedLength(const activemap::hw::replay::RosCameraInfo& m) {
    LStream stream;
    head<LStream, const activemap::hw::replay::RosCameraInfo&>(stream, m);
    tail<LStream, const activemap::hw::replay::RosCameraInfo&>(stream, m);
    return stream.getLength() + activemap_detail::array_length(m.D);
  }
};

}  // namespace ros::serialization
