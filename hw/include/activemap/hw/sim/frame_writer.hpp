#pragma once
// Writes one simulated frame into a folder, each file atomically:
//   rgb.png (8-bit), depth.png (16-bit, TUM factor 5000: value = depth_m * 5000, 0 = invalid),
//   ids.png (16-bit instance ids), detections.txt ("class score x1 y1 x2 y2" a line),
//   gt.json (ground_truth_json).
#include <filesystem>
#include <string>
#include <vector>

#include "activemap/hw/sim/scene.hpp"
#include "activemap/hw/sim/sim_camera.hpp"

namespace activemap::hw::sim {

inline constexpr double kTumDepthFactor = 5000.0;

// 16-bit TUM depth (0 = invalid; depths beyond 13.1 m are invalid too).
cv::Mat depth_to_tum16(const cv::Mat& depth_m);
void write_sim_frame(const std::filesystem::path& dir, const Scene& scene, const SimFrame& frame);

}  // namespace activemap::hw::sim
