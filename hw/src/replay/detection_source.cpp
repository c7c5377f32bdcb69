#include "activemap/hw/replay/detection_source.hpp"

#include <cstdio>

#include "activemap/hw/replay/detection_file.hpp"
#include "activemap/hw/replay/fastestdet_detector.hpp"

namespace activemap::hw::replay {

namespace {
class FrameDetections final : public DetectionSource {
 public:
  void detect(slam::RgbdFrame&, std::vector<std::string>*) override {}
  std::string name() const override { return "the simulator's detector"; }
};

class DetectionFolder final : public DetectionSource {
 public:
  explicit DetectionFolder(std::filesystem::path folder) : folder_(std::move(folder)) {}
  void detect(slam::RgbdFrame& frame, std::vector<std::string>* warnings) override {
    char name[64];
    std::snprintf(name, sizeof name, "%.6f.txt", frame.timestamp);
    const auto file = folder_ / name;
    DetectionFileResult r = read_detection_file(file, frame.bgr.cols, frame.bgr.rows);
    warnings->insert(warnings->end(), r.warnings.begin(), r.warnings.end());
    if (!r.found) warnings->push_back(file.string() + ": no detection file for this frame");
    frame.detections = std::move(r.detections);
  }
  std::string name() const override { return "detection files in " + folder_.string(); }

 private:
  std::filesystem::path folder_;
};

class FastestDetSource final : public DetectionSource {
 public:
  explicit FastestDetSource(std::unique_ptr<FastestDetDetector> d) : detector_(std::move(d)) {}
  void detect(slam::RgbdFrame& frame, std::vector<std::string>* warnings) override {
    frame.detections.clear();
    try {
      frame.detections = detector_->detect(frame.bgr);
    } catch (const std::exception& e) {
      warnings->push_back("frame " + std::to_string(frame.index) + ": detector: " + e.what());
    }
  }
  std::string name() const override { return "FastestDet (OpenCV DNN)"; }

 private:
  std::unique_ptr<FastestDetDetector> detector_;
};
}  // namespace

std::unique_ptr<DetectionSource> make_frame_detections() { return std::make_unique<FrameDetections>(); }

Result<std::unique_ptr<DetectionSource>> make_detection_folder(const std::filesystem::path& folder) {
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec))
    return Status::bad_input(folder.string() + ": not a folder of detection files");
  // A folder whose .txt files all fail to give a single detection, with at least one line
  // that does not parse, is not a detection folder (an empty file is "nothing detected").
  int files = 0;
  std::string first_warning;
  bool any_detection = false;
  for (const auto& e : std::filesystem::directory_iterator(folder, ec)) {
    if (e.path().extension() != ".txt") continue;
    ++files;
    const DetectionFileResult r = read_detection_file(e.path());
    if (!r.detections.empty()) {
      any_detection = true;
      break;
    }
    if (first_warning.empty() && !r.warnings.empty()) first_warning = r.warnings.front();
  }
  if (files > 0 && !any_detection && !first_warning.empty())
    return Status::bad_input(folder.string() + ": none of its " + std::to_string(files) +
                             " detection files holds a detection (" + first_warning + ")");
  return std::unique_ptr<DetectionSource>(std::make_unique<DetectionFolder>(folder));
}

Result<std::unique_ptr<DetectionSource>> make_fastestdet(const std::string& model) {
  FastestDetOptions o;
  if (!model.empty() && model != "onnx") o.model = model;
  try {
    return std::unique_ptr<DetectionSource>(std::make_unique<FastestDetSource>(std::make_unique<FastestDetDetector>(o)));
  } catch (const std::exception& e) {
    return Status::bad_input(e.what());
  }
}

}  // namespace activemap::hw::replay
