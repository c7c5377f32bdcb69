#include "view_inputs.hpp"

#include <spdlog/spdlog.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "../bag_input.hpp"
#include "../live_input.hpp"
#include "../pose_choice.hpp"
#include "../run_info.hpp"
#include "../scene_input.hpp"
#include "../sim_input.hpp"
#include "../tum_input.hpp"
#include "activemap/hw/replay/detection_source.hpp"
#include "activemap/hw/replay/tum_frame_source.hpp"
#include "activemap/pipeline/default_assets.hpp"
#include "activemap/slam/map/map_json.hpp"

namespace activemap::app::view {

namespace {

std::optional<ViewInputs> bad(const std::string& msg, int* rc) {
  std::fprintf(stderr, "activemap view: %s\n", msg.c_str());
  *rc = kExitBadInput;
  return std::nullopt;
}

}  // namespace

std::optional<ViewInputs> open_view_inputs(const ViewCommandOptions& o, int* rc) {
  ViewInputs in;
  const bool recorded = !o.tum.empty() || !o.bag.file.empty() || o.live;
  std::filesystem::path map_file = o.map;
  if (!o.run.empty()) {
    if (!std::filesystem::is_directory(o.run)) return bad("--run " + o.run.string() + ": no such folder", rc);
    if (map_file.empty()) map_file = o.run / "map.json";
  }
  if (!map_file.empty()) {
    try {
      in.map = slam::read_object_map(map_file);
    } catch (const std::exception& e) {
      return bad(std::string("map: ") + e.what(), rc);
    }
    in.map_given = true;
  }
  if (recorded) {
    if (!o.scene.empty() || !o.run.empty()) return bad("recorded frames take no --scene or --run (give --map)", rc);
    if (!o.detector.empty() && !o.detections.empty()) return bad("give --detector or --detections, not both", rc);
    if (o.live && !live_poses_ok("view", o.poses)) {
      *rc = kExitBadInput;
      return std::nullopt;
    }
    const auto poses = choose_poses("view", o.poses, "tracked", false);
    if (!poses) {
      *rc = kExitBadInput;
      return std::nullopt;
    }
    std::vector<slam::eval::StampedPose> groundtruth;
    if (o.live) {
      in.frames = open_live_source_for_command("view", o.live_device, o.intrinsics, o.max_frames, rc);
      if (!in.frames) return std::nullopt;
    } else if (!o.bag.file.empty()) {
      auto bag = open_bag_input_for_command("view", o.bag, o.intrinsics, o.stride, o.max_frames, *poses == "groundtruth");
      if (!bag) return bad("cannot open the bag", rc);
      groundtruth = std::move(bag->groundtruth);
      in.frames = std::move(bag->frames);
    } else {
      auto tum = open_tum_source_for_command("view", o.tum, o.intrinsics, o.stride, o.max_frames);
      if (!tum) {
        *rc = kExitBadInput;
        return std::nullopt;
      }
      groundtruth = tum->reader().groundtruth();
      in.frames = std::make_unique<hw::replay::TumFrameSource>(std::move(*tum));
    }
    if (*poses == "groundtruth") {
      auto t = pipeline::TrajectoryPoses::make(groundtruth, "groundtruth");
      if (!t) return bad("--poses groundtruth: no usable ground truth (" + t.why() + ")", rc);
      in.poses = std::make_unique<pipeline::TrajectoryPoses>(std::move(*t));
    } else {
      pipeline::TrackedPoseOptions tracked;
      if (o.seed) tracked.tracker.seed = *o.seed;
      in.poses = std::make_unique<pipeline::TrackedPoses>(tracked);
    }
    if (!in.map_given) {
      auto d = o.detections.empty() ? hw::replay::make_fastestdet(o.detector.empty() ? "onnx" : o.detector)
                                    : hw::replay::make_detection_folder(o.detections);
      if (!d) return bad(std::string(o.detections.empty() ? "--detector: " : "--detections: ") + d.why(), rc);
      in.detections = std::move(*d);
    }
    in.source_name = in.frames->name();
  } else {
    if (!o.intrinsics.empty() || o.stride != 1 || o.max_frames != 0 || !o.detector.empty() || !o.detections.empty())
      return bad("--intrinsics, --stride, --max-frames, --detector and --detections are for recorded frames", rc);
    std::filesystem::path scene_file = o.scene;
    if (scene_file.empty() && !o.run.empty()) scene_file = scene_of_run(o.run);
    if (scene_file.empty()) return bad("give --scene FILE (or --run DIR), --tum DIR, --bag FILE or --live", rc);
    const std::optional<hw::sim::Scene> scene = load_scene_for_command(scene_file);
    if (!scene) {
      *rc = kExitBadInput;
      return std::nullopt;
    }
    const std::string poses = o.poses.empty() ? "truth" : o.poses;
    if (poses != "truth" && poses != "tracked" && poses != "arm")
      return bad("--poses for the simulated desk: truth, tracked or arm, not \"" + poses + "\"", rc);
    if (o.frames < 0 || o.frames > 10000) return bad("--frames must be in [0, 10000]", rc);
    hw::replay::SimSequenceOptions so;
    so.path = o.path;
    so.frames = o.frames;
    so.noise = !o.no_noise;
    so.prior = poses != "truth";  // the arm's FK prior (IK per frame) only where a pose source uses it
    so.seed = o.seed;
    so.render_ahead = true;  // the camera renders the next frames while this one is shown
    auto sim = open_sim_sequence_for_command("view", *scene, so, rc);
    if (!sim) return std::nullopt;
    if (poses == "truth") {
      auto t = pipeline::TrajectoryPoses::make(sim->truth, "truth");
      if (!t) return bad(t.why(), rc);
      in.poses = std::make_unique<pipeline::TrajectoryPoses>(std::move(*t));
    } else if (poses == "arm") {
      in.poses = std::make_unique<pipeline::ArmPoses>();
    } else {
      pipeline::TrackedPoseOptions tracked;
      if (o.seed) tracked.tracker.seed = *o.seed;
      in.poses = std::make_unique<pipeline::TrackedPoses>(tracked);
    }
    in.detections = hw::replay::make_frame_detections();
    in.up_world = Eigen::Vector3d::UnitZ();
    for (const auto& l : scene->lights)
      in.lights.push_back({l.direction.cast<float>(), l.colour.cast<float>(), static_cast<float>(l.intensity)});
    in.ambient = static_cast<float>(scene->ambient);
    in.simulated = true;
    in.scene_name = scene_file.filename().string();
    in.source_name = "sim:" + in.scene_name + " " + o.path;
    in.frames = std::move(sim->sequence);
  }
  if (!in.map_given) {
    auto shapes = pipeline::default_shape_table();
    if (!shapes) {
      std::fprintf(stderr, "activemap view: %s\n", shapes.why().c_str());
      *rc = kExitFailure;
      return std::nullopt;
    }
    pipeline::MapBuilderOptions mo;
    mo.mapper.seed = o.seed.value_or(1);
    mo.up_world = in.up_world;
    in.builder = std::make_unique<pipeline::MapBuilder>(std::move(*shapes), mo);
  }
  if (!map_file.empty()) in.scene_name += (in.scene_name.empty() ? "" : ", ") + map_file.filename().string();
  return in;
}

}  // namespace activemap::app::view
