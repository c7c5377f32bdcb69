// activemap ar: virtual glTF models in the mapped desk. The simulated camera renders the
// scene along a new arc around the models (or the run's trajectory.tum); the AR
// compositor draws the models hidden by the map's solids; physics::World lets dropped
// models hit the real objects and fall to the desk. Writes the video (H.264 .mp4, or MJPG
// .avi), <stem>_sheet.png (8 frames) and run.json; --window shows the frames in GLFW. With
// --tum DIR, --bag FILE or --live [DEVICE] the models go over recorded (or live) frames
// instead (app/ar_recorded.hpp).
#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <set>

#include "activemap/hw/replay/detection_source.hpp"
#include "activemap/hw/replay/tum_folder_reader.hpp"
#include "activemap/hw/sim/sim_camera.hpp"
#include "activemap/hw/sim/sim_frame_prefetch.hpp"
#include "activemap/physics/world.hpp"
#include "activemap/render/ar_compositor.hpp"
#include "activemap/render/render_error.hpp"
#include "activemap/render/video_writer.hpp"
#include "activemap/render/window_viewer.hpp"
#include "activemap/slam/map/map_json.hpp"
#include "ar_map_solids.hpp"
#include "ar_model.hpp"
#include "body_contacts.hpp"
#include "bag_input.hpp"
#include "live_input.hpp"
#include "ar_recorded.hpp"
#include "commands.hpp"
#include "map_outputs.hpp"
#include "number_list.hpp"
#include "pose_choice.hpp"
#include "run_info.hpp"
#include "scene_input.hpp"
#include "tum_input.hpp"
#include "output_folder.hpp"

namespace activemap::app {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

enum class Release { drop, place, fixed };

struct Placement {
  Release kind;
  Eigen::Vector3d position;  // body frame origin (bottom centre), world
};

const char* release_name(Release r) { return r == Release::drop ? "drop" : r == Release::place ? "place" : "fixed"; }

// A 50-degree arc around `target`, 0.42 m away horizontally and 0.32 m above it, on the
// side of the arm base (the camera looks away from the arm, as the wrist camera does).
std::vector<slam::Isometry3> orbit_path(const Eigen::Vector3d& target, const Eigen::Vector2d& base_xy, int frames) {
  Eigen::Vector2d away = target.head<2>() - base_xy;
  if (away.norm() < 1e-6) away = Eigen::Vector2d::UnitX();
  const double heading = std::atan2(away.y(), away.x());
  std::vector<slam::Isometry3> poses;
  for (int i = 0; i < frames; ++i) {
    const double s = frames == 1 ? 0.5 : static_cast<double>(i) / (frames - 1);
    const double a = heading + std::numbers::pi + (s - 0.5) * 50.0 * kDeg;
    const Eigen::Vector3d eye = target + Eigen::Vector3d(0.42 * std::cos(a), 0.42 * std::sin(a), 0.32);
    slam::Isometry3 T;
    slam::camera_look_at(eye, target, &T);
    poses.push_back(T);
  }
  return poses;
}

// z of the table plane n . x + d = 0 above (x, y).
double desk_z_at(const slam::TablePlane& t, const Eigen::Vector2d& xy) {
  return -(t.normal.x() * xy.x() + t.normal.y() * xy.y() + t.d) / t.normal.z();
}

int bad_input(const std::string& msg) {
  std::fprintf(stderr, "activemap ar: %s\n", msg.c_str());
  return kExitBadInput;
}

// --tum DIR: the recorded frames, their tracked or ground-truth poses, the detector that
// maps them (unless --map); the rest is run_ar_recorded's (any hw::FrameSource).
// AR over recorded frames: a TUM folder, a ROS 1 bag or a live OpenNI2 camera, posed by the
// tracker or the recording's ground truth.
int run_ar_recorded_source(const ArCommandOptions& o) {
  if (!o.run.empty() || !o.scene.empty()) return bad_input("recorded frames take no --run or --scene");
  if (!o.detector.empty() && !o.detections.empty()) return bad_input("give --detector or --detections, not both");
  if (o.live && !o.detections.empty()) return bad_input("--detections need recorded frames, not --live");
  if (o.live && !live_poses_ok("ar", o.poses)) return kExitBadInput;
  const auto poses = choose_poses("ar", o.poses, "tracked", false);
  if (!poses) return kExitBadInput;
  std::unique_ptr<hw::FrameSource> source;
  std::vector<slam::eval::StampedPose> groundtruth;
  std::string groundtruth_file;
  if (o.live) {
    int rc = kExitOk;
    source = open_live_source_for_command("ar", o.live_device, o.intrinsics, o.max_frames, &rc);
    if (!source) return rc;
  } else if (!o.bag.file.empty()) {
    auto bag = open_bag_input_for_command("ar", o.bag, o.intrinsics, o.stride, o.max_frames, *poses == "groundtruth");
    if (!bag) return kExitBadInput;
    groundtruth = std::move(bag->groundtruth);
    groundtruth_file = o.bag.groundtruth.string();
    source = std::move(bag->frames);
  } else {
    auto tum = open_tum_source_for_command("ar", o.tum, o.intrinsics, o.stride, o.max_frames);
    if (!tum) return kExitBadInput;
    groundtruth = tum->reader().groundtruth();
    groundtruth_file = (o.tum / "groundtruth.txt").string();
    source = std::make_unique<hw::replay::TumFrameSource>(std::move(*tum));
  }
  ArRecordedInput in;
  in.frames = source.get();
  in.config = {{"source", source->name()}};
  std::unique_ptr<pipeline::PoseSource> pose_source;
  if (*poses == "groundtruth") {
    auto t = pipeline::TrajectoryPoses::make(groundtruth, "groundtruth");
    if (!t) return bad_input("--poses groundtruth: no usable " + groundtruth_file + " (" + t.why() + ")");
    pose_source = std::make_unique<pipeline::TrajectoryPoses>(std::move(*t));
  } else {
    pipeline::TrackedPoseOptions tracked;
    if (o.seed) tracked.tracker.seed = *o.seed;
    pose_source = std::make_unique<pipeline::TrackedPoses>(tracked);
  }
  in.poses = pose_source.get();
  std::unique_ptr<hw::DetectionSource> detections;
  if (!o.map.empty()) {
    try {
      in.map = slam::read_object_map(o.map);
    } catch (const std::exception& e) {
      return bad_input(std::string("--map: ") + e.what());
    }
    in.config["map"] = o.map.string();
  } else {
    auto d = o.detections.empty() ? hw::replay::make_fastestdet(o.detector.empty() ? "onnx" : o.detector)
                                  : hw::replay::make_detection_folder(o.detections);
    if (!d) return bad_input(std::string(o.detections.empty() ? "--detector: " : "--detections: ") + d.why());
    detections = std::move(*d);
    in.detections = detections.get();
    in.config["detections"] = detections->name();
  }
  return run_ar_recorded(in, o);
}

}  // namespace

int run_ar(const ArCommandOptions& o) {
  if (!o.tum.empty() || !o.bag.file.empty() || o.live) return run_ar_recorded_source(o);
  if (!o.place_on_table.empty() || !o.drop_on_table.empty())
    return bad_input("--place-on-table and --drop-on-table need recorded frames (--tum, --bag or --live)");
  if (!o.intrinsics.empty() || o.stride != 1 || o.max_frames != 0 || !o.detector.empty() || !o.detections.empty() ||
      !o.poses.empty())
    return bad_input("--intrinsics, --stride, --max-frames, --detector, --detections and --poses are for recorded "
                     "frames (--tum, --bag or --live)");
  const auto t0 = std::chrono::steady_clock::now();
  // --- inputs ---------------------------------------------------------------------------
  if (o.out.empty()) return bad_input("give --out FILE.mp4");
  if (o.frames < 1 || o.frames > 10000) return bad_input("--frames must be in [1, 10000]");
  if (!(o.fps > 0.0) || o.fps > 240.0) return bad_input("--fps must be in (0, 240]");
  if (!(o.size_m > 0.0) || o.size_m > 2.0) return bad_input("--size must be in (0, 2] m");
  if (!(o.density > 0.0) || !std::isfinite(o.density)) return bad_input("--density must be > 0");
  if (o.path != "orbit" && o.path != "run") return bad_input("--path must be orbit or run");
  render::ArOcclusion occlusion = render::ArOcclusion::map_solids;
  if (o.occlusion == "depth") occlusion = render::ArOcclusion::sensor_depth;
  else if (o.occlusion == "none") occlusion = render::ArOcclusion::none;
  else if (!o.occlusion.empty() && o.occlusion != "map") return bad_input("--occlusion must be map, depth or none");
  if (o.run.empty() && (o.scene.empty() || o.map.empty()))
    return bad_input("give --run DIR, or --scene FILE and --map map.json, or --tum DIR");
  if (!o.run.empty() && !std::filesystem::is_directory(o.run))
    return bad_input("--run " + o.run.string() + ": no such folder");
  std::filesystem::path scene_file = o.scene, map_file = o.map;
  if (scene_file.empty()) {
    scene_file = scene_of_run(o.run);
    if (scene_file.empty())
      return bad_input(o.run.string() + "/run.json names no --scene; give --scene FILE");
  }
  if (map_file.empty()) map_file = o.run / "map.json";
  if (o.path == "run" && o.run.empty()) return bad_input("--path run needs --run DIR (its trajectory.tum)");

  std::vector<Placement> placements;
  std::string error;
  for (const std::string& d : o.drop) {
    const auto v = parse_number_list(d, 3, &error);
    if (!v) return bad_input("--drop \"" + d + "\": " + error);
    placements.push_back({Release::drop, {(*v)[0], (*v)[1], (*v)[2]}});
  }
  for (const std::string& d : o.fixed) {
    const auto v = parse_number_list(d, 3, &error);
    if (!v) return bad_input("--fixed \"" + d + "\": " + error);
    placements.push_back({Release::fixed, {(*v)[0], (*v)[1], (*v)[2]}});
  }
  for (const std::string& d : o.place) {
    const auto v = parse_number_list(d, 2, &error);
    if (!v) return bad_input("--place \"" + d + "\": " + error);
    placements.push_back({Release::place, {(*v)[0], (*v)[1], 0.0}});
  }
  if (placements.empty()) return bad_input("give at least one --drop, --place or --fixed");
  if (o.window) {
    std::string why;
    if (!render::window_display_available(&why)) return bad_input("--window: " + why);
  }

  const std::optional<hw::sim::Scene> loaded = load_scene_for_command(scene_file);
  if (!loaded) return kExitBadInput;
  const hw::sim::Scene& scene = *loaded;
  slam::ObjectMap map;
  try {
    map = slam::read_object_map(map_file);
  } catch (const std::exception& e) {
    return bad_input(std::string("map: ") + e.what());
  }
  std::optional<ArModel> model;
  try {
    model = make_ar_model(render::load_gltf(o.model), o.size_m);
  } catch (const std::exception& e) {
    return bad_input(std::string("--model: ") + e.what());
  }
  if (!(map.table.normal.z() > 0.5)) return bad_input("map: the table plane is not horizontal enough for AR");
  Eigen::Vector2d centre_xy = Eigen::Vector2d::Zero();
  for (const Placement& p : placements) centre_xy += p.position.head<2>();
  centre_xy /= static_cast<double>(placements.size());
  const double desk_z = desk_z_at(map.table, centre_xy);
  for (Placement& p : placements)
    if (p.kind == Release::place) p.position.z() = desk_z_at(map.table, p.position.head<2>()) + 0.0005;

  // --- physics ----------------------------------------------------------------------------
  physics::World world;
  std::vector<physics::BodyId> bodies;
  BodyContacts contacts;  // what each body touched, ever and in the last frame
  try {
    world.sync_map(map);
    physics::VirtualBodyShape shape;
    shape.points_m = model->hull_points_m;
    const Eigen::Isometry3d R_yaw(Eigen::AngleAxisd(o.yaw_deg * kDeg, Eigen::Vector3d::UnitZ()));
    for (const Placement& p : placements) {
      Eigen::Isometry3d T = R_yaw;
      T.translation() = p.position;
      bodies.push_back(world.add_virtual_body(shape, o.density, T, p.kind == Release::fixed));
    }
  } catch (const std::invalid_argument& e) {
    return bad_input(std::string("physics: ") + e.what());
  }
  contacts.attach(world);

  // --- camera path ------------------------------------------------------------------------
  std::vector<slam::Isometry3> poses;
  if (o.path == "run") {
    std::vector<slam::eval::StampedPose> traj;
    try {
      traj = hw::replay::read_tum_trajectory(o.run / "trajectory.tum");
    } catch (const std::exception& e) {
      return bad_input(o.run.string() + "/trajectory.tum: " + e.what());
    }
    if (traj.empty()) return bad_input(o.run.string() + "/trajectory.tum holds no poses");
    for (int i = 0; i < o.frames; ++i)
      poses.push_back(traj[static_cast<size_t>(i) * traj.size() / static_cast<size_t>(o.frames)].T);
  } else {
    const Eigen::Vector3d target(centre_xy.x(), centre_xy.y(), desk_z + 0.05);
    poses = orbit_path(target, scene.arm.T_world_base.translation().head<2>(), o.frames);
  }

  // --- rendering --------------------------------------------------------------------------
  hw::sim::SimCameraOptions copt;
  copt.sensor_noise = !o.no_noise;
  copt.detector_noise = false;
  copt.masks = false;
  copt.seed = o.seed;
  std::unique_ptr<hw::sim::SimFramePrefetch> camera;  // renders frame i + 1 while frame i is composited
  std::unique_ptr<render::ArCompositor> compositor;
  std::unique_ptr<render::VideoWriter> video;
  std::unique_ptr<render::WindowViewer> viewer;
  const slam::PinholeCamera& K = scene.camera.intrinsics;
  int model_index = -1;
  try {
    camera = std::make_unique<hw::sim::SimFramePrefetch>(scene, copt, poses, o.fps);
    compositor = std::make_unique<render::ArCompositor>();
    model_index = compositor->add_model(model->gltf);
    compositor->set_solids(ar_solids_of_map(map));
    compositor->set_desk_height(desk_z);
    std::vector<render::DirectionalLight> lights;
    for (const auto& l : scene.lights)
      lights.push_back({l.direction.cast<float>(), l.colour.cast<float>(), static_cast<float>(l.intensity)});
    compositor->set_lights(lights, static_cast<float>(scene.ambient));
    video = std::make_unique<render::VideoWriter>(o.out, cv::Size(K.width, K.height), o.fps);
    if (o.window) viewer = std::make_unique<render::WindowViewer>(K.width, K.height, "activemap ar");
  } catch (const render::RenderError& e) {
    std::fprintf(stderr, "activemap ar: %s\n", e.what());
    return kExitFailure;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "activemap ar: %s\n", e.what());
    return kExitFailure;
  }
  spdlog::info("ar: {} ({} triangles, {:.3f} x {:.3f} x {:.3f} m), {} bodies, {} map objects, {} frames, video {} ({})",
               o.model.string(), model->gltf.triangle_count(), model->size_m.x(), model->size_m.y(), model->size_m.z(),
               bodies.size(), map.objects.size(), o.frames, shown_path(video->path()).string(), video->codec());

  render::ArOptions aopt;
  aopt.occlusion = occlusion;
  aopt.wireframe = o.wireframe;
  std::vector<cv::Mat> sheet_frames;
  std::vector<int> sheet_at;
  for (int k = 0; k < 8; ++k) sheet_at.push_back(o.frames == 1 ? 0 : k * (o.frames - 1) / 7);
  double render_s = 0.0, composite_s = 0.0, physics_s = 0.0;
  bool window_closed = false;
  const auto t_loop = std::chrono::steady_clock::now();
  double loop_s = 0.0;  // the frame loop end to end: physics, camera, composite, video, window
  try {
    for (int i = 0; i < o.frames; ++i) {
      const auto a = std::chrono::steady_clock::now();
      if (i > 0) {
        contacts.new_frame();
        world.step(1.0 / o.fps);
      }
      const auto b = std::chrono::steady_clock::now();
      const hw::sim::SimFrame f = camera->next();  // capture(poses[i], i, i / fps), rendered ahead
      const auto c = std::chrono::steady_clock::now();
      std::vector<render::ArInstance> instances;
      for (physics::BodyId id : bodies) {
        if (!world.has_body(id)) continue;  // fell off the desk
        const Eigen::Matrix4f T = world.T_world_body(id).matrix().cast<float>() * model->T_body_gltf;
        instances.push_back({model_index, T});
      }
      render::RenderCamera rc{K, f.T_world_camera, scene.camera.near_m, scene.camera.far_m};
      const render::ArFrame out = compositor->compose(rc, f.bgr, instances, aopt, f.depth);
      const auto d = std::chrono::steady_clock::now();
      physics_s += std::chrono::duration<double>(b - a).count();
      render_s += std::chrono::duration<double>(c - b).count();
      composite_s += std::chrono::duration<double>(d - c).count();
      video->write(out.bgr);
      for (int s : sheet_at)
        if (s == i) sheet_frames.push_back(out.bgr.clone());
      if (viewer && !window_closed && !viewer->show(out.bgr)) window_closed = true;
      if ((i + 1) % 30 == 0 || i + 1 == o.frames) spdlog::info("frame {}/{}", i + 1, o.frames);
    }
    loop_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_loop).count();
    video->close();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "activemap ar: %s\n", e.what());
    return kExitFailure;
  }
  viewer.reset();
  const std::filesystem::path dir = video->path().has_parent_path() ? video->path().parent_path() : ".";
  const std::filesystem::path sheet_file = dir / (video->path().stem().string() + "_sheet.png");
  write_png_atomic(sheet_file, render::make_contact_sheet(sheet_frames, 4, 320));

  // --- report -----------------------------------------------------------------------------
  RunInfo info;
  info.command = "ar";
  info.seed = o.seed ? std::to_string(*o.seed) : "scene";
  for (size_t k = 0; k < bodies.size(); ++k) {
    const physics::BodyId id = bodies[k];
    const std::string name = "body" + std::to_string(k + 1) + "_" + release_name(placements[k].kind);
    const bool hit_map = contacts.ever_hit_map(id);
    const bool on_desk = contacts.ever_touched(id, physics::kDeskId);
    if (!world.has_body(id)) {
      std::printf("%s: fell off the desk\n", name.c_str());
      info.results.push_back({name + "_fell_off", 1.0});
      continue;
    }
    const Eigen::Isometry3d T = world.T_world_body(id);
    const Eigen::Vector3d p = T.translation();
    double lowest = std::numeric_limits<double>::infinity();  // of the hull, above the desk
    for (const Eigen::Vector3d& q : model->hull_points_m) lowest = std::min(lowest, map.table.height_at(T * q));
    const double speed = world.linear_velocity(id).norm();
    const bool rests_on_map = contacts.touching_map(id);
    std::printf("%s: %s a map object, %s the desk; ends at (%.3f, %.3f, %.3f) m, lowest point %.3f m above the "
                "desk, %.3f m/s%s\n",
                name.c_str(), hit_map ? "hit" : "did not hit", on_desk ? "touched" : "did not touch", p.x(), p.y(),
                p.z(), lowest, speed, rests_on_map ? ", touching a map object" : "");
    info.results.push_back({name + "_hit_map_object", hit_map ? 1.0 : 0.0});
    info.results.push_back({name + "_touched_desk", on_desk ? 1.0 : 0.0});
    info.results.push_back({name + "_final_lowest_point_m", lowest});
    info.results.push_back({name + "_final_on_map_object", rests_on_map ? 1.0 : 0.0});
    info.results.push_back({name + "_final_speed_mps", speed});
  }
  const auto t1 = std::chrono::steady_clock::now();
  info.wall_s = std::chrono::duration<double>(t1 - t0).count();
  info.timings_s = {{"mean_frame_physics", physics_s / o.frames},
                    {"mean_frame_sim_camera", render_s / o.frames},
                    {"mean_frame_composite", composite_s / o.frames},
                    {"mean_frame_end_to_end", loop_s / o.frames}};
  // run.json beside the video, unless that folder is another command's run folder.
  bool other_run = false;
  if (std::ifstream in(shown_path(dir) / "run.json"); in) {
    try {
      other_run = nlohmann::json::parse(in).value("command", "") != "ar";
    } catch (const std::exception&) {
      other_run = true;
    }
  }
  if (!other_run) write_run_info(dir, info);
  std::printf("wrote %s (%s, %d frames %dx%d at %.0f fps), %s%s\n", shown_path(video->path()).c_str(), video->codec().c_str(),
              video->frames_written(), K.width, K.height, o.fps, shown_path(sheet_file).c_str(),
              other_run ? "" : (", " + shown_path(dir / "run.json").string()).c_str());
  std::printf("mean per frame: composite %.1f ms, simulated camera %.1f ms, physics %.2f ms; end to end %.1f ms "
              "(%.1f fps, video and window included)\n",
              1e3 * composite_s / o.frames, 1e3 * render_s / o.frames, 1e3 * physics_s / o.frames,
              1e3 * loop_s / o.frames, loop_s > 0.0 ? o.frames / loop_s : 0.0);
  return kExitOk;
}

}  // namespace activemap::app
