#include "activemap/hw/replay/ros_image_messages.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <stdexcept>

namespace activemap::hw::replay {

void RosHeader::set_stamp(double t_s) {
  const double whole = std::floor(t_s);
  sec = static_cast<uint32_t>(whole);
  nsec = static_cast<uint32_t>(std::llround((t_s - whole) * 1e9));
  if (nsec >= 1000000000u) {
    ++sec;
    nsec -= 1000000000u;
  }
}

namespace {

struct EncodingInfo {
  int channels;
  int bytes_per_channel;
};

std::optional<EncodingInfo> encoding_info(const std::string& e) {
  if (e == "rgb8" || e == "bgr8") return EncodingInfo{3, 1};
  if (e == "rgba8" || e == "bgra8") return EncodingInfo{4, 1};
  if (e == "mono8") return EncodingInfo{1, 1};
  if (e == "16UC1") return EncodingInfo{1, 2};
  if (e == "32FC1") return EncodingInfo{1, 4};
  return std::nullopt;
}

std::string size_text(uint32_t w, uint32_t h) {
  return std::to_string(w) + "x" + std::to_string(h);
}

// The image's rows packed into a Mat of `type` (a copy), bytes swapped to little endian when
// the message is big-endian. Bad input when the buffer is short.
Result<cv::Mat> packed(const RosImage& im, int type, const EncodingInfo& info) {
  if (im.width == 0 || im.height == 0)
    return Status::bad_input("empty " + im.encoding + " image (0 px)");
  const size_t row_bytes = static_cast<size_t>(im.width) * info.channels * info.bytes_per_channel;
  if (im.step < row_bytes)
    return Status::bad_input(im.encoding + " image " + size_text(im.width, im.height) + ": step " +
                             std::to_string(im.step) + " bytes is less than a row (" +
                             std::to_string(row_bytes) + " bytes)");
  const size_t need = static_cast<size_t>(im.step) * (im.height - 1) + row_bytes;
  if (im.data.size() < need)
    return Status::bad_input(im.encoding + " image " + size_text(im.width, im.height) + ": " +
                             std::to_string(im.data.size()) + " bytes of data, " +
                             std::to_string(need) + " needed");
  cv::Mat out(static_cast<int>(im.height), static_cast<int>(im.width), type);
  for (int r = 0; r < out.rows; ++r) {
    std::memcpy(out.ptr(r), im.data.data() + static_cast<size_t>(r) * im.step, row_bytes);
    if (im.is_bigendian && info.bytes_per_channel > 1) {
      uint8_t* p = out.ptr(r);
      for (size_t k = 0; k < row_bytes; k += static_cast<size_t>(info.bytes_per_channel))
        std::reverse(p + k, p + k + info.bytes_per_channel);
    }
  }
  return out;
}

}  // namespace

bool is_colour_encoding(const std::string& e) {
  return e == "rgb8" || e == "bgr8" || e == "mono8" || e == "rgba8" || e == "bgra8";
}
bool is_depth_encoding(const std::string& e) { return e == "16UC1" || e == "32FC1"; }

Result<cv::Mat> bgr_from_ros(const RosImage& im) {
  if (!is_colour_encoding(im.encoding))
    return Status::bad_input("colour encoding '" + im.encoding +
                             "' is not one of rgb8, bgr8, mono8, rgba8, bgra8");
  const auto info = *encoding_info(im.encoding);
  auto raw = packed(im, CV_8UC(info.channels), info);
  if (!raw) return raw.status();
  cv::Mat bgr;
  if (im.encoding == "bgr8")
    bgr = *raw;
  else if (im.encoding == "rgb8")
    cv::cvtColor(*raw, bgr, cv::COLOR_RGB2BGR);
  else if (im.encoding == "mono8")
    cv::cvtColor(*raw, bgr, cv::COLOR_GRAY2BGR);
  else if (im.encoding == "rgba8")
    cv::cvtColor(*raw, bgr, cv::COLOR_RGBA2BGR);
  else
    cv::cvtColor(*raw, bgr, cv::COLOR_BGRA2BGR);
  return bgr;
}

Result<cv::Mat> depth_m_from_ros(const RosImage& im) {
  if (!is_depth_encoding(im.encoding))
    return Status::bad_input("depth encoding '" + im.encoding +
                             "' is not 16UC1 (millimetres) or 32FC1 (metres)");
  const auto info = *encoding_info(im.encoding);
  auto raw = packed(im, im.encoding == "16UC1" ? CV_16UC1 : CV_32FC1, info);
  if (!raw) return raw.status();
  cv::Mat depth;
  if (im.encoding == "16UC1") {
    raw->convertTo(depth, CV_32F, 1e-3);
    return depth;
  }
  depth = *raw;
  for (int r = 0; r < depth.rows; ++r) {
    float* p = depth.ptr<float>(r);
    for (int c = 0; c < depth.cols; ++c)
      if (!std::isfinite(p[c]) || p[c] < 0.0f) p[c] = 0.0f;
  }
  return depth;
}

RosImage ros_from_bgr(const cv::Mat& bgr, const std::string& encoding, double stamp_s) {
  if (bgr.type() != CV_8UC3) throw std::invalid_argument("ros_from_bgr: the image is not CV_8UC3");
  cv::Mat out;
  if (encoding == "bgr8")
    out = bgr;
  else if (encoding == "rgb8")
    cv::cvtColor(bgr, out, cv::COLOR_BGR2RGB);
  else if (encoding == "mono8")
    cv::cvtColor(bgr, out, cv::COLOR_BGR2GRAY);
  else
    throw std::invalid_argument("ros_from_bgr: encoding '" + encoding +
                                "' is not rgb8, bgr8 or mono8");
  RosImage im;
  im.header.set_stamp(stamp_s);
  im.height = static_cast<uint32_t>(out.rows);
  im.width = static_cast<uint32_t>(out.cols);
  im.encoding = encoding;
  im.step = static_cast<uint32_t>(out.cols * out.elemSize());
  im.data.resize(static_cast<size_t>(im.step) * im.height);
  for (int r = 0; r < out.rows; ++r)
    std::memcpy(im.data.data() + static_cast<size_t>(r) * im.step, out.ptr(r), im.step);
  return im;
}

RosImage ros_from_depth_m(const cv::Mat& depth_m, const std::string& encoding, double stamp_s) {
  if (depth_m.type() != CV_32FC1)
    throw std::invalid_argument("ros_from_depth_m: the image is not CV_32F");
  cv::Mat out;
  if (encoding == "32FC1") {
    out = depth_m;
  } else if (encoding == "16UC1") {
    out.create(depth_m.size(), CV_16UC1);
    for (int r = 0; r < depth_m.rows; ++r)
      for (int c = 0; c < depth_m.cols; ++c) {
        const float z = depth_m.at<float>(r, c);
        const double mm = std::isfinite(z) && z > 0.0f ? std::round(z * 1e3) : 0.0;
        out.at<uint16_t>(r, c) = mm <= 65535.0 ? static_cast<uint16_t>(mm) : 0;
      }
  } else {
    throw std::invalid_argument("ros_from_depth_m: encoding '" + encoding +
                                "' is not 16UC1 or 32FC1");
  }
  RosImage im;
  im.header.set_stamp(stamp_s);
  im.height = static_cast<uint32_t>(out.rows);
  im.width = static_cast<uint32_t>(out.cols);
  im.encoding = encoding;
  im.step = static_cast<uint32_t>(out.cols * out.elemSize());
  im.data.resize(static_cast<size_t>(im.step) * im.height);
  for (int r = 0; r < out.rows; ++r)
    std::memcpy(im.data.data() + static_cast<size_t>(r) * im.step, out.ptr(r), im.step);
  return im;
}

Result<CameraFromInfo> camera_from_ros(const RosCameraInfo& info, int image_width,
                                       int image_height) {
  const auto& K = info.K;
  if (K[0] == 0.0)
    return Status::bad_input(
        "the camera info is uncalibrated (K[0] = 0): no intrinsics in the bag");
  for (double k : K)
    if (!std::isfinite(k)) return Status::bad_input("the camera info's K is not finite");
  if (!(K[0] > 0.0 && K[4] > 0.0))
    return Status::bad_input("the camera info's focal lengths K[0], K[4] are not positive");
  CameraFromInfo out;
  out.K.fx = K[0];
  out.K.fy = K[4];
  out.K.cx = K[2];
  out.K.cy = K[5];
  out.K.width = info.width > 0 ? static_cast<int>(info.width) : image_width;
  out.K.height = info.height > 0 ? static_cast<int>(info.height) : image_height;
  if (out.K.width != image_width || out.K.height != image_height)
    return Status::bad_input("the camera info is for " + std::to_string(out.K.width) + "x" +
                             std::to_string(out.K.height) + " images, the colour images are " +
                             std::to_string(image_width) + "x" + std::to_string(image_height));
  bool any = false;
  for (double d : info.D) any = any || d != 0.0;
  if (!any) return out;
  if ((info.distortion_model == "plumb_bob" || info.distortion_model.empty()) &&
      info.D.size() <= 5) {
    for (size_t i = 0; i < info.D.size(); ++i) {
      if (!std::isfinite(info.D[i]))
        return Status::bad_input("the camera info's distortion D is not finite");
      out.distortion[i] = info.D[i];
    }
  } else {
    out.warnings.push_back(
        "camera info: distortion model '" + info.distortion_model + "' with " +
        std::to_string(info.D.size()) +
        " coefficients is not used (only plumb_bob is); the images are taken as undistorted");
  }
  return out;
}

RosCameraInfo ros_from_camera(const slam::PinholeCamera& K, const std::array<double, 5>& distortion,
                              double stamp_s) {
  RosCameraInfo info;
  info.header.set_stamp(stamp_s);
  info.width = static_cast<uint32_t>(K.width);
  info.height = static_cast<uint32_t>(K.height);
  info.distortion_model = "plumb_bob";
  info.D.assign(distortion.begin(), distortion.end());
  info.K = {K.fx, 0, K.cx, 0, K.fy, K.cy, 0, 0, 1};
  info.R = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  info.P = {K.fx, 0, K.cx, 0, 0, K.fy, K.cy, 0, 0, 0, 1, 0};
  return info;
}

}  // namespace activemap::hw::replay
