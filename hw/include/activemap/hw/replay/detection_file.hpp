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
// A missing file gives found = false and no warning; a path that is not a regular file
// (a FIFO, a device, a folder) or is larger than 64 MiB gives found = false and the reason
// as a warning. At most 10,000 detections and 100 warnings are kept per file.
DetectionFileResult read_detection_file(const std::filesystem::path& file, int width = 0, int height = 0);
// The same on the file's text; `source` names the file in warnings.
DetectionFileResult parse_detection_text(const std::string& text, const std::string& source, int width = 0,
                                         int height = 0);

std::string format_detections(const std::vector<slam::Detection>& detections);

}  // namespace activemap::hw::replay
