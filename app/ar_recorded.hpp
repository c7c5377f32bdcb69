#pragma once
// `activemap ar` over recorded frames (docs/ar.md "Recorded frames"): any hw::FrameSource
// with a pose source, the object map given or built from the same frames
// (pipeline::MappingSession), the models composited over the recorded colour images at
// the frames' poses, hidden by the recorded depth or the map's solids, and falling under
// gravity along minus the table plane's normal. One output frame per input frame.
//
// A new recording (a TUM folder, a ROS bag, ...) needs only its FrameSource and a
// PoseSource; ar_command.cpp's --tum wiring shows the few lines.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "activemap/hw/detection_source.hpp"
#include "activemap/hw/frame_source.hpp"
#include "activemap/pipeline/pose_source.hpp"
#include "activemap/slam/map/object_map.hpp"
#include "commands.hpp"

namespace activemap::app {

struct ArRecordedInput {
  hw::FrameSource* frames = nullptr;      // read once, into memory (at most kMaxArRecordedFrames)
  pipeline::PoseSource* poses = nullptr;  // T_world_camera of each frame
  hw::DetectionSource* detections = nullptr;  // builds the map when `map` is empty
  std::optional<slam::ObjectMap> map;  // a map of the same frames in the same world (map.json)
  nlohmann::json config = nlohmann::json::object();  // the source's part of run.json's "config"
};

inline constexpr size_t kMaxArRecordedFrames =
    2000;  // frames kept in memory (about 2 MB each at 640x480)

// Runs AR with the options of `activemap ar` that apply to recorded frames (--model, --size,
// --yaw, --density, --drop, --place, --fixed, --place-on-table, --drop-on-table,
// --occlusion (default depth), --wireframe, --fps (the video's rate when the frames have no
// usable timestamps), --window, --out). Prints "activemap ar: ..." and returns
// kExitBadInput on bad input, kExitFailure when the run cannot go on (no frame mapped, no
// GL context), kExitOk after writing the video, <stem>_sheet.png, <stem>_frames.csv and
// run.json.
int run_ar_recorded(ArRecordedInput& input, const ArCommandOptions& options);

}  // namespace activemap::app
