#pragma once
// hw::DetectionSource: where a frame's 2D detections come from, behind one interface.
// Implementations (hw/replay/detection_source.hpp): the detections the frame already
// carries (the simulator's detector), detection files, FastestDet through OpenCV DNN.
// detect() never throws: problems become warnings and leave the frame without detections.
#include <string>
#include <vector>

#include "activemap/slam/frames/rgbd_frame.hpp"

namespace activemap::hw {

class DetectionSource {
 public:
  virtual ~DetectionSource() = default;
  // Sets frame.detections; appends "what went wrong" lines to *warnings.
  virtual void detect(slam::RgbdFrame& frame, std::vector<std::string>* warnings) = 0;
  virtual std::string name() const = 0;
};

}  // namespace activemap::hw
