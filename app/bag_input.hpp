#pragma once
// Opens a command's --bag FILE (its --rgb-topic, --depth-topic, --info-topic,
// --rolling-shutter, --intrinsics, --stride, --max-frames) as a frame source, with --groundtruth
// FILE's TUM trajectory when given; on failure prints "activemap <command>: ..." on stderr and
// returns nullopt (the command exits 2). A bag has no ground truth of its own: `wants_groundtruth`
// (--poses groundtruth) without --groundtruth is bad input. The bag's warnings go to the log.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "activemap/hw/replay/rosbag_frame_source.hpp"
#include "activemap/slam/eval/trajectory_metrics.hpp"
#include "commands.hpp"

namespace activemap::app {

struct BagInput {
  std::unique_ptr<hw::replay::RosbagFrameSource> frames;
  std::vector<slam::eval::StampedPose> groundtruth;  // --groundtruth's poses; empty without it
};

// `intrinsics`: empty (the bag's camera info) or --intrinsics fr1|fr2|fr3|fx,fy,cx,cy.
std::optional<BagInput> open_bag_input_for_command(const std::string& command,
                                                   const BagOptions& bag,
                                                   const std::string& intrinsics, int stride,
                                                   int max_frames, bool wants_groundtruth);

}  // namespace activemap::app
