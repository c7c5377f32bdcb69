#pragma once
// The implementations of hw::DetectionSource (hw/detection_source.hpp):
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

#include "activemap/hw/detection_source.hpp"
#include "activemap/slam/status.hpp"

namespace activemap::hw::replay {

using hw::DetectionSource;

// The detections the frame already carries (the simulator's detector).
std::unique_ptr<DetectionSource> make_frame_detections();

// Detection files in `folder`. Bad input when the folder does not exist, or when none of
// its .txt files gives a detection and one of them has a line that does not parse.
Result<std::unique_ptr<DetectionSource>> make_detection_folder(const std::filesystem::path& folder);

// FastestDet: `model` "onnx" or empty = assets/detector/FastestDet.onnx, else a model path
// (coco.names beside it). Bad input when the model cannot be loaded.
Result<std::unique_ptr<DetectionSource>> make_fastestdet(const std::string& model);

}  // namespace activemap::hw::replay
