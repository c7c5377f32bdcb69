// activemap map: builds the object map from frames with poses and detections, through
// pipeline::MappingSession:
//   --scene FILE --views init|orbit   the simulated desk along a scripted path (SimSequence)
//                                     with its detector; metrics against the scene's truth
//   --tum DIR --detector onnx | --detections DIR
//                                     a recorded TUM RGB-D folder
//   --bag FILE --detector onnx | --detections DIR
//                                     a recorded ROS 1 bag (app/bag_input.hpp)
//   --live [DEVICE] --detector onnx   a live OpenNI2 camera until Ctrl-C (app/live_input.hpp)
//   --poses tracked|groundtruth|arm   the tracker (with the arm's FK prior where the frames
//                                     have one), the ground truth (the simulator's, a TUM
//                                     folder's groundtruth.txt) or the arm's FK alone
//   --truth FILE                      recorded input: true objects to score the map against
//                                     (app/truth_input.hpp)
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "activemap/hw/replay/detection_source.hpp"
#include "activemap/hw/replay/sim_sequence.hpp"
#include "activemap/hw/replay/tum_frame_source.hpp"
#include "activemap/pipeline/default_assets.hpp"
#include "activemap/pipeline/mapping_session.hpp"
#include "activemap/pipeline/options_io.hpp"
#include "activemap/pipeline/sim/scene_evaluation.hpp"
#include "bag_input.hpp"
#include "commands.hpp"
#include "live_input.hpp"
#include "map_results.hpp"
#include "pose_choice.hpp"
#include "sim_input.hpp"
#include "run_info.hpp"
#include "scene_input.hpp"
#include "truth_input.hpp"
#include "tum_input.hpp"
#include "output_folder.hpp"

namespace activemap::app {

namespace {

// Everything a mapping run reads from: the frames, their poses and detections, the truth.
struct MapInputs {
  std::optional<hw::sim::Scene> scene;
  std::unique_ptr<hw::FrameSource> frames;
  std::unique_ptr<hw::DetectionSource> detections;
  std::unique_ptr<pipeline::PoseSource> poses;
  pipeline::TrackedPoseOptions tracked;
  std::unique_ptr<pipeline::Evaluation> evaluation;
  pipeline::RecordingEvaluation* recording_truth = nullptr;  // --truth: the evaluation, as what it is
  std::vector<slam::eval::StampedPose> groundtruth;          // a recording's ground-truth trajectory
  pipeline::MappingOptions options;
};

// The simulator along a scripted path. Returns an exit code.
int simulated_inputs(const MapOptions& o, const std::string& poses, MapInputs* in) {
  in->scene = load_scene_for_command(o.scene);
  if (in->scene && !o.detector_model.empty())  // --detector-model overrides the scene's
    in->scene->detector.model = hw::sim::parse_detector_model(o.detector_model).value_or(in->scene->detector.model);
  if (!in->scene) return kExitBadInput;
  hw::replay::SimSequenceOptions so;
  so.path = o.views;
  so.noise = !o.no_noise;
  so.prior = true;
  so.seed = o.seed;
  int rc = kExitOk;
  auto sim = open_sim_sequence_for_command("map", *in->scene, so, &rc);
  if (!sim) return rc;
  // init: the path stops at the four views (frames 0, 20, 40, 60 of 61); orbit: every
  // 10th frame. Without tracking only those frames are rendered.
  const size_t n = sim->sequence->frames();
  in->options.map_every = o.map_every > 0 ? o.map_every : o.views == "init" ? static_cast<int>((n - 1) / 3) : 10;
  in->options.map.up_world = Eigen::Vector3d::UnitZ();  // the arm's base frame
  if (poses == "groundtruth") {
    auto t = pipeline::TrajectoryPoses::make(sim->truth, "groundtruth");
    if (!t) {
      std::fprintf(stderr, "activemap map: %s\n", t.why().c_str());
      return kExitFailure;
    }
    in->poses = std::make_unique<pipeline::TrajectoryPoses>(std::move(*t));
  }
  in->evaluation = std::move(sim->evaluation);
  in->detections = hw::replay::make_frame_detections();
  spdlog::info("simulator: {} views ({} frames, every {}th mapped), {} poses, noise {}", o.views, n,
               in->options.map_every, poses, o.no_noise ? "off" : "on");
  in->frames = std::move(sim->sequence);
  return kExitOk;
}

// A recorded TUM folder or ROS bag. Returns an exit code.
int recorded_inputs(const MapOptions& o, const std::string& poses, MapInputs* in) {
  std::vector<slam::eval::StampedPose> groundtruth;
  std::string groundtruth_file;
  if (!o.bag.file.empty()) {
    auto bag = open_bag_input_for_command("map", o.bag, o.intrinsics, o.stride, o.max_frames,
                                          poses == "groundtruth");
    if (!bag) return kExitBadInput;
    groundtruth = std::move(bag->groundtruth);
    groundtruth_file = o.bag.groundtruth.string();
    in->frames = std::move(bag->frames);
  } else {
    auto source = open_tum_source_for_command("map", o.tum, o.intrinsics, o.stride, o.max_frames);
    if (!source) return kExitBadInput;
    groundtruth = source->reader().groundtruth();
    groundtruth_file = (o.tum / "groundtruth.txt").string();
    in->frames = std::make_unique<hw::replay::TumFrameSource>(std::move(*source));
  }
  if (poses == "groundtruth") {
    auto t = pipeline::TrajectoryPoses::make(groundtruth, "groundtruth");
    if (!t) {
      std::fprintf(stderr, "activemap map: --poses groundtruth: no usable %s (%s)\n", groundtruth_file.c_str(),
                   t.why().c_str());
      return kExitBadInput;
    }
    in->poses = std::make_unique<pipeline::TrajectoryPoses>(std::move(*t));
  }
  auto detections = o.detector.empty() ? hw::replay::make_detection_folder(o.detections)
                                        : hw::replay::make_fastestdet(o.detector);
  if (!detections) {
    std::fprintf(stderr, "activemap map: %s: %s\n", o.detector.empty() ? "--detections" : "--detector",
                 detections.why().c_str());
    return kExitBadInput;
  }
  in->detections = std::move(*detections);
  in->options.map_every = o.map_every;  // 0: the pose source's keyframes
  spdlog::info("{}: {} frames, {} poses, detections from {}", in->frames->name(), *in->frames->size(), poses,
               in->detections->name());
  in->groundtruth = groundtruth;
  return kExitOk;
}

// A live OpenNI2 camera with FastestDet; tracked poses. Returns an exit code.
int live_inputs(const MapOptions& o, MapInputs* in) {
  auto detections = hw::replay::make_fastestdet(o.detector);
  if (!detections) {
    std::fprintf(stderr, "activemap map: --detector: %s\n", detections.why().c_str());
    return kExitBadInput;
  }
  int rc = kExitOk;
  in->frames = open_live_source_for_command("map", o.live_device, o.intrinsics, o.max_frames, &rc);
  if (!in->frames) return rc;
  in->detections = std::move(*detections);
  in->options.map_every = o.map_every;  // 0: the tracker's keyframes
  spdlog::info("live camera {}: tracked poses, detections from {}", in->frames->name(), in->detections->name());
  return kExitOk;
}

}  // namespace

int run_map(const MapOptions& o) {
  const auto t0 = Clock::now();
  if (int(!o.scene.empty()) + int(!o.tum.empty()) + int(!o.bag.file.empty()) + int(o.live) != 1) {
    std::fprintf(stderr, "activemap map: give one of --scene, --tum, --bag and --live\n");
    return kExitBadInput;
  }
  if (o.live && (o.detector.empty() || !o.detections.empty())) {
    std::fprintf(stderr,
                 "activemap map: with --live give --detector onnx|MODEL (detection files need recorded frames)\n");
    return kExitBadInput;
  }
  if (o.live && !live_poses_ok("map", o.poses)) return kExitBadInput;
  if (o.scene.empty() && !o.live && o.detector.empty() == o.detections.empty()) {
    std::fprintf(stderr, "activemap map: with --tum or --bag give either --detector onnx|MODEL or --detections DIR\n");
    return kExitBadInput;
  }
  const bool simulated = !o.scene.empty();
  const auto poses = choose_poses("map", o.poses, simulated ? "groundtruth" : "tracked", simulated);
  if (!poses) return kExitBadInput;
  auto shapes = pipeline::default_shape_table();
  if (!shapes) {
    std::fprintf(stderr, "activemap map: %s\n", shapes.why().c_str());
    return kExitFailure;
  }
  MapInputs in;
  in.options.map.mapper.seed = o.seed.value_or(1);
  if (simulated && !o.truth.empty()) {
    std::fprintf(stderr, "activemap map: --truth is for recorded input; a scene file has its own truth\n");
    return kExitBadInput;
  }
  if (const int rc = simulated ? simulated_inputs(o, *poses, &in)
                     : o.live  ? live_inputs(o, &in)
                               : recorded_inputs(o, *poses, &in))
    return rc;
  if (!o.truth.empty()) {
    int rc = kExitOk;
    auto truth = open_truth_for_command("map", o.truth, in.groundtruth, *poses, in.frames->name(), &rc);
    if (!truth) return rc;
    in.recording_truth = truth.get();
    in.evaluation = std::move(truth);
  }
  if (*poses == "tracked") {
    if (o.seed) in.tracked.tracker.seed = *o.seed;
    in.poses = std::make_unique<pipeline::TrackedPoses>(in.tracked);
  } else if (*poses == "arm") {
    in.poses = std::make_unique<pipeline::ArmPoses>();
  }
  pipeline::MappingSession session(*in.frames, *in.poses, *in.detections, std::move(*shapes), in.options,
                                   in.evaluation.get());
  const pipeline::MappingResult result = session.run();
  if (result.bad_frames > 0) spdlog::warn("{} frames could not be read and were passed over", result.bad_frames);
  if (result.mapped_frames == 0) {
    std::fprintf(stderr, "activemap map: no frame could be mapped (no table plane found or no usable pose)\n");
    return kExitFailure;
  }

  const slam::ObjectMap& map = result.map;
  if (in.recording_truth && !align_map_to_truth("map", *in.poses, result.mapped_poses, in.recording_truth))
    return kExitFailure;
  const auto metrics = in.evaluation ? in.evaluation->score(map) : std::nullopt;
  write_map_results(o.out, map, session.builder().last_frame(), session.builder().last_pose(),
                    metrics ? &*metrics : nullptr,
                    in.scene ? "Object map of " + in.scene->file.filename().string() + " (" + o.views + " views, " +
                                   *poses + " poses)"
                             : "Object map of " + in.frames->name() + " (" + *poses + " poses) against " +
                                   o.truth.filename().string(),
                    in.recording_truth ? truth_metrics_fields(*in.recording_truth) : nlohmann::json::object());
  std::string written = "map.json, map.glb, overlay.png";
  RunInfo info;
  info.command = "map";
  info.seed = o.seed ? std::to_string(*o.seed) : "scene";
  info.config = {{"source", in.frames->name()},
                 {"poses", *poses},
                 {"detections", in.detections->name()},
                 {"mapping", pipeline::to_json(in.options)}};
  if (*poses == "tracked") info.config["tracking"] = pipeline::to_json(in.tracked);
  if (*poses == "groundtruth") info.config["groundtruth"] = pipeline::to_json(pipeline::TrajectoryPoseOptions{});
  if (!o.truth.empty()) info.config["truth"] = o.truth.string();
  if (metrics) {
    written += ", metrics.json, metrics.md";
    std::printf("%zu objects (of %zu true): mean 3D IoU %.3f, 2D IoU %.3f, CDE %.2f cm, YAE %.1f deg, %d missed\n",
                map.objects.size(), metrics->rows.size(), metrics->mean_iou3d, metrics->mean_iou2d,
                metrics->mean_cde_cm, metrics->mean_yae_deg, metrics->missed);
    if (in.recording_truth)
      for (const auto& r : metrics->rows)
        std::printf("  %-12s %-8s %s\n", r.name.c_str(), to_string(r.shape),
                    r.matched ? ("<- " + r.estimated_name + ": 3D IoU " + std::to_string(r.iou3d).substr(0, 5) +
                                 ", CDE " + std::to_string(*r.cde_cm).substr(0, 5) + " cm")
                                    .c_str()
                              : "missed");
  } else {
    std::printf("%zu objects from %d keyframes (%s poses)\n", map.objects.size(), result.mapped_frames,
                poses->c_str());
    for (const auto& obj : map.objects)
      std::printf("  %-12s %-8s centre %.3f %.3f %.3f m, size %.3f x %.3f x %.3f m, %d observations\n",
                  obj.class_name.c_str(), to_string(obj.shape), obj.centre.x(), obj.centre.y(), obj.centre.z(),
                  2 * obj.half_extents.x(), 2 * obj.half_extents.y(), 2 * obj.half_extents.z(), obj.observations);
  }
  if (*poses != "groundtruth" && !result.pose_errors_m.empty()) {
    double s = 0.0, mx = 0.0;
    for (double e : result.pose_errors_m) {
      s += e * e;
      mx = std::max(mx, e);
    }
    const double rms = std::sqrt(s / static_cast<double>(result.pose_errors_m.size()));
    std::printf("%s camera positions at the mapped frames: rms %.2f mm, max %.2f mm off the truth\n", poses->c_str(),
                rms * 1e3, mx * 1e3);
    info.results = {{"tracked_position_rms_m", rms}, {"tracked_position_max_m", mx}};
  }
  info.wall_s = seconds_since(t0);
  info.timings_s = result.timings_s;
  write_run_info(o.out, info);
  std::printf("wrote %s/{%s, run.json}\n", shown_path(o.out).c_str(), written.c_str());
  return kExitOk;
}

}  // namespace activemap::app
