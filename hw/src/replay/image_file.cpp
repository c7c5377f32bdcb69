#include "activemap/hw/replay/image_file.hpp"

#include <opencv2/imgcodecs.hpp>

#include "activemap/slam/io/image_header.hpp"
#include "activemap/slam/io/input_limits.hpp"
#include "activemap/slam/io/regular_file.hpp"

namespace activemap::hw::replay {

cv::Mat decode_image_bytes(const std::string& bytes, const std::string& name, int imread_flags, std::string* why) {
  auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return cv::Mat();
  };
  if (bytes.empty()) return fail(name + ": empty file, expected an image");
  if (!slam::io::is_png_or_jpeg(bytes)) return fail(name + ": not a PNG or JPEG image");
  if (auto problem = slam::io::image_size_problem(bytes, name, slam::io::kMaxImageSide)) return fail(*problem);
  cv::Mat out;
  try {
    const cv::Mat buffer(1, static_cast<int>(bytes.size()), CV_8U, const_cast<char*>(bytes.data()));
    out = cv::imdecode(buffer, imread_flags);
  } catch (const cv::Exception& e) {
    return fail(name + ": OpenCV could not decode the image: " + e.what());
  }
  if (out.empty()) return fail(name + ": not an image OpenCV can decode (PNG, JPEG, ...)");
  if (out.cols > slam::io::kMaxImageSide || out.rows > slam::io::kMaxImageSide)
    return fail(name + ": " + std::to_string(out.cols) + " x " + std::to_string(out.rows) +
                " px, more than the limit of " + std::to_string(slam::io::kMaxImageSide) + " px per side");
  return out;
}

cv::Mat read_image_file(const std::filesystem::path& file, int imread_flags, std::string* why) {
  std::string bytes;
  try {
    bytes = slam::io::read_regular_file(file, slam::io::kMaxImageFileBytes, "an image");
  } catch (const slam::io::FileInputError& e) {
    if (why) *why = e.what();
    return {};
  }
  return decode_image_bytes(bytes, file.string(), imread_flags, why);
}

}  // namespace activemap::hw::replay
