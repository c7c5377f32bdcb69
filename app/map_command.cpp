// activemap map: builds the object map from frames with poses and detections.
//   --scene FILE --views init   the simulated desk, ground-truth camera poses, sensor and
//                               detector noise on; writes metrics against the scene's truth.
#include <spdlog/spdlog.h>

#include <chrono>
#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "activemap/hw/asset_paths.hpp"
#include "activemap/hw/sim/sim_camera.hpp"
#include "activemap/slam/frames/line_extractor.hpp"
#include "activemap/slam/io/atomic_file.hpp"
#include "activemap/slam/map/map_glb.hpp"
#include "activemap/slam/map/map_json.hpp"
#include "activemap/slam/mapping/object_mapper.hpp"
#include "activemap/slam/nbv/init_views.hpp"
#include "activemap/slam/plane/table_plane_fit.hpp"
#include "commands.hpp"
#include "map_outputs.hpp"
#include "run_info.hpp"
#include "scene_input.hpp"

namespace activemap::app {

namespace {
// An estimate whose centre is farther than this from a true object of its class is not
// that object: the true one counts as missed and the estimate as a false positive.
constexpr double kMatchGate_m = 0.10;

slam::RgbdFrame to_rgbd(const hw::sim::SimFrame& f) {
  slam::RgbdFrame r;
  r.timestamp = f.timestamp;
  r.index = f.index;
  r.bgr = f.bgr;
  r.depth = f.depth;
  r.K = f.K;
  r.detections = f.detections;
  return r;
}

// Table plane by RANSAC on the frame's back-projected depth (every 4th pixel).
std::optional<slam::TablePlane> table_from_frame(const slam::RgbdFrame& f, const slam::Isometry3& T_wc) {
  std::vector<Eigen::Vector3d> pts;
  for (int v = 0; v < f.depth.rows; v += 4)
    for (int u = 0; u < f.depth.cols; u += 4) {
      const float z = f.depth.at<float>(v, u);
      if (z > 0.0f) pts.push_back(T_wc * f.K.backproject(u, v, z));
    }
  const slam::TablePlaneFit fit = slam::fit_table_plane(pts);
  if (!fit.ok) {
    spdlog::warn("table plane: {}", fit.why);
    return std::nullopt;
  }
  spdlog::info("table plane: normal ({:.4f} {:.4f} {:.4f}), d {:.4f} m, {} inliers, rms {:.1f} mm",
               fit.plane.normal.x(), fit.plane.normal.y(), fit.plane.normal.z(), fit.plane.d, fit.inliers.size(),
               fit.rms_m * 1e3);
  return fit.plane;
}
}  // namespace

int run_map(const MapOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  if (o.scene.empty()) {
    std::fprintf(stderr, "activemap map: give --scene\n");
    return kExitBadInput;
  }
  const std::optional<hw::sim::Scene> loaded = load_scene_for_command(o.scene);
  if (!loaded) return kExitBadInput;
  const hw::sim::Scene& scene = *loaded;
  std::string shape_error;
  const auto shapes = slam::objects::ShapeTable::load((hw::asset_root() / "shapes.yaml").string(), &shape_error);
  if (!shapes) {
    std::fprintf(stderr, "activemap map: %s\n", shape_error.c_str());
    return kExitFailure;
  }
  hw::sim::SimCameraOptions copt;
  copt.seed = o.seed;
  copt.sensor_noise = !o.no_noise;
  copt.detector_noise = !o.no_noise;
  hw::sim::SimCamera camera(scene, copt);
  const std::vector<slam::Isometry3> poses = slam::nbv::init_views(
      scene.desk.min_corner(), scene.desk.max_corner(), scene.desk.height, scene.arm.T_world_base.translation().head<2>());

  slam::ObjectMapperOptions mopt;
  mopt.seed = o.seed.value_or(1);
  slam::ObjectMapper mapper(*shapes, mopt);
  bool have_table = false;
  hw::sim::SimFrame last;
  double mapping_s = 0.0;
  for (size_t i = 0; i < poses.size(); ++i) {
    const hw::sim::SimFrame f = camera.capture(poses[i], i, static_cast<double>(i));
    const slam::RgbdFrame frame = to_rgbd(f);
    const auto tm = std::chrono::steady_clock::now();
    if (!have_table) {
      if (const auto plane = table_from_frame(frame, poses[i])) {
        mapper.set_table_plane(*plane);
        have_table = true;
      }
    }
    cv::Mat gray;
    cv::cvtColor(frame.bgr, gray, cv::COLOR_BGR2GRAY);
    const auto lines = slam::extract_lines(gray);
    const slam::MapperFrameReport rep = mapper.add_keyframe(frame, poses[i], lines);
    mapping_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - tm).count();
    spdlog::info("view {}/{}: {} detections, {} associated, {} new, {} skipped, {} merged; {} objects", i + 1,
                 poses.size(), rep.detections, rep.associated, rep.created, rep.skipped, rep.merged,
                 mapper.object_count());
    for (const auto& n : rep.notes) spdlog::debug("  {}", n);
    last = f;
  }
  const slam::ObjectMap map = mapper.map();
  std::filesystem::create_directories(o.out);
  slam::write_object_map(o.out / "map.json", map);
  slam::write_object_map_glb(o.out / "map.glb", map);
  write_png_atomic(o.out / "overlay.png", draw_map_overlay(last.bgr, map, last.T_world_camera, last.K));
  slam::eval::ObjectMetricOptions metric_options;
  metric_options.max_match_distance = kMatchGate_m;
  const auto metrics = slam::eval::evaluate_objects(map_solids(map), scene_truth_solids(scene), metric_options);
  slam::io::write_file_atomic(o.out / "metrics.json", metrics_json(metrics));
  slam::io::write_file_atomic(o.out / "metrics.md",
                              metrics_markdown(metrics, "Object map of " + scene.file.filename().string() +
                                                            " (init views, ground-truth poses)"));
  RunInfo info;
  info.command = "map";
  info.seed = o.seed ? std::to_string(*o.seed) : "scene";
  info.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  info.timings_s = {{"mapping", mapping_s}};
  write_run_info(o.out, info);
  std::printf("%zu objects (of %zu true): mean 3D IoU %.3f, 2D IoU %.3f, CDE %.2f cm, YAE %.1f deg, %d missed\n",
              map.objects.size(), scene.objects.size(), metrics.mean_iou3d, metrics.mean_iou2d, metrics.mean_cde_cm,
              metrics.mean_yae_deg, metrics.missed);
  std::printf("wrote %s/{map.json, map.glb, overlay.png, metrics.json, metrics.md, run.json}\n", o.out.c_str());
  return kExitOk;
}

}  // namespace activemap::app
