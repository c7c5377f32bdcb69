// The command line (the only translation unit that includes CLI11).
#include <CLI/CLI.hpp>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "commands.hpp"
#include "run_info.hpp"

namespace activemap::app {

int run_cli(int argc, char** argv) {
  set_command_line(argc, argv);
  CLI::App cli{
      "activemap: a wrist RGB-D camera on a 6-DoF arm maps the objects on a desk as cuboids and\n"
      "cylinders, chooses its own next views, and uses the map for grasping and AR.\n"
      "Run `activemap <command> --help` for the options of a command."};
  cli.require_subcommand(1);
  cli.fallthrough();
  bool verbose = false, quiet = false;
  cli.add_flag("-v,--verbose", verbose, "Log debug messages");
  cli.add_flag("-q,--quiet", quiet, "Log warnings and errors only");
  cli.set_version_flag("--version", "activemap 0.1.0");

  // scene
  auto* scene = cli.add_subcommand("scene", "Scene files: validate them");
  scene->require_subcommand(1);
  SceneCheckOptions check;
  auto* scene_check = scene->add_subcommand(
      "check", "Validate scene files; every problem is printed as file:line: message (exit 2)");
  scene_check->add_option("files", check.files, "Scene YAML files")->required()->check(CLI::ExistingFile);
  scene_check->add_flag("--quiet", check.quiet, "Print nothing for valid files");

  // render
  RenderOptions render;
  auto* rend = cli.add_subcommand(
      "render",
      "Render the simulated desk from a camera: rgb.png, depth.png (16-bit, factor 5000),\n"
      "ids.png, detections.txt, gt.json");
  rend->add_option("--scene", render.scene, "Scene YAML file")->required()->check(CLI::ExistingFile);
  auto* cam = rend->add_option("--camera", render.camera,
                               "Camera pose T_world_camera \"x y z roll pitch yaw\" (m, deg; "
                               "OpenCV axes, R = Rz(yaw) Ry(pitch) Rx(roll))");
  auto* look = rend->add_option("--look-at", render.look_at,
                                "Camera at eye looking at target \"ex ey ez tx ty tz\" (m), image upright");
  auto* views = rend->add_option("--views", render.views,
                                 "Named view set: init = the four top views over the desk corners, "
                                 "written as view_00 ... view_03")
                    ->check(CLI::IsMember({"init"}));
  cam->excludes(look)->excludes(views);
  look->excludes(views);
  rend->add_option("--out", render.out, "Output folder (created)")->required();
  rend->add_flag("--no-noise", render.no_noise, "Turn the sensor and detector noise off");
  rend->add_option("--seed", render.seed, "Seed of the sensor and detector noise (default: the scene's)");

  // arm
  ArmOptions arm;
  auto* arm_cmd = cli.add_subcommand("arm", "The arm: kinematics report, or the joint solution of a camera view");
  arm_cmd->add_option("--scene", arm.scene, "Scene YAML file")->required()->check(CLI::ExistingFile);
  auto* report = arm_cmd->add_flag("--report", arm.report,
                                   "Print links, joint limits and the reachable fraction of the desk");
  auto* view = arm_cmd->add_option("--view", arm.view,
                                   "Camera at eye looking at target \"ex ey ez tx ty tz\" (m): print "
                                   "the joint solution or why there is none");
  report->excludes(view);

  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = cli.exit(e);
    return code == 0 ? kExitOk : kExitBadInput;
  }

  auto logger = spdlog::stderr_color_mt("activemap");
  spdlog::set_default_logger(logger);
  spdlog::set_pattern("[%H:%M:%S.%e] [%^%l%$] %v");
  spdlog::set_level(verbose ? spdlog::level::debug : quiet ? spdlog::level::warn : spdlog::level::info);

  if (*scene_check) return run_scene_check(check);
  if (*rend) {
    if (render.camera.empty() && render.look_at.empty() && render.views.empty()) {
      std::fprintf(stderr, "activemap render: give one of --camera, --look-at or --views\n");
      return kExitBadInput;
    }
    return run_render(render);
  }
  if (*arm_cmd) {
    if (!arm.report && arm.view.empty()) {
      std::fprintf(stderr, "activemap arm: give --report or --view\n");
      return kExitBadInput;
    }
    return run_arm(arm);
  }
  return kExitBadInput;
}

}  // namespace activemap::app
