#include "activemap/slam/io/image_header.hpp"

#include <cstdint>
#include <string>

namespace activemap::slam::io {

namespace {
uint32_t be32(std::string_view b, size_t at) {
  return (uint32_t(uint8_t(b[at])) << 24) | (uint32_t(uint8_t(b[at + 1])) << 16) | (uint32_t(uint8_t(b[at + 2])) << 8) |
         uint32_t(uint8_t(b[at + 3]));
}
uint32_t be16(std::string_view b, size_t at) { return (uint32_t(uint8_t(b[at])) << 8) | uint32_t(uint8_t(b[at + 1])); }
}  // namespace

bool is_png_or_jpeg(std::string_view b) {
  static constexpr std::string_view kPng("\x89PNG\r\n\x1a\n", 8);
  return b.substr(0, 8) == kPng || (b.size() >= 3 && uint8_t(b[0]) == 0xFF && uint8_t(b[1]) == 0xD8 && uint8_t(b[2]) == 0xFF);
}

std::optional<ImageHeaderSize> image_header_size(std::string_view b) {
  static constexpr std::string_view kPng("\x89PNG\r\n\x1a\n", 8);
  if (b.size() >= 24 && b.substr(0, 8) == kPng && b.substr(12, 4) == "IHDR") {
    const uint32_t w = be32(b, 16), h = be32(b, 20);
    if (w > 0x7fffffffu || h > 0x7fffffffu) return ImageHeaderSize{0x7fffffff, 0x7fffffff};
    return ImageHeaderSize{static_cast<int>(w), static_cast<int>(h)};
  }
  if (b.size() >= 4 && uint8_t(b[0]) == 0xFF && uint8_t(b[1]) == 0xD8) {
    size_t at = 2;
    while (at + 4 <= b.size()) {
      if (uint8_t(b[at]) != 0xFF) return std::nullopt;  // lost sync: corrupt
      const uint8_t marker = uint8_t(b[at + 1]);
      if (marker == 0xFF) {  // fill byte
        ++at;
        continue;
      }
      if (marker == 0xD8 || marker == 0x01 || (marker >= 0xD0 && marker <= 0xD7)) {  // no length
        at += 2;
        continue;
      }
      if (marker == 0xD9 || marker == 0xDA) return std::nullopt;  // end, or scan data before any SOF
      const uint32_t len = be16(b, at + 2);
      const bool sof = marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
      if (sof) {
        if (at + 9 > b.size()) return std::nullopt;
        return ImageHeaderSize{static_cast<int>(be16(b, at + 7)), static_cast<int>(be16(b, at + 5))};
      }
      if (len < 2) return std::nullopt;
      at += 2 + len;
    }
  }
  return std::nullopt;
}

std::optional<std::string> image_size_problem(std::string_view bytes, const std::string& name, int max_side) {
  const auto size = image_header_size(bytes);
  if (!size || (size->width <= max_side && size->height <= max_side)) return std::nullopt;
  return name + ": the image header claims " + std::to_string(size->width) + " x " + std::to_string(size->height) +
         " px, more than the limit of " + std::to_string(max_side) + " px per side";
}

}  // namespace activemap::slam::io
