#include "tum_input.hpp"

#include <spdlog/spdlog.h>

#include <cstdio>

namespace activemap::app {

std::optional<hw::replay::TumFrameSource> open_tum_source_for_command(const std::string& command,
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
  auto source = hw::replay::TumFrameSource::open(dir, ro);
  if (!source) {
    std::fprintf(stderr, "activemap %s: %s\n", command.c_str(), source.why().c_str());
    return std::nullopt;
  }
  for (const auto& w : source->reader().warnings()) spdlog::warn("{}", w);
  return std::move(*source);
}

}  // namespace activemap::app
