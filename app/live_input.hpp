#pragma once
// A command's --live [DEVICE] (with --intrinsics and --max-frames) as a frame source: the
// OpenNI2 camera (hw/live/openni2_frame_source.hpp) behind an hw::FrameSource that, while
// it lives, turns Ctrl-C (SIGINT) into the end of the source ("interrupted"), so that the
// run still writes its outputs; a second Ctrl-C aborts as usual. On failure prints
// "activemap <command>: --live: ..." on stderr and returns nullptr with *rc set to the
// exit status (2 without a device).
#include <memory>
#include <string>

#include "activemap/hw/frame_source.hpp"

namespace activemap::app {

std::unique_ptr<hw::FrameSource> open_live_source_for_command(const std::string& command,
                                                              const std::string& device,
                                                              const std::string& intrinsics,
                                                              int max_frames, int* rc);

// A live camera has no arm and no ground truth: only tracked poses (or none given). Prints
// the error otherwise.
bool live_poses_ok(const std::string& command, const std::string& poses);

}  // namespace activemap::app
