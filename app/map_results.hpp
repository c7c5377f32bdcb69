#pragma once
// The files of an object map's run folder: map.json, map.glb, overlay.png and, with
// metrics, metrics.json and metrics.md.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "activemap/slam/eval/object_metrics.hpp"
#include "activemap/slam/frames/rgbd_frame.hpp"
#include "activemap/slam/map/object_map.hpp"

namespace activemap::app {

// Writes map.json, map.glb and overlay.png (the map over `frame`, the last mapped frame,
// seen from T_world_camera) and, with metrics (an evaluation's score), metrics.json and
// metrics.md (`metrics_extra`: more top-level fields of metrics.json).
void write_map_results(const std::filesystem::path& out, const slam::ObjectMap& map, const slam::RgbdFrame& frame,
                       const slam::Isometry3& T_world_camera, const slam::eval::SceneObjectMetrics* metrics,
                       const std::string& title, const nlohmann::json& metrics_extra = nlohmann::json::object());

}  // namespace activemap::app
