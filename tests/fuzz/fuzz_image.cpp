// Image files (hw::replay::decode_image_bytes, as TUM frames and textures are read): an
// image or a reason, never an exception, never more than 16384 px a side.
#include <cstdint>
#include <cstdlib>
#include <opencv2/imgcodecs.hpp>
#include <string>

#include "activemap/hw/replay/image_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  for (int flags : {cv::IMREAD_COLOR, cv::IMREAD_ANYDEPTH}) {
    std::string why;
    const cv::Mat m = activemap::hw::replay::decode_image_bytes(bytes, "fuzz.png", flags, &why);
    if (m.empty() == why.empty()) std::abort();  // an image xor a reason
    if (m.cols > 16384 || m.rows > 16384) std::abort();
  }
  return 0;
}
