#pragma once
// hw::FrameSource: "the next RGB-D frame", one interface for every camera and recording
// (docs/pipeline.md). A frame carries colour, metric depth, intrinsics, a timestamp, the
// detections the source already has (the simulator's detector) and, where the source has
// one, a pose prior with its covariance (a recorded arm's FK). Implementations:
//   hw::replay::TumFrameSource   a TUM RGB-D folder (hw/replay/tum_frame_source.hpp)
//   hw::replay::SimSequence      a scripted simulated sequence with the arm's FK prior
//   hw::sim::WristCamera         the simulated camera on the (simulated) arm, frames at the
//                                arm's current pose (hw/sim/wrist_camera.hpp)
// A live camera or a ROS bag is another implementation; the sessions never change.
#include <cstdint>
#include <optional>
#include <string>

#include "activemap/slam/frames/rgbd_frame.hpp"
#include "activemap/slam/status.hpp"

namespace activemap::hw {

struct FrameRead {
  enum class Kind {
    kFrame,  // `frame` holds the next frame
    kBad,    // this frame is unusable (a corrupt or missing image, a depth image of the wrong size):
             // `why` says so; the source goes on with the next one
    kEnd,    // the recording is over (or the camera stopped): `why` says why
  };
  Kind kind = Kind::kEnd;
  slam::RgbdFrame frame;
  uint64_t index = 0;  // the frame's position in the source (also frame.index)
  std::string why;
  bool ok() const { return kind == Kind::kFrame; }
};

// A frame the sessions can use: colour CV_8UC3 and depth CV_32F (metres) of the same, non-
// zero size, intrinsics finite with fx, fy > 0, a finite timestamp. Bad input naming what
// is wrong otherwise (e.g. the 16-bit millimetre depth a camera driver gives before
// conversion). The sessions count such a frame as bad and go on.
Status check_frame(const slam::RgbdFrame& frame);

// A source of frames. A frame it gives owns its image buffers (the sessions keep frames,
// e.g. the last mapped one for the overlay): a source that reuses buffers clones them.
class FrameSource {
 public:
  virtual ~FrameSource() = default;
  // What it is, for logs and run.json: "tum:DIR", "sim:scene4.yaml path orbit", ...
  virtual std::string name() const = 0;
  // The colour camera's intrinsics (every frame carries them too).
  virtual slam::PinholeCamera intrinsics() const = 0;
  // The next frame, in order.
  virtual FrameRead next() = 0;
  // Passes over the next frame without producing it (a recording need not decode it, a
  // simulator need not render it); false at the end.
  virtual bool skip() { return next().kind != FrameRead::Kind::kEnd; }
  // Frames in a recording; nullopt for a live camera or a camera on an arm.
  virtual std::optional<size_t> size() const { return std::nullopt; }
};

}  // namespace activemap::hw
