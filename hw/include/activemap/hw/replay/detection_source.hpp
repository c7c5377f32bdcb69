#pragma once
// Where a frame's 2D detections come from, behind one interface:
//   - the simulator's detector (hw/sim/sim_detector): its detections arrive on the frame
//     (SimCamera / SimSequence fill RgbdFrame::detections); this source keeps them;
//   - detection files: a folder of `<rgb timestamp>.txt` (docs/formats.md, "%.6f" of the
//     frame's colour timestamp in seconds);
//   - FastestDet (COCO-80 ONNX) through OpenCV DNN on the frame's colour image.
// detect() never throws: problems become warnings and leave the frame without detections.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "activemap/slam/frames/rgbd_frame.hpp"

namespace activemap::hw::replay {

class DetectionSource {
 public:
  virtual ~DetectionSource() = default;
  // Sets frame.detections; appends "what went wrong" lines to *warnings.
  virtual void detect(slam::RgbdFrame& frame, std::vector<std::string>* warnings) = 0;
  virtual std::string name() const = 0;
};

// The detections the frame already carries (the simulator's detector).
std::unique_ptr<DetectionSource> make_frame_detections();

// Detection files in `folder`. nullptr and *error when the folder does not exist.
std::unique_ptr<DetectionSource> make_detection_folder(const std::filesystem::path& folder, std::string* error);

// FastestDet: `model` "onnx" or empty = assets/detector/FastestDet.onnx, else a model path
// (coco.names beside it). nullptr and *error when the model cannot be loaded.
std::unique_ptr<DetectionSource> make_fastestdet(const std::string& model, std::string* error);

}  // namespace activemap::hw::replay
