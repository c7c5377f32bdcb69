// map.json (slam::object_map_from_json): every input either parses into a map whose
// objects are valid solids or throws MapFormatError.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "activemap/slam/map/map_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto map = activemap::slam::object_map_from_json(text, "fuzz.json");
    for (const auto& o : map.objects)
      if (!activemap::slam::valid_object(o)) std::abort();  // the reader let a bad solid through
  } catch (const activemap::slam::MapFormatError&) {
  }
  return 0;
}
