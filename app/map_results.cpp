#include "map_results.hpp"

#include "activemap/slam/io/atomic_file.hpp"
#include "activemap/slam/map/map_glb.hpp"
#include "activemap/slam/map/map_json.hpp"
#include "map_outputs.hpp"

namespace activemap::app {

void write_map_results(const std::filesystem::path& out, const slam::ObjectMap& map, const slam::RgbdFrame& frame,
                       const slam::Isometry3& T_world_camera, const slam::eval::SceneObjectMetrics* metrics,
                       const std::string& title, const nlohmann::json& metrics_extra) {
  std::filesystem::create_directories(out);
  slam::write_object_map(out / "map.json", map);
  slam::write_object_map_glb(out / "map.glb", map);
  if (!frame.bgr.empty())
    write_png_atomic(out / "overlay.png", draw_map_overlay(frame.bgr, map, T_world_camera, frame.K));
  if (!metrics) return;
  slam::io::write_file_atomic(out / "metrics.json", metrics_json(*metrics, metrics_extra));
  slam::io::write_file_atomic(out / "metrics.md", metrics_markdown(*metrics, title));
}

}  // namespace activemap::app
