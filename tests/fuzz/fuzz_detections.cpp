// Detection files (hw::replay::parse_detection_text): never throws; every kept box lies in
// the 640x480 image with x1 < x2, y1 < y2.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "activemap/hw/replay/detection_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const auto r = activemap::hw::replay::parse_detection_text(text, "fuzz.txt", 640, 480);
  for (const auto& d : r.detections)
    if (!(d.x1 >= 0 && d.y1 >= 0 && d.x2 <= 639 && d.y2 <= 479 && d.x1 < d.x2 && d.y1 < d.y2)) std::abort();
  return 0;
}
