#pragma once
// The subcommands of `activemap`. CLI11 parsing lives in cli.cpp alone (one translation
// unit); each command is a plain function over an options struct, in its own file.
// Return value: the process exit status (0 ok, 1 runtime failure, 2 bad input).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>
#include <cstdint>
#include <nlohmann/json.hpp>

#include "activemap/hw/replay/rosbag_frame_source.hpp"
#include "activemap/pipeline/exploration_session.hpp"
#include "activemap/pipeline/timing.hpp"
#include "activemap/slam/status.hpp"

namespace activemap::app {

using pipeline::Clock;
using pipeline::seconds_since;

// Exit statuses shared by all commands.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitBadInput = 2;
// explore/bench/session: the object strategy's desk-survey weight (--survey; docs/explore.md):
// off, since it lowered the seed-1 calibration runs (docs/explore.md, "Desk survey").
inline constexpr double kDefaultSurveyWeight = 0.0;
// The exit status of an error (docs/pipeline.md, "Errors"): bad input 2, else 1.
inline int exit_code(const Status& s) {
  return s.ok() ? kExitOk : s.kind() == ErrorKind::kBadInput ? kExitBadInput : kExitFailure;
}

// activemap scene check FILE...
struct SceneCheckOptions {
  std::vector<std::filesystem::path> files;
  bool quiet = false;
};
int run_scene_check(const SceneCheckOptions& o);

// activemap render --scene FILE (--camera "x y z r p y" | --look-at "..." | --views init) --out DIR
struct RenderOptions {
  std::filesystem::path scene;
  std::string camera;   // "x y z roll pitch yaw" (m, rad): T_world_camera, OpenCV axes
  std::string look_at;  // "ex ey ez tx ty tz" (m)
  std::string views;    // "init": the four top views of SPEC section 5
  std::filesystem::path out;
  bool no_noise = false;
  std::optional<uint64_t> seed;  // overrides the scene's sensor and detector seeds
  std::string detector_model;    // --detector-model jitter|onnx|realistic; empty = the scene's detector.model
};
int run_render(const RenderOptions& o);

// activemap arm --scene FILE (--report | --view "ex ey ez tx ty tz")
struct ArmOptions {
  std::filesystem::path scene;
  bool report = false;
  std::string view;  // "ex ey ez tx ty tz" (m)
};
int run_arm(const ArmOptions& o);

// A recorded ROS 1 bag (app/bag_input.hpp): --bag FILE, --rgb-topic, --depth-topic,
// --info-topic, --rolling-shutter, and --groundtruth FILE (a TUM trajectory: a bag holds no
// ground truth).
struct BagOptions {
  std::filesystem::path file;
  hw::replay::RosbagTopics topics;
  double rolling_shutter_s = 0.0;  // the colour camera's readout; 0 = global shutter
  std::filesystem::path groundtruth;
};

// activemap track (--tum DIR | --bag FILE | --scene FILE --path init|orbit | --live [DEVICE]) --out DIR
struct TrackOptions {
  std::filesystem::path tum;        // TUM RGB-D folder
  BagOptions bag;                   // or a ROS 1 bag
  bool live = false;                // or an OpenNI2 camera (app/live_input.hpp) ...
  std::string live_device;          // ... "" the first, an index or a URI
  std::string intrinsics;           // fr1|fr2|fr3|"fx,fy,cx,cy"; empty: intrinsics.yaml or the folder name
  int stride = 1;                   // every stride-th frame
  int max_frames = 0;               // 0 = all
  std::filesystem::path scene;      // simulator
  std::string path;                 // init | orbit
  int frames = 0;                   // simulator frames (0: the path's default)
  bool no_noise = false;
  bool no_prior = false;            // the arm prior anchors the first frame only
  bool no_ba = false;
  std::string poses = "tracked";    // tracked | groundtruth (TUM groundtruth.txt, the simulator's truth) | arm (FK)
  std::filesystem::path out;
  std::optional<uint64_t> seed;
};
int run_track(const TrackOptions& o);

// activemap map --scene FILE --views init --out DIR
struct MapOptions {
  std::filesystem::path scene;   // the simulated desk ...
  std::string views = "init";    // ... its view set: init | orbit
  // Camera poses: tracked | groundtruth (alias truth) | arm; empty: groundtruth on the
  // simulator, tracked on a TUM folder.
  std::string poses;
  int map_every = 0;             // every n-th frame; 0: init views 20 (the four views), orbit 10, TUM the keyframes
  std::filesystem::path tum;     // or a recorded TUM RGB-D folder ...
  bool live = false;             // or an OpenNI2 camera (--live [DEVICE]; with --detector) ...
  std::string live_device;       // ... "" the first, an index or a URI
  BagOptions bag;                // ... or a ROS 1 bag ...
  std::string detector;          // ... with FastestDet ("onnx" = the shipped model, or a .onnx path)
  std::filesystem::path detections;  // ... or detection files (<rgb timestamp>.txt)
  std::string intrinsics;        // TUM: fr1|fr2|fr3|fx,fy,cx,cy (default: intrinsics.yaml or the folder name)
  int stride = 1;                // TUM: every n-th frame
  int max_frames = 0;            // TUM: 0 = all
  std::filesystem::path truth;   // recorded input: true objects (YAML) to score the map against
  bool no_noise = false;
  std::optional<uint64_t> seed;  // sensor, detector, tracker and mapper seeds
  std::string detector_model;    // simulator: --detector-model jitter|onnx|realistic (empty = the scene's)
  std::filesystem::path out;
};
int run_map(const MapOptions& o);

// activemap devices: the connected OpenNI2 cameras, or "no device" (app/devices_command.cpp)
int run_devices();

// activemap fit-clouds --pcd FILE... --out DIR: labelled PCD clouds (mOSD) -> fit.json, fit.md
struct FitCloudsOptions {
  std::vector<std::filesystem::path> pcd;
  bool raw_labels = false;       // every label > 0 is an object (default: the mOSD scheme)
  std::optional<uint64_t> seed;  // isolation forest (default 1)
  std::filesystem::path out;
};
int run_fit_clouds(const FitCloudsOptions& o);

// activemap explore --scene FILE --strategy object|random|coverage|init --out DIR: the
// closed exploration loop (pipeline/exploration_session.hpp) on the simulated rig
// (pipeline/sim/simulated_rig.hpp); map, metrics, views and a report. Its config (scene,
// noise, exploration) is what --config reads and run.json's "config" holds.
struct ExploreOptions {
  std::filesystem::path scene;
  pipeline::ExplorationOptions exploration;  // strategy, seed, steps, frame spacing, ...
  std::optional<uint64_t> noise_seed;        // sensor and detector (default: the scene's); --seed sets it too
  bool noise = true;
  std::string detector_model;                // --detector-model jitter|onnx|realistic; empty = the scene's
  std::filesystem::path out;
};
int run_explore(const ExploreOptions& o);
nlohmann::json explore_config_json(const ExploreOptions& o);
// Reads explore's config (a YAML file or a run.json) into o: the fields it names.
Status read_explore_config(const std::filesystem::path& file, ExploreOptions* o);

// activemap bench --scenes DIR --strategies a,b --seeds N --out DIR: explore per scene x
// strategy x seed, each in a forked worker that runs the pipeline in-process; table.csv,
// table.md, the IoU bar plot.
struct BenchOptions {
  std::filesystem::path scenes;    // a folder of scene YAML files (or one file)
  std::string strategies = "init,random,coverage,object";
  int seeds = 3;                   // seeds 1..N
  int jobs = 2;                    // workers at once
  bool noise = true;
  std::string detector_model;      // --detector-model jitter|onnx|realistic for every run; empty = each scene's
  // Every run's exploration options; each run sets its strategy and seed, and
  // follow_leads only for the object strategy.
  pipeline::ExplorationOptions exploration;
  std::filesystem::path out;
  std::string shard;  // "K/N": only this shard's runs, and shard-K-of-N.json instead of the tables
};
int run_bench(const BenchOptions& o);
nlohmann::json bench_config_json(const BenchOptions& o);
Status read_bench_config(const std::filesystem::path& file, BenchOptions* o);

// activemap bench-merge --out DIR SHARD...: the tables of `bench --shard K/N` shards (each a
// folder with shard-K-of-N.json manifests, or a manifest) as one bench would write them.
struct BenchMergeOptions {
  std::vector<std::filesystem::path> shards;
  std::filesystem::path out;
};
int run_bench_merge(const BenchMergeOptions& o);

// activemap grasp --scene FILE (--map RUN/map.json | --explore object|init) --trials N --out DIR:
// pick every map object in the physics grasp world, N times; grasp.json, grasp.md, run.json.
struct GraspOptions {
  std::filesystem::path scene;
  std::filesystem::path map;       // an object map (map.json) ...
  std::string explore;             // ... or explore first: object | init
  int trials = 1;
  uint64_t seed = 1;               // joint noise of the executions (and the exploration)
  double force_n = 20.0;           // finger force limit, N
  std::filesystem::path out;
};
int run_grasp(const GraspOptions& o);

// activemap place --scene FILE --task NAME (--map RUN/map.json | --explore object|init)
// --out DIR: one placement task in the physics grasp world (app/place_command.cpp);
// place.json, place.md, run.json, place.mp4 (or .avi). Exit 0 when the task succeeds.
struct PlaceOptions {
  std::filesystem::path scene;
  std::string task;                // blocks-into-cup | sort-cups | sort-bottles
  std::filesystem::path map;       // an object map (map.json) ...
  std::string explore;             // ... or explore first: object | init
  uint64_t seed = 1;               // joint noise (and the exploration)
  double force_n = 20.0;           // finger force limit, N
  double fps = 15.0;               // video frames per simulated second
  std::filesystem::path out;
};
int run_place(const PlaceOptions& o);

// activemap session --scene FILE --task TASK --model FILE.glb ... --out DIR: the whole mission
// on the simulated desk (issue 16; app/session_command.cpp): explore (object strategy), a
// pick-and-place task with the living map, virtual models in the AR physics world with the
// arm, wrist.mp4 and observer.mp4, the maps before and after, session.json, report.md.
struct SessionOptions {
  std::filesystem::path scene = "assets/scenes/default.yaml";
  std::string task = "blocks-into-cup";     // pick | blocks-into-cup | sort-cups | sort-bottles
  std::vector<std::filesystem::path> models;  // glTF / glb, one virtual model each
  std::vector<std::string> drop;            // "x y z" (m): where the first models are dropped
  double size_m = 0.06;                     // each model's longest horizontal extent, m
  double density = 300.0;                   // kg/m^3
  int steps = 10;                           // NBV step budget of the exploration
  std::optional<uint64_t> seed;             // exploration, noise, joint noise (default: explore's)
  double fps = 15.0;                        // video frames per simulated second
  bool window = false;
  std::string detector_model;               // --detector-model jitter|onnx|realistic; empty = the scene's
  std::filesystem::path out;
};
int run_session(const SessionOptions& o);

// activemap detector-stats --scenes DIR_OR_FILE... --views init|random --views-per-scene N
// --seed S --out DIR: FastestDet on the renders against the true boxes, and the fitted
// jitter model (app/detector_stats_command.cpp, hw/sim/detector_calibration.hpp).
struct DetectorStatsOptions {
  std::vector<std::filesystem::path> scenes;  // YAML files or folders of them
  std::string views = "random";               // init: the four init views; random: those and N random
  int views_per_scene = 8;
  uint64_t seed = 1;                          // random views and sensor noise
  std::string classes;                        // "coco:scene,...": every scene's detector.classes
  std::filesystem::path out;
};
int run_detector_stats(const DetectorStatsOptions& o);

// activemap ar (--run DIR | --scene FILE --map map.json) --model FILE.glb --drop "x y z"
// --out ar.mp4: virtual glTF models dropped, placed or fixed in the mapped desk, hidden by
// and colliding with the map's objects (app/ar_command.cpp); MP4 (or MJPG .avi), a contact
// sheet of 8 frames, optionally a GLFW window.
struct ArCommandOptions {
  std::filesystem::path run;     // a run folder (map.json; run.json names the scene)
  std::filesystem::path scene;   // or/and the scene (overrides the run's)
  std::filesystem::path map;     // the object map (overrides the run's map.json)
  std::filesystem::path model;   // glTF / glb
  std::vector<std::string> drop;   // "x y z" (m): dynamic, released at rest
  std::vector<std::string> place;  // "x y" (m): dynamic, resting on the desk
  std::vector<std::string> fixed;  // "x y z" (m): kinematic, fixed in space
  double size_m = 0.12;          // the model's longest horizontal extent
  double yaw_deg = 0.0;          // the models' yaw about world z
  double density = 400.0;        // kg/m^3 of the dropped/placed models
  int frames = 120;
  double fps = 30.0;
  std::string path = "orbit";    // camera: orbit (a new arc around the models) | run (the run's trajectory.tum)
  std::string occlusion;         // map | depth | none; empty: map (simulated), depth (recorded)
  bool wireframe = false;
  bool window = false;
  bool no_noise = false;
  std::optional<uint64_t> seed;
  std::filesystem::path out;     // ar.mp4 (or .avi)
  // Recorded frames instead of the simulator (app/ar_recorded.hpp): a TUM folder, a ROS 1
  // bag or a live OpenNI2 camera, posed by the tracker (or the recording's ground truth),
  // mapped from the same frames unless --map.
  std::filesystem::path tum;
  BagOptions bag;                // or a ROS 1 bag
  bool live = false;             // or a live OpenNI2 camera until Ctrl-C ...
  std::string live_device;       // ... "" the first, an index or a URI
  std::string intrinsics;        // fr1 | fr2 | fr3 | "fx,fy,cx,cy"
  int stride = 1;
  int max_frames = 0;
  std::string detector;          // FastestDet: onnx | MODEL (the default: onnx)
  std::filesystem::path detections;  // or a folder of detection files
  std::string poses;             // tracked (default) | groundtruth
  std::vector<std::string> place_on_table;  // "u v": pixel of the first frame, resting on the table
  std::vector<std::string> drop_on_table;   // "u v H": ... released H m above the table
};
int run_ar(const ArCommandOptions& o);

}  // namespace activemap::app
