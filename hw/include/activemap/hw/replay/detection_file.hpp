#pragma once
// Detection files (SPEC section 1): one text file per RGB timestamp, one detection a line
// "class_name score x1 y1 x2 y2" (pixels). The class name may contain spaces ("cell
// phone"): the last five fields are the numbers. Blank lines and lines starting with '#'
// are skipped; a malformed line is skipped with a warning naming file:line.
#include <filesystem>
#include <string>
#include <vector>

#include "activemap/slam/frames/detection.hpp"

namespace activemap::hw::replay {

struct DetectionFileResult {
  bool found = false;  // the file exists and could be read
  std::vector<slam::Detection> detections;
  std::vector<std::string> warnings;  // "file:line: what"
};

// Boxes are clipped to the image when width/height > 0; boxes entirely outside it, with
// x2 <= x1 or y2 <= y1, or with non-finite values are dropped with a warning.
DetectionFileResult read_detection_file(const std::filesystem::path& file, int width = 0, int height = 0);

std::string format_detections(const std::vector<slam::Detection>& detections);

}  // namespace activemap::hw::replay
