// activemap render: renders the simulated desk from one camera or a named view set.
#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "activemap/hw/sim/frame_writer.hpp"
#include "activemap/hw/sim/scene_loader.hpp"
#include "activemap/hw/sim/sim_camera.hpp"
#include "activemap/render/render_error.hpp"
#include "activemap/slam/nbv/init_views.hpp"
#include "commands.hpp"
#include "scene_input.hpp"
#include "number_list.hpp"
#include "run_info.hpp"
#include "output_folder.hpp"

namespace activemap::app {

int run_render(const RenderOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::optional<hw::sim::Scene> loaded = load_scene_for_command(o.scene);
  if (!loaded) return kExitBadInput;
  const hw::sim::Scene& scene = *loaded;

  std::vector<slam::Isometry3> poses;
  std::string error;
  if (!o.camera.empty()) {
    const auto v = parse_number_list(o.camera, 6, &error);
    if (!v) {
      std::fprintf(stderr, "activemap render: --camera: %s\n", error.c_str());
      return kExitBadInput;
    }
    constexpr double kDeg = std::numbers::pi / 180.0;
    poses.push_back(slam::pose_from_xyz_rpy({(*v)[0], (*v)[1], (*v)[2]},
                                            {(*v)[3] * kDeg, (*v)[4] * kDeg, (*v)[5] * kDeg}));
  } else if (!o.look_at.empty()) {
    const auto v = parse_number_list(o.look_at, 6, &error);
    if (!v) {
      std::fprintf(stderr, "activemap render: --look-at: %s\n", error.c_str());
      return kExitBadInput;
    }
    slam::Isometry3 T;
    if (!slam::camera_look_at({(*v)[0], (*v)[1], (*v)[2]}, {(*v)[3], (*v)[4], (*v)[5]}, &T)) {
      std::fprintf(stderr, "activemap render: --look-at: eye and target are the same point\n");
      return kExitBadInput;
    }
    poses.push_back(T);
  } else {
    poses = slam::nbv::init_views(scene.desk.min_corner(), scene.desk.max_corner(), scene.desk.height,
                                  scene.arm.T_world_base.translation().head<2>());
  }

  hw::sim::SimCameraOptions copt;
  copt.sensor_noise = !o.no_noise;
  copt.detector_noise = !o.no_noise;
  copt.seed = o.seed;
  copt.detector_model = hw::sim::parse_detector_model(o.detector_model);  // empty: the scene's
  std::unique_ptr<hw::sim::SimCamera> camera;
  try {
    camera = std::make_unique<hw::sim::SimCamera>(scene, copt);
  } catch (const render::RenderError& e) {
    std::fprintf(stderr, "activemap render: the renderer failed: %s\n", e.what());
    return kExitFailure;
  }
  spdlog::info("renderer: {}", camera->renderer_name());
  const auto t1 = std::chrono::steady_clock::now();
  for (size_t i = 0; i < poses.size(); ++i) {
    const hw::sim::SimFrame f = camera->capture(poses[i], i, static_cast<double>(i));
    const std::filesystem::path dir =
        poses.size() == 1 ? o.out : o.out / ("view_" + std::string(i < 10 ? "0" : "") + std::to_string(i));
    hw::sim::write_sim_frame(dir, scene, f);
    spdlog::info("view {}/{}: {} detections -> {}", i + 1, poses.size(), f.detections.size(), shown_path(dir).string());
  }
  const auto t2 = std::chrono::steady_clock::now();
  RunInfo info;
  info.command = "render";
  info.seed = o.seed ? std::to_string(*o.seed) : "scene";
  info.wall_s = std::chrono::duration<double>(t2 - t0).count();
  info.timings_s = {{"setup", std::chrono::duration<double>(t1 - t0).count()},
                    {"render_and_write", std::chrono::duration<double>(t2 - t1).count()}};
  write_run_info(o.out, info);
  std::printf("wrote %zu view%s to %s\n", poses.size(), poses.size() == 1 ? "" : "s", shown_path(o.out).c_str());
  return kExitOk;
}

}  // namespace activemap::app
