#pragma once
// Opens a command's --tum folder with its --intrinsics, --stride and --max-frames as a
// frame source; on failure prints "activemap <command>: ..." on stderr and returns nullopt
// (the command exits 2). The reader's warnings go to the log.
#include <filesystem>
#include <optional>
#include <string>

#include "activemap/hw/replay/tum_frame_source.hpp"

namespace activemap::app {

std::optional<hw::replay::TumFrameSource> open_tum_source_for_command(const std::string& command,
                                                                      const std::filesystem::path& dir,
                                                                      const std::string& intrinsics, int stride,
                                                                      int max_frames);

}  // namespace activemap::app
