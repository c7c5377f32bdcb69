#include "tum_input.hpp"

#include <spdlog/spdlog.h>

#include <cstdio>

namespace activemap::app {

std::optional<hw::replay::TumFolderReader> open_tum_for_command(const std::string& command,
                                                                const std::filesystem::path& dir,
                                                                const std::string& intrinsics, int stride,
                                                                int max_frames) {
  hw::replay::TumReaderOptions ro;
  std::string error;
  if (!intrinsics.empty()) {
    ro.intrinsics = hw::replay::intrinsics_from_option(intrinsics, &error);
    if (!ro.intrinsics) {
      std::fprintf(stderr, "activemap %s: --intrinsics: %s\n", command.c_str(), error.c_str());
      return std::nullopt;
    }
  }
  ro.stride = stride;
  ro.max_frames = max_frames;
  auto reader = hw::replay::TumFolderReader::open(dir, ro, &error);
  if (!reader) {
    std::fprintf(stderr, "activemap %s: %s\n", command.c_str(), error.c_str());
    return std::nullopt;
  }
  for (const auto& w : reader->warnings()) spdlog::warn("{}", w);
  return reader;
}

}  // namespace activemap::app
