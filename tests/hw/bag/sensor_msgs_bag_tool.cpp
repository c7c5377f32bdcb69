// The interoperability check's other side, built with Debian's own generated sensor_msgs
// headers (libsensor-msgs-dev), which compile as C++17 only:
//   sensor_msgs_bag_tool write FILE   two frames (4x3 rgb8 colour, 32FC1 depth, camera info),
//                                     pixel values from their position (see
//                                     test_sensor_msgs_interop.cpp)
//   sensor_msgs_bag_tool read FILE    one line per message of the bag, its fields as sensor_msgs
//   reads them
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>

#include <cstdio>
#include <cstring>
#include <string>

namespace {

int write_bag(const char* file) {
  rosbag::Bag bag(file, rosbag::bagmode::Write);
  for (int i = 0; i < 2; ++i) {
    const ros::Time t(50.0 + 0.1 * i);
    sensor_msgs::Image rgb;
    rgb.header.stamp = t;
    rgb.header.frame_id = "rgb";
    rgb.height = 3;
    rgb.width = 4;
    rgb.encoding = "rgb8";
    rgb.step = 12;
    for (int k = 0; k < 36; ++k) rgb.data.push_back(static_cast<uint8_t>(10 * i + k));
    bag.write("/camera/rgb/image_color", t, rgb);
    sensor_msgs::Image depth;
    depth.header.stamp = t + ros::Duration(0.004);
    depth.height = 3;
    depth.width = 4;
    depth.encoding = "32FC1";
    depth.step = 16;
    for (int k = 0; k < 12; ++k) {
      const float z = 1.0f + 0.25f * k + i;
      uint8_t b[4];
      std::memcpy(b, &z, 4);
      depth.data.insert(depth.data.end(), b, b + 4);
    }
    bag.write("/camera/depth/image", depth.header.stamp, depth);
    sensor_msgs::CameraInfo info;
    info.header.stamp = t;
    info.height = 3;
    info.width = 4;
    info.distortion_model = "plumb_bob";
    info.D = {0.1, -0.2, 0.0, 0.0, 0.05};
    info.K = {5.0, 0, 1.5, 0, 6.0, 1.0, 0, 0, 1};
    bag.write("/camera/rgb/camera_info", t, info);
  }
  bag.close();
  return 0;
}

int read_bag(const char* file) {
  rosbag::Bag bag(file, rosbag::bagmode::Read);
  rosbag::View view(bag);
  for (const rosbag::MessageInstance& m : view) {
    if (auto im = m.instantiate<sensor_msgs::Image>()) {
      unsigned sum = 0;
      for (uint8_t b : im->data) sum += b;
      std::printf("image %s t %.6f %ux%u %s step %u bytes %zu sum %u\n", m.getTopic().c_str(),
                  im->header.stamp.toSec(), im->width, im->height, im->encoding.c_str(), im->step,
                  im->data.size(), sum);
    } else if (auto info = m.instantiate<sensor_msgs::CameraInfo>()) {
      std::printf("info %s t %.6f %ux%u %s D %zu fx %.3f fy %.3f cx %.3f cy %.3f\n",
                  m.getTopic().c_str(), info->header.stamp.toSec(), info->width, info->height,
                  info->distortion_model.c_str(), info->D.size(), info->K[0], info->K[4],
                  info->K[2], info->K[5]);
    } else {
      std::printf("other %s %s\n", m.getTopic().c_str(), m.getDataType().c_str());
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: sensor_msgs_bag_tool write|read FILE\n");
    return 2;
  }
  try {
    if (std::string(argv[1]) == "write") return write_bag(argv[2]);
    if (std::string(argv[1]) == "read") return read_bag(argv[2]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sensor_msgs_bag_tool: %s\n", e.what());
    return 1;
  }
  return 2;
}
