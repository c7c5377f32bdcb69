// The command line (the only translation unit that includes CLI11, with cli_validators.hpp).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "cli_validators.hpp"
#include "commands.hpp"
#include "output_folder.hpp"
#include "run_info.hpp"
#include "view/view_command.hpp"

namespace activemap::app {

namespace {
// --config FILE, added before a command's other options: CLI11 runs the options' callbacks
// in the order they were added, so the file's fields are set first and the flags given
// beside it win. A bad file is a parse error (exit 2) with the file's message.
template <class Options>
void add_config_option(CLI::App* cmd, Options& options, Status (*read)(const std::filesystem::path&, Options*),
                       const std::string& help) {
  cmd->add_option_function<std::string>(
      "--config",
      [&options, read](const std::string& file) {
        const Status st = read(file, &options);
        if (!st.ok()) throw CLI::ValidationError("--config", st.why());
      },
      help)
      ->check(checks::File());
}
// A command's --bag topics and --groundtruth, each needing --bag.
void add_bag_options(CLI::App* cmd, CLI::Option* bag, BagOptions* o) {
  cmd->add_option("--rgb-topic", o->topics.rgb, "Bag: colour image topic")->capture_default_str()->needs(bag);
  cmd->add_option("--depth-topic", o->topics.depth, "Bag: depth image topic (registered to colour)")
      ->capture_default_str()->needs(bag);
  cmd->add_option("--info-topic", o->topics.info, "Bag: colour camera info topic")->capture_default_str()->needs(bag);
  cmd->add_option("--rolling-shutter", o->rolling_shutter_s,
                  "Bag: the colour camera's rolling-shutter readout, first to last row (s; a Kinect: 0.016)")
      ->check(checks::Real(0.0, 0.1, "s"))
      ->capture_default_str()
      ->needs(bag);
  cmd->add_option("--groundtruth", o->groundtruth,
                  "Bag: the colour camera's ground-truth trajectory (TUM format, \"t tx ty tz qx qy qz qw\"), for "
                  "--poses groundtruth and the errors")
      ->check(checks::File())
      ->needs(bag);
}
// --detector-model jitter|onnx (docs/simulator.md, "Detector model"): overrides the scene's.
void add_detector_model(CLI::App* cmd, std::string* model) {
  cmd->add_option("--detector-model", *model,
                  "Simulator: where the detections come from, jitter (the model on the true boxes), onnx "
                  "(FastestDet on the rendered image) or realistic (the jitter model with FastestDet's statistics, "
                  "assets/detector/realistic.yaml); default: the scene's detector.model")
      ->check(CLI::IsMember({"jitter", "onnx", "realistic"}));
}
// A parse error as one line, `activemap <command>: <what>` (no "Run with --help" line): an
// unknown or missing command lists the known ones. Returns 2.
int print_parse_error(CLI::App& cli, const CLI::ParseError& e, int argc, char** argv) {
  std::string command;
  for (CLI::App* a = &cli;;) {
    const auto subs = a->get_subcommands();
    if (subs.empty()) break;
    a = subs.front();
    command += " " + a->get_name();
  }
  if (command.empty()) {
    std::vector<std::string> known;
    for (const CLI::App* sub : cli.get_subcommands({})) known.push_back(sub->get_name());
    std::string given;
    for (int i = 1; i < argc && given.empty(); ++i)
      if (argv[i][0] != '-') given = argv[i];
    if (given.empty() || std::find(known.begin(), known.end(), given) == known.end()) {
      std::fprintf(stderr, "activemap: %s\n", unknown_command_message(given, known).c_str());
      return kExitBadInput;
    }
  }
  std::string what = e.what();
  for (char& c : what)
    if (c == '\n') c = ' ';
  std::fprintf(stderr, "activemap%s: %s\n", command.c_str(), what.c_str());
  return kExitBadInput;
}
}  // namespace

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
  scene_check->add_option("files", check.files, "Scene YAML files")->required()->check(checks::File());
  scene_check->add_flag("--quiet", check.quiet, "Print nothing for valid files");

  // render
  RenderOptions render;
  auto* rend = cli.add_subcommand(
      "render",
      "Render the simulated desk from a camera: rgb.png, depth.png (16-bit, factor 5000),\n"
      "ids.png, detections.txt, gt.json");
  rend->add_option("--scene", render.scene, "Scene YAML file")->required()->check(checks::File());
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
  rend->add_option("--seed", render.seed, "Seed of the sensor and detector noise (default: the scene's)")
      ->check(checks::Seed());
  add_detector_model(rend, &render.detector_model);

  // arm
  ArmOptions arm;
  auto* arm_cmd = cli.add_subcommand("arm", "The arm: kinematics report, or the joint solution of a camera view");
  arm_cmd->add_option("--scene", arm.scene, "Scene YAML file")->required()->check(checks::File());
  auto* report = arm_cmd->add_flag("--report", arm.report,
                                   "Print links, joint limits and the reachable fraction of the desk");
  auto* view = arm_cmd->add_option("--view", arm.view,
                                   "Camera at eye looking at target \"ex ey ez tx ty tz\" (m): print "
                                   "the joint solution or why there is none");
  report->excludes(view);

  // track
  TrackOptions track;
  auto* track_cmd = cli.add_subcommand(
      "track",
      "Track the camera on a TUM RGB-D folder, a ROS 1 bag, the simulator along a scripted path or a live\n"
      "OpenNI2 camera (--live, until Ctrl-C): writes\n"
      "trajectory.tum, keyframes.tum, cloud.ply, tracking.txt and, with ground truth, ate.json and\n"
      "trajectory.png");
  auto* tum = track_cmd->add_option("--tum", track.tum, "TUM RGB-D folder (rgb.txt + depth.txt or associations.txt)")
                  ->check(checks::Folder());
  auto* tlive = track_cmd->add_option("--live", track.live_device,
                                      "A live OpenNI2 camera: the first (no value), the n-th of `activemap devices` "
                                      "(from 0) or a URI; Ctrl-C ends the run and its outputs are written")
                   ->expected(0, 1);
  auto* tintrinsics = track_cmd->add_option("--intrinsics", track.intrinsics,
                                            "TUM, bag or live intrinsics: fr1, fr2, fr3 or \"fx,fy,cx,cy\" (px); default: "
                                            "intrinsics.yaml in the folder, else guessed from the folder name; a "
                                            "bag's camera info; live the device's field of view");
  auto* tbag = track_cmd->add_option("--bag", track.bag.file,
                                     "ROS 1 bag: sensor_msgs/Image colour and depth, sensor_msgs/CameraInfo "
                                     "(docs/formats.md)")
                   ->check(checks::File())
                   ->excludes(tum);
  add_bag_options(track_cmd, tbag, &track.bag);
  auto* tstride = track_cmd->add_option("--stride", track.stride, "Use every n-th frame of the TUM folder or bag")
                      ->check(checks::Int(1, 100000));
  track_cmd->add_option("--max-frames", track.max_frames, "Stop after this many frames (0 = all)")
      ->check(checks::Int(0, 10000000));
  auto* tscene = track_cmd->add_option("--scene", track.scene, "Scene YAML file (simulator)")->check(checks::File());
  auto* tpath = track_cmd->add_option("--path", track.path,
                                      "Scripted camera path: init (the four top views in turn), orbit (a circle "
                                      "looking at the desk centre) or ring (a circle around the objects, no arm)")
                    ->check(CLI::IsMember({"init", "orbit", "ring"}))
                    ->needs(tscene);
  track_cmd->add_option("--frames", track.frames, "Simulator frames (default: the path's own)")
      ->check(checks::Int(1, 100000))->needs(tscene);
  track_cmd->add_flag("--no-noise", track.no_noise, "Simulator: turn the sensor and detector noise off")->needs(tscene);
  track_cmd->add_flag("--no-prior", track.no_prior,
                      "Simulator: use the arm's FK prior for the first frame only (the world anchor)")->needs(tscene);
  track_cmd->add_flag("--no-ba", track.no_ba, "Turn the local bundle adjustment off");
  track_cmd->add_option("--poses", track.poses,
                        "Camera poses: tracked (the tracker, with the arm's FK prior on the simulator), groundtruth "
                        "(the TUM folder's groundtruth.txt, a bag's --groundtruth or the simulator's truth, "
                        "interpolated at the frame times) or arm (the simulated arm's FK alone: the odometry baseline)")
      ->check(CLI::IsMember({"tracked", "groundtruth", "truth", "arm"}))
      ->capture_default_str();
  track_cmd->add_option("--seed", track.seed, "Seed of RANSAC and of the simulator's noise")->check(checks::Seed());
  track_cmd->add_option("--out", track.out, "Output folder (created)")->required();
  tum->excludes(tscene);
  tlive->excludes(tum)->excludes(tscene)->excludes(tbag);
  tbag->excludes(tscene);
  tscene->needs(tpath);

  // map
  MapOptions map;
  auto* map_cmd = cli.add_subcommand(
      "map",
      "Build the object map (cuboids and cylinders, 9-DoF poses) from RGB-D frames with detections: the\n"
      "simulated desk (--scene, metrics against the truth), a recorded TUM folder (--tum) or ROS 1 bag\n"
      "(--bag; FastestDet or detection files) or a live OpenNI2 camera (--live), with tracked, ground-truth\n"
      "or arm (FK) poses. Writes map.json, map.glb, overlay.png, run.json and on the simulator (or with\n"
      "--truth) metrics.json and metrics.md");
  auto* map_scene = map_cmd->add_option("--scene", map.scene, "Scene YAML file (the simulated desk)")
                        ->check(checks::File());
  auto* map_tum = map_cmd->add_option("--tum", map.tum, "TUM RGB-D folder (rgb.txt, depth.txt, ...)")
                      ->check(checks::Folder())
                      ->excludes(map_scene);
  auto* map_bag = map_cmd->add_option("--bag", map.bag.file, "ROS 1 bag (sensor_msgs/Image colour, depth, CameraInfo)")
                      ->check(checks::File())
                      ->excludes(map_scene)
                      ->excludes(map_tum);
  add_bag_options(map_cmd, map_bag, &map.bag);
  auto* map_live = map_cmd->add_option("--live", map.live_device,
                                       "A live OpenNI2 camera (with --detector): the first (no value), the n-th of "
                                       "`activemap devices` or a URI; Ctrl-C ends the run and the map is written")
                       ->expected(0, 1)
                       ->excludes(map_scene)
                       ->excludes(map_tum)
                       ->excludes(map_bag);
  map_cmd->add_option("--views", map.views,
                      "Simulator view set: init = the four top views over the desk quarters; orbit = a circle "
                      "around the desk centre; ring = a circle around the objects from afar, no arm (docs/simulator.md)")
      ->check(CLI::IsMember({"init", "orbit", "ring"}))
      ->excludes(map_tum)
      ->excludes(map_bag)
      ->capture_default_str();
  map_cmd->add_option("--poses", map.poses,
                      "Camera poses: tracked (the tracker, with the arm's FK prior on the simulator, run on every "
                      "frame), groundtruth (alias truth: the simulator's truth, or the TUM folder's groundtruth.txt "
                      "interpolated at the frame times) or arm (the simulated arm's FK). Default: groundtruth on "
                      "the simulator, tracked on a TUM folder")
      ->check(CLI::IsMember({"tracked", "groundtruth", "truth", "arm"}));
  map_cmd->add_option("--map-every", map.map_every,
                      "Map every n-th frame (default: init views the four views, orbit every 10th; TUM the pose "
                      "source's keyframes: the tracker's, else every 5 cm / 10 deg of motion)")
      ->check(checks::Int(1, 100000));
  auto* map_det = map_cmd->add_option("--detector", map.detector,
                                      "TUM, bag or live: detect with FastestDet through OpenCV DNN: onnx = the shipped "
                                      "assets/detector/FastestDet.onnx, or a path to a model")
                      ->excludes(map_scene);
  map_cmd->add_option("--detections", map.detections, "TUM or bag: folder of detection files <rgb timestamp>.txt")
      ->check(checks::Folder())
      ->excludes(map_scene)
      ->excludes(map_det);
  map_cmd->add_option("--intrinsics", map.intrinsics,
                      "TUM, bag or live: fr1|fr2|fr3|fx,fy,cx,cy (default: intrinsics.yaml or the folder name; a bag's "
                      "camera info; live the device's field of view)")
      ->excludes(map_scene);
  map_cmd->add_option("--stride", map.stride, "TUM or bag: use every n-th frame")
      ->check(checks::Int(1, 100000))->excludes(map_scene);
  map_cmd->add_option("--truth", map.truth,
                      "Recorded input: true objects (YAML, docs/formats.md) in the ground-truth trajectory's frame;\n"
                      "scores the map (metrics.json), tracked maps aligned to the ground truth first")
      ->check(checks::File())
      ->excludes(map_scene);
  map_cmd->add_option("--max-frames", map.max_frames, "TUM, bag or live: at most this many frames (0 = all)")
      ->check(checks::Int(0, 10000000))
      ->excludes(map_scene);
  map_cmd->add_flag("--no-noise", map.no_noise, "Simulator: turn the sensor and detector noise off");
  map_cmd->add_option("--seed", map.seed, "Seed of the noise, the tracker and the mapper (default: the scene's)")
      ->check(checks::Seed());
  map_cmd->add_option("--out", map.out, "Output folder (created)")->required();
  add_detector_model(map_cmd, &map.detector_model);

  // devices
  auto* devices_cmd = cli.add_subcommand(
      "devices", "List the connected OpenNI2 RGB-D cameras (what track and map --live open), or \"no device\"");

  // fit-clouds
  FitCloudsOptions fitc;
  auto* fitc_cmd = cli.add_subcommand(
      "fit-clouds",
      "Fit every labelled object of labelled PCD clouds (e.g. ../shared/data/pointclouds/mOSD/*.pcd) as a\n"
      "cuboid or cylinder from its points and the RANSAC table plane (shape chosen geometrically), and score\n"
      "it by 3D IoU with the tight upright box of its points: writes fit.json, fit.md, run.json");
  fitc_cmd->add_option("--pcd", fitc.pcd, "PCD files with fields label x y z [rgba] (ascii, binary or binary_compressed)")
      ->required()->expected(1, -1)->check(checks::File());
  fitc_cmd->add_flag("--raw-labels", fitc.raw_labels,
                     "Every label > 0 is one object and the plane comes from every point (default: the mOSD "
                     "scheme: 0 invalid, 1-9 table, 10k..10k+9 parts of object k)");
  fitc_cmd->add_option("--seed", fitc.seed, "Seed of the isolation forest (default 1)")->check(checks::Seed());
  fitc_cmd->add_option("--out", fitc.out, "Output folder (created)")->required();

  // explore
  ExploreOptions expl;
  auto* expl_cmd = cli.add_subcommand(
      "explore",
      "Explore a simulated desk in a closed loop: the arm moves to each view along a collision-checked joint\n"
      "path (its collision scene: the desk and the map so far), frames on the way are tracked and mapped, the\n"
      "strategy picks the next view. Writes map.json, map.glb, overlay.png, metrics.json, metrics.md,\n"
      "trajectory.tum, views.json, report.md, run.json (its \"config\" repeats the run: --config RUN/run.json)");
  add_config_option(expl_cmd, expl, read_explore_config,
                    "YAML file (or a run.json) with explore's config: scene, noise, noise_seed and exploration: "
                    "{strategy, seed, steps, ...} (docs/pipeline.md); flags given beside it win");
  expl_cmd->add_option("--scene", expl.scene, "Scene YAML file (required unless --config names one)")->check(checks::File());
  expl_cmd->add_option("--strategy", expl.exploration.strategy,
                       "object (next-best view by observation completeness), random, coverage (lawn-mower "
                       "sweep) or init (the four init views only)")
      ->capture_default_str();
  auto* expl_seed = expl_cmd->add_option("--seed", expl.exploration.seed,
                                         "Seed of the strategy, tracker, mapper, encoders and sensor noise")
                        ->check(checks::Seed());
  expl_cmd->add_option("--steps", expl.exploration.steps, "NBV step budget after the four init views")
      ->check(checks::Int(0, 1000))
      ->capture_default_str();
  auto* expl_spacing =
      expl_cmd->add_option("--frame-spacing", expl.exploration.frame_spacing_m,
                           "A frame every this much camera travel, m (or 2 rad per m of it of camera turn)")
          ->check(checks::RealAbove(0.0, 10.0, "m"))
          ->capture_default_str();
  expl_cmd->add_flag("--occlusion-penalty", expl.exploration.occlusion_penalty,
                     "object: the (1 - R_IoU)-weighted utility");
  expl_cmd->add_option("--travel-scale", expl.exploration.travel_scale_m,
                       "object: rank views by f exp(-travel / SCALE), travel the camera's straight-line move, m "
                       "(beyond the paper; 0: by f alone)")
      ->check(checks::Real(0.0, 100.0, "m"))
      ->capture_default_str();
  expl.exploration.follow_leads = true;  // the object strategy's default since issue 17 (docs/explore.md)
  expl_cmd->add_flag("--leads,!--no-leads", expl.exploration.follow_leads,
                     "object: follow leads (the default; --no-leads: the paper's strategy), detections cut by the "
                     "image border that started no object: views around them, ranked first, and the stop rule "
                     "waits for them (beyond SPEC 4 and the paper)");
  expl.exploration.class_uncertainty = true;
  expl_cmd->add_flag("--class-uncertainty,!--no-class-uncertainty", expl.exploration.class_uncertainty,
                     "object: an object whose detections disagree on its class, or are few, stays uncertain: its "
                     "views gain the class entropy and the stop rule waits for it (the default; beyond the paper)");
  expl.exploration.survey_weight = kDefaultSurveyWeight;
  expl_cmd->add_option("--survey", expl.exploration.survey_weight,
                       "object: survey the desk for objects not found yet, weight W of a view's expected desk cells "
                       "ruled out against f (0, the default, or --no-survey: the paper's strategy; beyond the paper; try 0.5)")
      ->check(checks::Real(0.0, 1000.0))
      ->capture_default_str();
  expl_cmd->add_flag("--no-survey", [&expl](int64_t) { expl.exploration.survey_weight = 0.0; },
                     "object: no desk survey (--survey 0)");
  expl_cmd->add_option("--collision-margin", expl.exploration.collision_margin_m,
                       "The map's objects grow by this in the arm's collision scene, m")
      ->check(checks::Real(0.0, 0.5, "m"))
      ->capture_default_str();
  expl_cmd->add_flag("--no-noise", [&expl](int64_t) { expl.noise = false; }, "Turn the sensor and detector noise off");
  expl_cmd->add_option("--out", expl.out, "Output folder (created)")->required();
  add_detector_model(expl_cmd, &expl.detector_model);

  // bench
  BenchOptions bench;
  auto* bench_cmd = cli.add_subcommand(
      "bench",
      "Explore per scene x strategy x seed, each run through the pipeline in a forked worker, --jobs at once:\n"
      "table.csv, table.md (per scene and mean per strategy), the per-object IoU bar plot of scene 4, run.json");
  add_config_option(bench_cmd, bench, read_bench_config,
                    "YAML file (or a bench run.json) with bench's config: scenes, strategies, seeds, jobs, noise "
                    "and exploration: {steps, follow_leads, ...} (each run sets its strategy and seed); flags "
                    "beside it win");
  bench_cmd->add_option("--scenes", bench.scenes, "Folder of scene YAML files (or one file; required unless --config "
                                                  "names them)")
      ->check(checks::FileOrFolder());
  bench_cmd->add_option("--strategies", bench.strategies, "Comma-separated strategies")->capture_default_str();
  bench_cmd->add_option("--seeds", bench.seeds, "Seeds 1..N per scene and strategy")
      ->check(checks::Int(1, 10000))
      ->capture_default_str();
  bench_cmd->add_option("--jobs", bench.jobs, "Workers at once")->check(checks::Int(1, 256))->capture_default_str();
  bench_cmd->add_option("--steps", bench.exploration.steps, "NBV step budget")
      ->check(checks::Int(0, 1000))
      ->capture_default_str();
  bench.exploration.follow_leads = true;
  bench_cmd->add_flag("--leads,!--no-leads", bench.exploration.follow_leads,
                      "object runs follow leads (the default; --no-leads: the paper's strategy; explore --leads)");
  bench.exploration.class_uncertainty = true;
  bench_cmd->add_flag("--class-uncertainty,!--no-class-uncertainty", bench.exploration.class_uncertainty,
                      "object runs weigh class uncertainty (the default; explore --class-uncertainty)");
  bench.exploration.survey_weight = kDefaultSurveyWeight;
  bench_cmd->add_option("--survey", bench.exploration.survey_weight,
                        "object runs survey the desk with this weight (explore --survey; 0: off)")
      ->check(checks::Real(0.0, 1000.0))
      ->capture_default_str();
  bench_cmd->add_flag("--no-survey", [&bench](int64_t) { bench.exploration.survey_weight = 0.0; },
                      "object runs do not survey the desk (--survey 0)");
  bench_cmd->add_flag("--no-noise", [&bench](int64_t) { bench.noise = false; }, "Turn the sensor and detector noise off");
  bench_cmd->add_option("--out", bench.out, "Output folder (created)")->required();
  add_detector_model(bench_cmd, &bench.detector_model);
  auto* bench_shard = bench_cmd->add_option("--shard", bench.shard,
                        "K/N: only the runs i (of the full run list) with i mod N = K-1, and the manifest "
                        "shard-K-of-N.json instead of the tables (bench-merge makes them)");

  // detector-stats
  DetectorStatsOptions dstats;
  auto* dstats_cmd = cli.add_subcommand(
      "detector-stats",
      "FastestDet on the renders against the true boxes: stats.json, stats.md and the fitted jitter model\n"
      "(detector.yaml, a scene's detector: block)");
  dstats_cmd->add_option("--scenes", dstats.scenes, "Scene YAML file or folder of them (repeatable)")
      ->check(checks::FileOrFolder());
  dstats_cmd->add_option("--views", dstats.views, "init: the four init views; random: those and N random views")
      ->check(CLI::IsMember({"init", "random"}))
      ->capture_default_str();
  dstats_cmd->add_option("--views-per-scene", dstats.views_per_scene, "N random views per scene")
      ->check(checks::Int(0, 10000))
      ->capture_default_str();
  dstats_cmd->add_option("--seed", dstats.seed, "Seed of the random views and the sensor noise")
      ->check(checks::Seed())
      ->capture_default_str();
  dstats_cmd->add_option("--classes", dstats.classes,
                         "Class map for every scene, \"detector name:scene class,...\" (e.g. \"cup:cup,book:box\"); "
                         "default: each scene's detector.classes");
  dstats_cmd->add_option("--out", dstats.out, "Output folder (created)");

  // bench-merge
  BenchMergeOptions bmerge;
  auto* bmerge_cmd = cli.add_subcommand(
      "bench-merge",
      "The tables of a bench run in shards (bench --shard K/N): table.csv, table.md, the IoU bars and run.json\n"
      "from the shards' manifests and run folders, as one bench would write them");
  bmerge_cmd->add_option("--out", bmerge.out, "Output folder (created)")->required();
  bmerge_cmd->add_option("shards", bmerge.shards, "The shards' --out folders (or their shard-K-of-N.json files)")
      ->required()
      ->check(checks::FileOrFolder());

  // grasp
  GraspOptions grasp;
  auto* grasp_cmd = cli.add_subcommand(
      "grasp",
      "Pick every object of an object map on the simulated desk: grasps planned from the map (top pinch /\n"
      "side grasp, reachable and collision-free), run in a Bullet world of the scene's true objects with the\n"
      "gripper's fingers under a force limit (lift 10 cm, hold 2 s); the map updates after each pick. Writes\n"
      "grasp.json (success_rate, trials, per object successes / failures with reasons), grasp.md, run.json");
  grasp_cmd->add_option("--scene", grasp.scene, "Scene YAML file (the truth the picks run against)")
      ->required()
      ->check(checks::File());
  grasp_cmd->add_option("--map", grasp.map, "Object map (RUN/map.json of explore or map)")->check(checks::File());
  grasp_cmd->add_option("--explore", grasp.explore, "Explore first for the map: object or init");
  grasp_cmd->add_option("--trials", grasp.trials, "Pick rounds (each with its own joint noise)")
      ->check(checks::Int(1, 1000))
      ->capture_default_str();
  grasp_cmd->add_option("--seed", grasp.seed, "Seed of the joint noise (and the exploration)")
      ->check(checks::Seed())
      ->capture_default_str();
  grasp_cmd->add_option("--force", grasp.force_n, "Finger force limit, N")
      ->check(checks::RealAbove(0.0, 1000.0, "N"))
      ->capture_default_str();
  grasp_cmd->add_option("--out", grasp.out, "Output folder (created)")->required();

  // session
  SessionOptions session;
  auto* session_cmd = cli.add_subcommand(
      "session",
      "The whole mission on the simulated desk: explore with the object strategy (explore's files in\n"
      "OUT/explore), run a pick-and-place task on the map while the map follows the moved objects, with\n"
      "virtual glTF models in an AR physics world that holds the map, the arm's links and the held object;\n"
      "the wrist camera re-observes each placed object. Writes wrist.mp4 and observer.mp4 (AR, arm drawn),\n"
      "wrist_sheet.png, observer_sheet.png, map_before.json/.glb, map_after.json/.glb, session.json,\n"
      "report.md and run.json. Exit 0 when the task succeeds");
  session_cmd->add_option("--scene", session.scene, "Scene YAML file")->check(checks::File())->capture_default_str();
  session_cmd->add_option("--task", session.task, "pick | blocks-into-cup | sort-cups | sort-bottles")
      ->capture_default_str();
  session_cmd->add_option("--model", session.models, "glTF/glb model (repeatable: one virtual model each)")
      ->required()
      ->check(checks::File());
  session_cmd->add_option("--drop", session.drop,
                          "\"x y z\" (m): where a model is dropped (repeatable; the first models; the rest are put on\n"
                          "the first task object, beside it, then on free desk spots)");
  session_cmd->add_option("--size", session.size_m, "Each model's longest horizontal extent, m")
      ->check(checks::RealAbove(0.0, 2.0, "m"))
      ->capture_default_str();
  session_cmd->add_option("--density", session.density, "Virtual models' density, kg/m^3")
      ->check(checks::RealAbove(0.0, 100000.0, "kg/m^3"))
      ->capture_default_str();
  session_cmd->add_option("--steps", session.steps, "NBV step budget of the exploration")
      ->check(checks::Int(0, 1000))
      ->capture_default_str();
  session_cmd->add_option("--seed", session.seed, "Seed of the exploration, the sensor noise and the joint noise")
      ->check(checks::Seed());
  session_cmd->add_option("--fps", session.fps, "Video frames per simulated second")
      ->check(checks::RealAbove(0.0, 240.0))
      ->capture_default_str();
  session_cmd->add_flag("--window", session.window, "Show the observer view in a GLFW window (needs a display)");
  session_cmd->add_option("--out", session.out, "Output folder (created)")->required();
  add_detector_model(session_cmd, &session.detector_model);

  // place
  PlaceOptions place;
  auto* place_cmd = cli.add_subcommand(
      "place",
      "Run a placement task on the simulated desk from an object map: blocks-into-cup, sort-cups or\n"
      "sort-bottles; goals from the map's classes and sizes, grasps and places checked with IK and collision,\n"
      "run in a Bullet world of the true objects (hollow cups), the goals checked there. Writes place.json\n"
      "(task, success, per goal), place.md, run.json and place.mp4 (or place.avi). Exit 0 on success");
  place_cmd->add_option("--scene", place.scene, "Scene YAML file (the truth the task runs against)")
      ->required()
      ->check(checks::File());
  place_cmd->add_option("--task", place.task, "blocks-into-cup | sort-cups | sort-bottles")->required();
  place_cmd->add_option("--map", place.map, "Object map (RUN/map.json of explore or map)")->check(checks::File());
  place_cmd->add_option("--explore", place.explore, "Explore first for the map: object or init");
  place_cmd->add_option("--seed", place.seed, "Seed of the joint noise (and the exploration)")
      ->check(checks::Seed())
      ->capture_default_str();
  place_cmd->add_option("--force", place.force_n, "Finger force limit, N")
      ->check(checks::RealAbove(0.0, 1000.0, "N"))
      ->capture_default_str();
  place_cmd->add_option("--fps", place.fps, "Video frames per simulated second")
      ->check(checks::RealAbove(0.0, 240.0))
      ->capture_default_str();
  place_cmd->add_option("--out", place.out, "Output folder (created)")->required();

  // ar
  ArCommandOptions arc;
  auto* ar_cmd = cli.add_subcommand(
      "ar",
      "AR on the mapped desk: glTF models dropped (--drop), placed on the desk (--place) or fixed in space\n"
      "(--fixed), hidden by and colliding with the map's objects (Bullet), seen by the simulated camera on a\n"
      "new arc (or the run's trajectory). Writes the video (H.264 .mp4, else MJPG .avi), <stem>_sheet.png\n"
      "(8 frames) and run.json; --window also shows it in a GLFW window (needs DISPLAY, e.g. xvfb-run)");
  ar_cmd->add_option("--run", arc.run, "Run folder of explore/map: map.json, run.json (its --scene)")
      ->check(checks::Folder());
  ar_cmd->add_option("--scene", arc.scene, "Scene YAML file (default: the run's)")->check(checks::File());
  ar_cmd->add_option("--map", arc.map, "Object map JSON (default: RUN/map.json)")->check(checks::File());
  ar_cmd->add_option("--model", arc.model, "glTF model (.glb or .gltf)")->required()->check(checks::File());
  ar_cmd->add_option("--drop", arc.drop, "\"x y z\" (m): release a model there (repeatable)");
  ar_cmd->add_option("--place", arc.place, "\"x y\" (m): a model resting on the desk (repeatable)");
  ar_cmd->add_option("--fixed", arc.fixed, "\"x y z\" (m): a model fixed in space (repeatable)");
  ar_cmd->add_option("--size", arc.size_m, "Longest horizontal extent of the model, m")
      ->check(checks::RealAbove(0.0, 2.0, "m"))
      ->capture_default_str();
  ar_cmd->add_option("--yaw", arc.yaw_deg, "Yaw of the models about world z, deg")
      ->check(checks::Real(-360.0, 360.0, "deg"))
      ->capture_default_str();
  ar_cmd->add_option("--density", arc.density, "Density of the models, kg/m^3")
      ->check(checks::RealAbove(0.0, 100000.0, "kg/m^3"))
      ->capture_default_str();
  ar_cmd->add_option("--frames", arc.frames, "Frames to render")->check(checks::Int(1, 10000))->capture_default_str();
  ar_cmd->add_option("--fps", arc.fps, "Frames per second (the physics step per frame is 1/fps)")
      ->check(checks::RealAbove(0.0, 240.0))
      ->capture_default_str();
  ar_cmd->add_option("--path", arc.path, "Camera: orbit (a new arc around the models) or run (RUN/trajectory.tum)")
      ->capture_default_str();
  ar_cmd->add_option("--occlusion", arc.occlusion, "What hides the models: map (the map's solids; default for the "
                                                   "simulated desk), depth (the sensor or recorded depth; default "
                                                   "with --tum) or none");
  ar_cmd->add_flag("--wireframe", arc.wireframe, "Draw the map's solids as lines");
  ar_cmd->add_flag("--window", arc.window, "Show the frames in a GLFW window as well");
  ar_cmd->add_flag("--no-noise", arc.no_noise, "Turn the camera's sensor noise off");
  ar_cmd->add_option("--seed", arc.seed, "Seed of the sensor noise")->check(checks::Seed());
  ar_cmd->add_option("--out", arc.out, "Video file (ar.mp4), or an existing folder for FOLDER/ar.mp4")->required();
  // ar over recorded frames (app/ar_recorded.hpp)
  auto* ar_tum = ar_cmd->add_option("--tum", arc.tum, "Recorded TUM RGB-D folder: AR over its frames, one output "
                                                      "frame per input frame (mapped from them unless --map)")
                     ->check(checks::Folder());
  auto* ar_bag = ar_cmd->add_option("--bag", arc.bag.file, "A ROS 1 bag instead (docs/formats.md)")
                     ->check(checks::File())
                     ->excludes(ar_tum);
  add_bag_options(ar_cmd, ar_bag, &arc.bag);
  auto* ar_live = ar_cmd->add_option("--live", arc.live_device,
                                     "A live OpenNI2 camera instead (until Ctrl-C; tracked poses): the first (no "
                                     "value), the n-th of `activemap devices` or a URI")
                      ->expected(0, 1)
                      ->excludes(ar_tum)
                      ->excludes(ar_bag);
  ar_cmd->add_option("--intrinsics", arc.intrinsics, "Recorded frames: fr1|fr2|fr3|fx,fy,cx,cy");
  ar_cmd->add_option("--stride", arc.stride, "Recorded frames: use every n-th frame")->check(checks::Int(1, 100000));
  ar_cmd->add_option("--max-frames", arc.max_frames, "Recorded frames: at most this many (0 = all)")
      ->check(checks::Int(0, 10000000));
  ar_cmd->add_option("--detector", arc.detector, "Recorded frames: FastestDet for the map: onnx (default) or a model path")
      ;
  ar_cmd->add_option("--detections", arc.detections, "TUM or bag: folder of detection files instead of the detector")
      ->check(checks::Folder());
  ar_cmd->add_option("--poses", arc.poses, "Recorded frames: tracked (default) or groundtruth (a TUM folder's groundtruth.txt, a bag's --groundtruth)");
  ar_cmd->add_option("--place-on-table", arc.place_on_table,
                     "\"u v\": a model resting on the table at pixel (u, v) of the first frame (repeatable)")
      ;
  ar_cmd->add_option("--drop-on-table", arc.drop_on_table,
                     "\"u v H\": a model released H m above the table at pixel (u, v) of the first frame")
      ;

  // view: the interactive AR viewer (app/view/, docs/ar.md)
  ViewCommandOptions vw;
  auto* view_cmd = cli.add_subcommand(
      "view", "Interactive AR viewer: a resizable window over the simulated desk (--scene/--run), a TUM folder, a\n"
              "bag or a live camera until closed; click drops a --model on the surface, right-click pushes, keys\n"
              "pause/step/reset/cycle (docs/ar.md); --events FILE scripts clicks and keys. Needs DISPLAY (xvfb-run)");
  view_cmd->add_option("--scene", vw.scene, "Simulated desk: scene YAML (default: the --run's)")->check(checks::File());
  view_cmd->add_option("--run", vw.run, "Run folder of map/explore: its map.json and scene")->check(checks::Folder());
  view_cmd->add_option("--map", vw.map, "Object map JSON (default: built from the frames)")->check(checks::File());
  view_cmd->add_option("--path", vw.path, "Simulator: camera path (orbit, init, ...)")->capture_default_str();
  view_cmd->add_option("--frames", vw.frames, "Simulator: frames of the path (0: its default)")->check(checks::Int(0, 100000));
  view_cmd->add_flag("--no-noise", vw.no_noise, "Simulator: no sensor noise");
  auto* vw_tum = view_cmd->add_option("--tum", vw.tum, "Recorded TUM RGB-D folder instead");
  auto* vw_bag = view_cmd->add_option("--bag", vw.bag.file, "A ROS 1 bag instead")->excludes(vw_tum);
  add_bag_options(view_cmd, vw_bag, &vw.bag);
  view_cmd->add_option("--live", vw.live_device, "A live OpenNI2 camera instead (first, index or URI)")
      ->expected(0, 1)->excludes(vw_tum)->excludes(vw_bag);
  view_cmd->add_option("--intrinsics", vw.intrinsics, "Recorded frames: fr1|fr2|fr3|fx,fy,cx,cy");
  view_cmd->add_option("--stride", vw.stride, "Recorded frames: every n-th")->check(checks::Int(1, 100000));
  view_cmd->add_option("--max-frames", vw.max_frames, "Recorded frames: at most this many (0 = all)")
      ->check(checks::Int(0, 10000000));
  view_cmd->add_option("--detector", vw.detector, "Recorded frames: FastestDet for the map (onnx or a model)");
  view_cmd->add_option("--detections", vw.detections, "Recorded frames: detection files instead");
  view_cmd->add_option("--poses", vw.poses, "truth (simulator default), tracked (recorded default), arm, groundtruth");
  view_cmd->add_option("--seed", vw.seed, "Seed of the noise, tracker and mapper")->check(checks::Seed());
  view_cmd->add_option("--model", vw.models, "glTF model to drop (repeatable; m cycles)")->required()->check(checks::File());
  view_cmd->add_option("--size", vw.size_m, "Longest horizontal extent of a model, m")
      ->check(checks::RealAbove(0.0, 2.0, "m"))
      ->capture_default_str();
  view_cmd->add_option("--density", vw.density, "Density of the models, kg/m^3")
      ->check(checks::RealAbove(0.0, 100000.0, "kg/m^3"))
      ->capture_default_str();
  view_cmd->add_option("--drop-height", vw.drop_height_m, "Release height above the clicked surface, m")
      ->check(checks::Real(0.0, 2.0, "m"))
      ->capture_default_str();
  view_cmd->add_option("--push", vw.push_mps, "Right click: velocity change of the nearest model, m/s")
      ->check(checks::Real(0.0, 20.0, "m/s"))
      ->capture_default_str();
  view_cmd->add_option("--occlusion", vw.occlusion, "map (simulator default), depth (recorded default) or none");
  view_cmd->add_flag("--wireframe", vw.wireframe, "Start with the map's wireframe on");
  view_cmd->add_flag("--no-labels", vw.no_labels, "Start with the object labels off");
  view_cmd->add_flag("--no-hud", vw.no_hud, "Start with the information panel off");
  view_cmd->add_flag("--paused", vw.start_paused, "Start paused");
  view_cmd->add_option("--fps", vw.fps, "Frame rate (0: the source's timestamps)")
      ->check(checks::Real(0.0, 240.0))
      ->capture_default_str();
  view_cmd->add_flag("--unpaced", vw.unpaced, "As fast as it goes (frame rate measurements)");
  view_cmd->add_option("--window-size", vw.window_size, "WxH (default: the camera's size)");
  view_cmd->add_option("--events", vw.events, "Script of clicks and keys (docs/ar.md)")->check(checks::File());
  view_cmd->add_option("--max-draws", vw.max_draws, "Close after this many drawn frames (0: never)")
      ->check(checks::Int(0, 100000000));
  view_cmd->add_option("--cache-frames", vw.cache_frames, "Frames kept in memory for looping")
      ->check(checks::Int(0, 100000))
      ->capture_default_str();
  view_cmd->add_flag("--prepare", vw.prepare,
                     "Run the first pass (render/read, pose, map) before the window opens; the window then "
                     "loops the frames from memory at the source's rate");
  view_cmd->add_option("--out", vw.out, "Folder for screenshots, view.json, view_frames.csv")->capture_default_str();

  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return cli.exit(e) == 0 ? kExitOk : kExitBadInput;  // --help, --version
    return print_parse_error(cli, e, argc, argv);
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
    return run_with_output("render", &render.out, OutputKind::folder, [&] { return run_render(render); });
  }
  if (*arm_cmd) {
    if (!arm.report && arm.view.empty()) {
      std::fprintf(stderr, "activemap arm: give --report or --view\n");
      return kExitBadInput;
    }
    return run_arm(arm);
  }
  if (*track_cmd) {
    track.live = tlive->count() > 0;
    if (track.tum.empty() && track.bag.file.empty() && track.scene.empty() && !track.live) {
      std::fprintf(stderr,
                   "activemap track: give --tum DIR, --bag FILE, --scene FILE --path init|orbit or --live [DEVICE]\n");
      return kExitBadInput;
    }
    if (tstride->count() > 0 && track.tum.empty() && track.bag.file.empty()) {
      std::fprintf(stderr, "activemap track: --stride is for recorded frames (--tum, --bag)\n");
      return kExitBadInput;
    }
    if (tintrinsics->count() > 0 && track.tum.empty() && track.bag.file.empty() && !track.live) {
      std::fprintf(stderr, "activemap track: --intrinsics needs --tum, --bag or --live\n");
      return kExitBadInput;
    }
    return run_with_output("track", &track.out, OutputKind::folder, [&] { return run_track(track); });
  }
  if (*map_cmd) {
    map.live = map_live->count() > 0;
    if (map.tum.empty() && map.bag.file.empty() && !map.live &&
        (!map.detector.empty() || !map.intrinsics.empty() || map.max_frames != 0)) {
      std::fprintf(stderr, "activemap map: --detector, --intrinsics and --max-frames need --tum, --bag or --live\n");
      return kExitBadInput;
    }
    return run_with_output("map", &map.out, OutputKind::folder, [&] { return run_map(map); });
  }
  if (*devices_cmd) return run_devices();
  if (*fitc_cmd)
    return run_with_output("fit-clouds", &fitc.out, OutputKind::folder, [&] { return run_fit_clouds(fitc); });
  if (*expl_cmd) {
    if (expl_seed->count() > 0) expl.noise_seed = expl.exploration.seed;  // --seed seeds the sensor noise too
    if (expl_spacing->count() > 0) expl.exploration.frame_turn_rad = 2.0 * expl.exploration.frame_spacing_m;
    return run_with_output("explore", &expl.out, OutputKind::folder, [&] { return run_explore(expl); });
  }
  if (*bench_cmd) {
    if (bench.scenes.empty()) {
      std::fprintf(stderr, "activemap bench: give --scenes DIR (or a --config naming them)\n");
      return kExitBadInput;
    }
    if (bench_shard->count() > 0 && bench.shard.empty()) {
      std::fprintf(stderr, "activemap bench: --shard '': give K/N, shard K of N (e.g. --shard 1/4)\n");
      return kExitBadInput;
    }
    return run_with_output("bench", &bench.out, OutputKind::folder, [&] { return run_bench(bench); });
  }
  if (*bmerge_cmd)
    return run_with_output("bench-merge", &bmerge.out, OutputKind::folder, [&] { return run_bench_merge(bmerge); });
  if (*dstats_cmd)
    return run_with_output("detector-stats", &dstats.out, OutputKind::folder, [&] { return run_detector_stats(dstats); });
  if (*grasp_cmd) return run_with_output("grasp", &grasp.out, OutputKind::folder, [&] { return run_grasp(grasp); });
  if (*place_cmd) return run_with_output("place", &place.out, OutputKind::folder, [&] { return run_place(place); });
  if (*session_cmd)
    return run_with_output("session", &session.out, OutputKind::folder, [&] { return run_session(session); });
  if (*view_cmd) {
    vw.live = view_cmd->count("--live") > 0;
    return run_view(vw);  // interactive: screenshots are written (each atomically) while it runs
  }
  if (*ar_cmd) {
    arc.live = ar_live->count() > 0;
    return run_with_output("ar", &arc.out, OutputKind::file, [&] { return run_ar(arc); });
  }
  return kExitBadInput;
}

}  // namespace activemap::app
