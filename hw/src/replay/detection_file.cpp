#include "activemap/hw/replay/detection_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "activemap/slam/io/input_limits.hpp"
#include "activemap/slam/io/regular_file.hpp"

namespace activemap::hw::replay {

DetectionFileResult read_detection_file(const std::filesystem::path& file, int width, int height) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) return {};
  std::string text;
  try {
    text = slam::io::read_regular_file(file, slam::io::kMaxTextFileBytes, "a detection file");
  } catch (const slam::io::FileInputError& e) {
    DetectionFileResult r;
    r.warnings.push_back(e.what());
    return r;
  }
  return parse_detection_text(text, file.string(), width, height);
}

DetectionFileResult parse_detection_text(const std::string& text, const std::string& source, int width,
                                         int height) {
  DetectionFileResult r;
  r.found = true;
  int line_no = 0;
  size_t dropped_warnings = 0;
  auto warn = [&](const std::string& w) {
    if (r.warnings.size() < slam::io::kMaxWarningsPerFile) r.warnings.push_back(w);
    else ++dropped_warnings;
  };
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    const auto where = source + ":" + std::to_string(line_no) + ": ";
    if (r.detections.size() >= slam::io::kMaxDetectionsPerFile) {
      warn(where + "more than " + std::to_string(slam::io::kMaxDetectionsPerFile) +
           " detections in one file: the rest is ignored");
      break;
    }
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[line.find_first_not_of(" \t")] == '#') continue;
    std::istringstream s(line);
    std::vector<std::string> tok;
    for (std::string t; s >> t;) tok.push_back(t);
    if (tok.size() < 6) {
      warn(where + "expected 'class score x1 y1 x2 y2', got " + std::to_string(tok.size()) + " fields");
      continue;
    }
    double v[5];
    bool ok = true;
    for (int k = 0; k < 5; ++k) {
      const std::string& t = tok[tok.size() - 5 + static_cast<size_t>(k)];
      char* end = nullptr;
      v[k] = std::strtod(t.c_str(), &end);
      if (end == t.c_str() || *end != '\0' || !std::isfinite(v[k])) ok = false;
    }
    if (!ok) {
      warn(where + "score and box must be finite numbers");
      continue;
    }
    slam::Detection d;
    for (size_t k = 0; k + 5 < tok.size(); ++k) d.class_name += (k ? " " : "") + tok[k];
    d.score = v[0];
    d.x1 = v[1];
    d.y1 = v[2];
    d.x2 = v[3];
    d.y2 = v[4];
    if (width > 0 && height > 0) {
      if (d.x2 < 0 || d.y2 < 0 || d.x1 > width - 1 || d.y1 > height - 1) {
        warn(where + "box lies outside the " + std::to_string(width) + "x" + std::to_string(height) +
                             " image, dropped");
        continue;
      }
      d.truncated = d.x1 <= 0 || d.y1 <= 0 || d.x2 >= width - 1 || d.y2 >= height - 1;
      d.x1 = std::clamp(d.x1, 0.0, width - 1.0);
      d.y1 = std::clamp(d.y1, 0.0, height - 1.0);
      d.x2 = std::clamp(d.x2, 0.0, width - 1.0);
      d.y2 = std::clamp(d.y2, 0.0, height - 1.0);
    }
    if (d.x2 <= d.x1 || d.y2 <= d.y1) {
      warn(where + "empty box (x2 <= x1 or y2 <= y1), dropped");
      continue;
    }
    r.detections.push_back(std::move(d));
  }
  if (dropped_warnings > 0)
    r.warnings.push_back(source + ": " + std::to_string(dropped_warnings) + " more warnings not shown");
  return r;
}

std::string format_detections(const std::vector<slam::Detection>& dets) {
  std::string s;
  char line[320];
  for (const auto& d : dets) {
    std::snprintf(line, sizeof line, "%s %.4f %.1f %.1f %.1f %.1f\n", d.class_name.c_str(), d.score, d.x1, d.y1,
                  d.x2, d.y2);
    s += line;
  }
  return s;
}

}  // namespace activemap::hw::replay
