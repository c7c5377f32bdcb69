#pragma once
// What `activemap map` writes besides map.json / map.glb: the overlay picture and the
// metrics against ground truth (metrics.json, metrics.md; docs/formats.md).
#include <filesystem>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "activemap/hw/sim/scene.hpp"
#include "activemap/slam/eval/object_metrics.hpp"
#include "activemap/slam/map/object_map.hpp"

namespace activemap::app {

// The map's solids as wireframes (class colours, labels) over a BGR image.
cv::Mat draw_map_overlay(const cv::Mat& bgr, const slam::ObjectMap& map, const slam::Isometry3& T_world_camera,
                         const slam::PinholeCamera& K);

// `extra`: more top-level fields (e.g. a recording's "truth" and "alignment").
std::string metrics_json(const slam::eval::SceneObjectMetrics& m,
                         const nlohmann::json& extra = nlohmann::json::object());
std::string metrics_markdown(const slam::eval::SceneObjectMetrics& m, const std::string& title);

void write_png_atomic(const std::filesystem::path& file, const cv::Mat& image);

}  // namespace activemap::app
