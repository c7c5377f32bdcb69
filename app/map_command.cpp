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

#include "activemap/hw/asset_paths.hpp"
#include "activemap/hw/replay/detection_source.hpp"
#include "activemap/hw/replay/sim_sequence.hpp"
#include "activemap/hw/replay/tum_folder_reader.hpp"
#include "activemap/render/render_error.hpp"
#include "activemap/slam/io/atomic_file.hpp"
#include "activemap/slam/mapping/object_mapper.hpp"
#include "activemap/slam/tracking/tracker.hpp"
#include "commands.hpp"
#include "map_outputs.hpp"
#include "map_session.hpp"
#include "run_info.hpp"
#include "tum_input.hpp"
#include "scene_input.hpp"

namespace activemap::app {

namespace {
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
  auto reader = open_tum_for_command("map", o.tum, o.intrinsics, o.stride, o.max_frames);
  if (!reader) return kExitBadInput;
  std::string error;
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
  const auto metrics = write_map_results(
      o.out, map, run.last_frame, run.last_pose, scene ? &*scene : nullptr,
      scene ? "Object map of " + scene->file.filename().string() + " (" + o.views + " views, " + o.poses + " poses)"
            : std::string());
  std::string written = "map.json, map.glb, overlay.png";
  RunInfo info;
  info.command = "map";
  info.seed = o.seed ? std::to_string(*o.seed) : "scene";
  if (metrics) {
    written += ", metrics.json, metrics.md";
    std::printf("%zu objects (of %zu true): mean 3D IoU %.3f, 2D IoU %.3f, CDE %.2f cm, YAE %.1f deg, %d missed\n",
                map.objects.size(), scene->objects.size(), metrics->mean_iou3d, metrics->mean_iou2d,
                metrics->mean_cde_cm, metrics->mean_yae_deg, metrics->missed);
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
  info.timings_s = run.timings_s();
  write_run_info(o.out, info);
  std::printf("wrote %s/{%s, run.json}\n", o.out.c_str(), written.c_str());
  return kExitOk;
}

}  // namespace activemap::app
