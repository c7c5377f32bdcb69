// activemap map: builds the object map from frames with poses and detections.
//   --scene FILE --views init|orbit   the simulated desk with its detector; camera poses
//                                     from ground truth (--poses truth) or the tracker
//                                     (--poses tracked, the arm prior on); metrics against
//                                     the scene's truth.
//   --tum DIR --detector onnx | --detections DIR
//                                     a recorded TUM RGB-D folder: tracked poses, the
//                                     mapper on the tracker's keyframes.
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <opencv2/imgproc.hpp>

#include "activemap/hw/asset_paths.hpp"
#include "activemap/hw/replay/detection_source.hpp"
#include "activemap/hw/replay/sim_sequence.hpp"
#include "activemap/hw/replay/tum_folder_reader.hpp"
#include "activemap/render/render_error.hpp"
#include "activemap/slam/frames/line_extractor.hpp"
#include "activemap/slam/io/atomic_file.hpp"
#include "activemap/slam/map/map_glb.hpp"
#include "activemap/slam/map/map_json.hpp"
#include "activemap/slam/mapping/object_mapper.hpp"
#include "activemap/slam/plane/table_plane_fit.hpp"
#include "activemap/slam/tracking/tracker.hpp"
#include "commands.hpp"
#include "map_outputs.hpp"
#include "run_info.hpp"
#include "scene_input.hpp"

namespace activemap::app {

namespace {
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

double median_of(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// An estimate whose centre is farther than this from a true object of its class is not
// that object: the true one counts as missed and the estimate as a false positive.
constexpr double kMatchGate_m = 0.10;

// Table plane by RANSAC on the frame's back-projected depth (every 4th pixel), within
// `max_tilt_deg` of `up_world`.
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

// The mapping loop shared by the simulated and the recorded input.
struct MapRun {
  slam::ObjectMapper mapper;
  bool have_table = false;
  bool table_up_is_z = true;  // simulator: world z is up; TUM: the first camera's -y
  int mapped_frames = 0;
  double mapping_s = 0.0;
  slam::RgbdFrame last_frame;
  slam::Isometry3 last_pose = slam::Isometry3::Identity();
  std::vector<double> pose_errors_m;  // tracked vs true camera position at mapped frames
  // Per mapped frame, ms: association, isolation forest, initial pose, optimisation, total.
  std::vector<double> association_ms, isolation_ms, initial_pose_ms, optimise_ms, frame_ms;

  explicit MapRun(slam::ObjectMapper m) : mapper(std::move(m)) {}

  void add(const slam::RgbdFrame& frame, const slam::Isometry3& T_wc, const std::vector<slam::LineSegment2>* lines) {
    const auto tm = Clock::now();
    if (!have_table) {
      const Eigen::Vector3d up = table_up_is_z ? Eigen::Vector3d::UnitZ()
                                               : Eigen::Vector3d(T_wc.linear() * Eigen::Vector3d(0.0, -1.0, 0.0));
      if (const auto plane = table_from_frame(frame, T_wc, up, table_up_is_z ? 30.0 : 60.0)) {
        mapper.set_table_plane(*plane);
        have_table = true;
      }
    }
    if (!have_table) return;  // no object points without the table (background removal)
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
  }
};

slam::ObjectMapperOptions mapper_options(const MapOptions& o) {
  slam::ObjectMapperOptions m;
  m.seed = o.seed.value_or(1);
  return m;
}

void log_tracking_problem(const slam::RgbdFrame& f, const slam::tracking::TrackResult& r) {
  using slam::tracking::TrackingState;
  if (r.state == TrackingState::kLost || r.state == TrackingState::kLostPrior || r.state == TrackingState::kSkipped)
    spdlog::warn("frame {}: tracking {}{}{}", f.index, slam::tracking::state_name(r.state), r.note.empty() ? "" : ": ",
                 r.note);
}

// Simulator input. Returns an exit code; fills `run` and `scene`.
int map_simulated(const MapOptions& o, const hw::sim::Scene& scene, MapRun& run) {
  hw::replay::SimSequenceOptions so;
  so.path = o.views;
  so.noise = !o.no_noise;
  so.prior = true;
  so.seed = o.seed;
  std::unique_ptr<hw::replay::SimSequence> seq;
  try {
    seq = std::make_unique<hw::replay::SimSequence>(scene, so);
  } catch (const render::RenderError& e) {
    std::fprintf(stderr, "activemap map: the renderer failed: %s\n", e.what());
    return kExitFailure;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "activemap map: %s\n", e.what());
    return kExitBadInput;
  }
  const bool tracked = o.poses == "tracked";
  const auto detections = hw::replay::make_frame_detections();
  std::unique_ptr<slam::tracking::Tracker> tracker;
  if (tracked) {
    slam::tracking::TrackerOptions to;
    if (o.seed) to.seed = *o.seed;
    tracker = std::make_unique<slam::tracking::Tracker>(to);
  }
  // init: the path stops at the four views (frames 0, 20, 40, 60 of 61); orbit: every
  // --map-every-th frame. Without tracking only those frames are rendered.
  const size_t n = seq->size();
  auto is_mapped = [&](size_t i) {
    if (o.views == "init") return (i * 3) % (n - 1) == 0;
    return i % static_cast<size_t>(std::max(1, o.map_every)) == 0;
  };
  spdlog::info("simulator: {} views ({} frames), {} poses, noise {}", o.views, n, o.poses, o.no_noise ? "off" : "on");
  for (size_t i = 0; i < n; ++i) {
    if (!tracked && !is_mapped(i)) continue;
    hw::replay::SimSequenceFrame sf = seq->frame(i);
    slam::Isometry3 T_wc = sf.T_world_camera_true;
    const std::vector<slam::LineSegment2>* lines = nullptr;
    if (tracked) {
      const auto r = tracker->track(sf.frame);
      log_tracking_problem(sf.frame, r);
      T_wc = r.T_world_camera;
      lines = &tracker->last_features().lines;
    }
    if (!is_mapped(i)) continue;
    std::vector<std::string> warnings;
    detections->detect(sf.frame, &warnings);  // the simulator's detector: already on the frame
    if (tracked) run.pose_errors_m.push_back((T_wc.translation() - sf.T_world_camera_true.translation()).norm());
    run.add(sf.frame, T_wc, lines);
  }
  return kExitOk;
}

// TUM input: tracked poses, the mapper on the tracker's keyframes.
int map_recorded(const MapOptions& o, MapRun& run) {
  hw::replay::TumReaderOptions ro;
  std::string error;
  if (!o.intrinsics.empty()) {
    ro.intrinsics = hw::replay::intrinsics_from_option(o.intrinsics, &error);
    if (!ro.intrinsics) {
      std::fprintf(stderr, "activemap map: --intrinsics: %s\n", error.c_str());
      return kExitBadInput;
    }
  }
  ro.stride = o.stride;
  ro.max_frames = o.max_frames;
  auto reader = hw::replay::TumFolderReader::open(o.tum, ro, &error);
  if (!reader) {
    std::fprintf(stderr, "activemap map: %s\n", error.c_str());
    return kExitBadInput;
  }
  for (const auto& w : reader->warnings()) spdlog::warn("{}", w);
  std::unique_ptr<hw::replay::DetectionSource> detections =
      o.detector.empty() ? hw::replay::make_detection_folder(o.detections, &error)
                         : hw::replay::make_fastestdet(o.detector, &error);
  if (!detections) {
    std::fprintf(stderr, "activemap map: %s: %s\n", o.detector.empty() ? "--detections" : "--detector", error.c_str());
    return kExitBadInput;
  }
  slam::tracking::TrackerOptions to;
  if (o.seed) to.seed = *o.seed;
  slam::tracking::Tracker tracker(to);
  run.table_up_is_z = false;
  spdlog::info("TUM folder {}: {} frames, detections from {}", o.tum.string(), reader->size(), detections->name());
  int lost = 0;
  for (size_t i = 0; i < reader->size(); ++i) {
    std::string why;
    auto frame = reader->read(i, &why);
    if (!frame) {
      spdlog::warn("frame {}: skipped: {}", i, why);
      continue;
    }
    const auto r = tracker.track(*frame);
    log_tracking_problem(*frame, r);
    using slam::tracking::TrackingState;
    if (r.state == TrackingState::kLost || r.state == TrackingState::kSkipped) {
      ++lost;  // no trustworthy pose: not mapped
      continue;
    }
    if (!r.keyframe) continue;
    std::vector<std::string> warnings;
    detections->detect(*frame, &warnings);
    for (const auto& w : warnings) spdlog::warn("{}", w);
    run.add(*frame, r.T_world_camera, &tracker.last_features().lines);
  }
  if (lost > 0) spdlog::warn("{} frames without a trustworthy pose were not mapped", lost);
  return kExitOk;
}
}  // namespace

int run_map(const MapOptions& o) {
  const auto t0 = Clock::now();
  if (o.scene.empty() == o.tum.empty()) {
    std::fprintf(stderr, "activemap map: give either --scene or --tum\n");
    return kExitBadInput;
  }
  if (!o.tum.empty() && o.detector.empty() == o.detections.empty()) {
    std::fprintf(stderr, "activemap map: with --tum give either --detector onnx|MODEL or --detections DIR\n");
    return kExitBadInput;
  }
  std::string shape_error;
  const auto shapes = slam::objects::ShapeTable::load((hw::asset_root() / "shapes.yaml").string(), &shape_error);
  if (!shapes) {
    std::fprintf(stderr, "activemap map: %s\n", shape_error.c_str());
    return kExitFailure;
  }
  MapRun run{slam::ObjectMapper(*shapes, mapper_options(o))};
  std::optional<hw::sim::Scene> scene;
  int rc = kExitOk;
  if (!o.scene.empty()) {
    scene = load_scene_for_command(o.scene);
    if (!scene) return kExitBadInput;
    rc = map_simulated(o, *scene, run);
  } else {
    rc = map_recorded(o, run);
  }
  if (rc != kExitOk) return rc;
  if (run.mapped_frames == 0) {
    std::fprintf(stderr, "activemap map: no frame could be mapped (no table plane found or no usable pose)\n");
    return kExitFailure;
  }

  const slam::ObjectMap map = run.mapper.map();
  std::filesystem::create_directories(o.out);
  slam::write_object_map(o.out / "map.json", map);
  slam::write_object_map_glb(o.out / "map.glb", map);
  write_png_atomic(o.out / "overlay.png", draw_map_overlay(run.last_frame.bgr, map, run.last_pose, run.last_frame.K));
  std::string written = "map.json, map.glb, overlay.png";
  RunInfo info;
  info.command = "map";
  info.seed = o.seed ? std::to_string(*o.seed) : "scene";
  if (scene) {
    slam::eval::ObjectMetricOptions mo;
    mo.max_match_distance = kMatchGate_m;
    const auto metrics = slam::eval::evaluate_objects(map_solids(map), scene_truth_solids(*scene), mo);
    slam::io::write_file_atomic(o.out / "metrics.json", metrics_json(metrics));
    slam::io::write_file_atomic(o.out / "metrics.md",
                                metrics_markdown(metrics, "Object map of " + scene->file.filename().string() + " (" +
                                                              o.views + " views, " + o.poses + " poses)"));
    written += ", metrics.json, metrics.md";
    std::printf("%zu objects (of %zu true): mean 3D IoU %.3f, 2D IoU %.3f, CDE %.2f cm, YAE %.1f deg, %d missed\n",
                map.objects.size(), scene->objects.size(), metrics.mean_iou3d, metrics.mean_iou2d, metrics.mean_cde_cm,
                metrics.mean_yae_deg, metrics.missed);
  } else {
    std::printf("%zu objects from %d keyframes\n", map.objects.size(), run.mapped_frames);
    for (const auto& obj : map.objects)
      std::printf("  %-12s %-8s centre %.3f %.3f %.3f m, size %.3f x %.3f x %.3f m, %d observations\n",
                  obj.class_name.c_str(), to_string(obj.shape), obj.centre.x(), obj.centre.y(), obj.centre.z(),
                  2 * obj.half_extents.x(), 2 * obj.half_extents.y(), 2 * obj.half_extents.z(), obj.observations);
  }
  if (!run.pose_errors_m.empty()) {
    double s = 0.0, mx = 0.0;
    for (double e : run.pose_errors_m) {
      s += e * e;
      mx = std::max(mx, e);
    }
    const double rms = std::sqrt(s / static_cast<double>(run.pose_errors_m.size()));
    std::printf("tracked camera positions at the mapped frames: rms %.2f mm, max %.2f mm off the truth\n", rms * 1e3,
                mx * 1e3);
    info.results = {{"tracked_position_rms_m", rms}, {"tracked_position_max_m", mx}};
  }
  info.wall_s = seconds_since(t0);
  info.timings_s = {{"mapping", run.mapping_s},
                    {"median_frame_association", 1e-3 * median_of(run.association_ms)},
                    {"median_frame_isolation_forest", 1e-3 * median_of(run.isolation_ms)},
                    {"median_frame_initial_pose", 1e-3 * median_of(run.initial_pose_ms)},
                    {"median_frame_optimisation", 1e-3 * median_of(run.optimise_ms)},
                    {"median_frame_total", 1e-3 * median_of(run.frame_ms)}};
  spdlog::info("per mapped frame (median, ms): association {:.2f}, isolation forest {:.2f}, initial pose {:.2f}, "
               "optimisation {:.2f}, total {:.2f}",
               median_of(run.association_ms), median_of(run.isolation_ms), median_of(run.initial_pose_ms),
               median_of(run.optimise_ms), median_of(run.frame_ms));
  write_run_info(o.out, info);
  std::printf("wrote %s/{%s, run.json}\n", o.out.c_str(), written.c_str());
  return kExitOk;
}

}  // namespace activemap::app
