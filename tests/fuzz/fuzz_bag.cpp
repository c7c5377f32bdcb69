// ROS 1 bags (hw::replay::RosbagFrameSource, through rosbag_storage): open() returns a
// source or a reason; every frame of an opened bag is read (or reported bad).
#include <cstdint>
#include <string>

#include "activemap/hw/replay/rosbag_frame_source.hpp"
#include "fuzz_temp_path.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto file = activemap::fuzz::write_temp("fuzz.bag", data, size);
  activemap::hw::replay::RosbagReaderOptions options;
  auto source = activemap::hw::replay::RosbagFrameSource::open(file, options);
  if (!source) return 0;
  for (int i = 0; i < 64; ++i)
    if (source->next().kind == activemap::hw::FrameRead::Kind::kEnd) break;
  return 0;
}
