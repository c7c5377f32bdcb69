#include "map_session.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "activemap/slam/frames/line_extractor.hpp"
#include "activemap/slam/io/atomic_file.hpp"
#include "activemap/slam/map/map_glb.hpp"
#include "activemap/slam/map/map_json.hpp"
#include "map_outputs.hpp"

namespace activemap::app {

double median_of(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::optional<slam::TablePlane> table_from_frame(const slam::RgbdFrame& f, const slam::Isometry3& T_wc,
                                                 const Eigen::Vector3d& up_world, double max_tilt_deg) {
  std::vector<Eigen::Vector3d> pts;
  for (int v = 0; v < f.depth.rows; v += 4)
    for (int u = 0; u < f.depth.cols; u += 4) {
      const float z = f.depth.at<float>(v, u);
      if (z > 0.0f && std::isfinite(z)) pts.push_back(T_wc * f.K.backproject(u, v, z));
    }
  slam::TablePlaneFitOptions po;
  po.up_hint = up_world;
  po.max_tilt_deg = max_tilt_deg;
  const slam::TablePlaneFit fit = slam::fit_table_plane(pts, po);
  if (!fit.ok) {
    spdlog::warn("table plane: {}; trying again on the next mapped frame", fit.why);
    return std::nullopt;
  }
  spdlog::info("table plane: normal ({:.4f} {:.4f} {:.4f}), d {:.4f} m, {} inliers, rms {:.1f} mm",
               fit.plane.normal.x(), fit.plane.normal.y(), fit.plane.normal.z(), fit.plane.d, fit.inliers.size(),
               fit.rms_m * 1e3);
  return fit.plane;
}

bool MapRun::add(const slam::RgbdFrame& frame, const slam::Isometry3& T_wc,
                 const std::vector<slam::LineSegment2>* lines) {
  const auto tm = Clock::now();
  if (!have_table) {
    const Eigen::Vector3d up = table_up_is_z ? Eigen::Vector3d::UnitZ()
                                             : Eigen::Vector3d(T_wc.linear() * Eigen::Vector3d(0.0, -1.0, 0.0));
    if (const auto plane = table_from_frame(frame, T_wc, up, table_up_is_z ? 30.0 : 60.0)) {
      mapper.set_table_plane(*plane);
      have_table = true;
    }
  }
  if (!have_table) return false;  // no object points without the table (background removal)
  std::vector<slam::LineSegment2> own_lines;
  if (!lines) {
    cv::Mat gray;
    cv::cvtColor(frame.bgr, gray, cv::COLOR_BGR2GRAY);
    own_lines = slam::extract_lines(gray);
    lines = &own_lines;
  }
  const slam::MapperFrameReport rep = mapper.add_keyframe(frame, T_wc, *lines);
  const double frame_s = seconds_since(tm);
  mapping_s += frame_s;
  ++mapped_frames;
  association_ms.push_back(rep.association_ms);
  isolation_ms.push_back(rep.isolation_ms);
  initial_pose_ms.push_back(rep.initial_pose_ms);
  optimise_ms.push_back(rep.optimise_ms);
  frame_ms.push_back(frame_s * 1e3);
  spdlog::info("frame {} (t {:.3f}): {} detections, {} associated, {} new, {} skipped, {} merged; {} objects",
               frame.index, frame.timestamp, rep.detections, rep.associated, rep.created, rep.skipped, rep.merged,
               mapper.object_count());
  for (const auto& n : rep.notes) spdlog::debug("  {}", n);
  last_frame = frame;
  last_pose = T_wc;
  return true;
}

std::vector<std::pair<std::string, double>> MapRun::timings_s() const {
  spdlog::info("per mapped frame (median, ms): association {:.2f}, isolation forest {:.2f}, initial pose {:.2f}, "
               "optimisation {:.2f}, total {:.2f}",
               median_of(association_ms), median_of(isolation_ms), median_of(initial_pose_ms),
               median_of(optimise_ms), median_of(frame_ms));
  return {{"mapping", mapping_s},
          {"median_frame_association", 1e-3 * median_of(association_ms)},
          {"median_frame_isolation_forest", 1e-3 * median_of(isolation_ms)},
          {"median_frame_initial_pose", 1e-3 * median_of(initial_pose_ms)},
          {"median_frame_optimisation", 1e-3 * median_of(optimise_ms)},
          {"median_frame_total", 1e-3 * median_of(frame_ms)}};
}

std::optional<slam::eval::SceneObjectMetrics> write_map_results(const std::filesystem::path& out,
                                                                const slam::ObjectMap& map,
                                                                const slam::RgbdFrame& frame,
                                                                const slam::Isometry3& T_world_camera,
                                                                const hw::sim::Scene* scene,
                                                                const std::string& title) {
  std::filesystem::create_directories(out);
  slam::write_object_map(out / "map.json", map);
  slam::write_object_map_glb(out / "map.glb", map);
  if (!frame.bgr.empty())
    write_png_atomic(out / "overlay.png", draw_map_overlay(frame.bgr, map, T_world_camera, frame.K));
  if (!scene) return std::nullopt;
  slam::eval::ObjectMetricOptions mo;
  mo.max_match_distance = kMatchGate_m;
  const auto metrics = slam::eval::evaluate_objects(map_solids(map), scene_truth_solids(*scene), mo);
  slam::io::write_file_atomic(out / "metrics.json", metrics_json(metrics));
  slam::io::write_file_atomic(out / "metrics.md", metrics_markdown(metrics, title));
  return metrics;
}

}  // namespace activemap::app
