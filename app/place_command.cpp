// activemap place: one placement task of issue 8 (blocks-into-cup, sort-cups, sort-bottles)
// on the simulated desk from an object map (the place session of pipeline/ executing through
// the simulator's manipulator; the goals judged by the simulator's truth): place.json,
// place.md, run.json and the video of the physics world (place.mp4, or place.avi with MJPG).
#include <spdlog/spdlog.h>

#include <cstdio>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "activemap/hw/arm/scene_arm.hpp"
#include "activemap/hw/grasp/sim_manipulator.hpp"
#include "activemap/hw/grasp/sim_place_check.hpp"
#include "activemap/pipeline/place_session.hpp"
#include "activemap/render/render_error.hpp"
#include "activemap/slam/io/atomic_file.hpp"
#include "commands.hpp"
#include "map_for_manipulation.hpp"
#include "map_outputs.hpp"
#include "place_video.hpp"
#include "activemap/pipeline/options_io.hpp"
#include "run_info.hpp"
#include "scene_input.hpp"
#include "output_folder.hpp"

namespace activemap::app {
namespace {

std::string task_list() {
  std::string s;
  for (const auto& n : hw::grasp::place_task_names()) s += (s.empty() ? "" : ", ") + n;
  return s;
}

nlohmann::json xyz(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

int run_place(const PlaceOptions& o) {
  const auto t0 = Clock::now();
  const auto task = hw::grasp::parse_place_task(o.task);
  if (!task) {
    std::fprintf(stderr, "activemap place: unknown task '%s' (tasks: %s)\n", o.task.c_str(), task_list().c_str());
    return kExitBadInput;
  }
  if (const int rc = check_map_options("place", o.map, o.explore)) return rc;
  if (!(o.force_n > 0.0) || !(o.fps > 0.0)) {
    std::fprintf(stderr, "activemap place: --force and --fps must be > 0\n");
    return kExitBadInput;
  }
  const auto scene = load_scene_for_command(o.scene);
  if (!scene) return kExitBadInput;

  MapForManipulation source;
  if (const int rc = map_for_manipulation("place", *scene, o.map, o.explore, o.seed, o.out, &source)) return rc;
  slam::ObjectMap& map = source.map;
  const std::string& map_source = source.source;
  const double explore_s = source.explore_s;

  std::optional<hw::arm::ArmModel> model;
  try {
    model.emplace(hw::arm::load_arm_model(scene->arm));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "activemap place: %s\n", e.what());
    return kExitBadInput;
  }
  hw::grasp::SimManipulatorOptions sim_options;
  sim_options.finger_force_n = o.force_n;
  sim_options.seed = o.seed;
  sim_options.hollow_cups = true;
  sim_options.frame_dt_s = 1.0 / o.fps;
  pipeline::PlaceSessionOptions popt;
  popt.layout.desk_min = scene->desk.min_corner();
  popt.layout.desk_max = scene->desk.max_corner();
  std::unique_ptr<PlaceVideo> video;
  std::optional<hw::grasp::SimManipulator> sim;
  std::optional<pipeline::PlaceRun> run;
  std::optional<hw::grasp::PlaceTaskCheck> check;
  const auto tp = Clock::now();
  try {
    sim.emplace(*scene, *model, map, sim_options);
    auto session = pipeline::PlaceSession::create(*model, map, *task, *sim, popt,
                                                  [](const std::string& line) { spdlog::info("  {}", line); });
    if (!session) {
      std::fprintf(stderr, "activemap place: %s\n", session.why().c_str());
      return session.status().kind() == ErrorKind::kBadInput ? kExitBadInput : kExitFailure;
    }
    std::filesystem::create_directories(o.out);
    video = std::make_unique<PlaceVideo>(*scene, hw::grasp::gripper_geometry(*model), o.out / "place.mp4", o.fps,
                                         &*sim, &*model);
    spdlog::info("{}: {} goal(s) from the map", o.task, session->goals().size());
    sim->set_frame_sink([&](const physics::GraspWorld& w, double pad_front_z_m) {
      video->add_frame(w, pad_front_z_m);
      if (video->writer().frames_written() % 150 == 0) spdlog::info("  sim {:.1f} s", w.time_s());
    });
    auto placed = session->run();
    if (!placed) {
      std::fprintf(stderr, "activemap place: %s\n", placed.why().c_str());
      return kExitFailure;
    }
    run = std::move(placed).value();
    // Whether each goal holds: the simulator's truth, not the session's.
    std::vector<hw::grasp::ExecutedPlaceGoal> executed;
    for (const auto& g : run->goals) executed.push_back({g.goal, g.placed});
    check = hw::grasp::check_place_task(*sim, *task, executed);
    video->close();
    spdlog::info("video: {} frames, {:.1f} ms rendering per frame", video->writer().frames_written(),
                 1000.0 * video->mean_render_s());
    write_png_atomic(o.out / "place_sheet.png", video->contact_sheet());
  } catch (const render::RenderError& e) {
    std::fprintf(stderr, "activemap place: the renderer or the video writer failed: %s\n", e.what());
    return kExitFailure;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "activemap place: %s\n", e.what());
    return kExitFailure;
  }
  const double place_s = seconds_since(tp);

  int done = 0;
  nlohmann::json goals_json = nlohmann::json::array();
  for (size_t k = 0; k < run->goals.size(); ++k) {
    const pipeline::PlaceGoalResult& g = run->goals[k];
    const hw::grasp::PlaceGoalCheck& c = check->goals[k];
    const std::string why = g.placed ? c.why : g.why;  // not placed: the session's reason
    done += c.success ? 1 : 0;
    nlohmann::json j = {{"map_id", g.goal.map_id},
                        {"map_class", g.goal.map_class},
                        {"true_name", c.true_name},
                        {"goal", g.goal.into_cup ? "into cup" : "slot " + std::to_string(g.goal.slot)},
                        {"goal_xy", {g.goal.goal_xy.x(), g.goal.goal_xy.y()}},
                        {"key", g.goal.key},
                        {"grasp_kind", g.grasp_kind},
                        {"grasped", g.grasped},
                        {"placed", g.placed},
                        {"success", c.success},
                        {"final_centre", xyz(c.final_centre)},
                        {"error_m", c.error_m},
                        {"why", why}};
    if (g.goal.into_cup) {
      j["cup_map_id"] = g.goal.cup_map_id;
      j["cup_true_name"] = c.cup_true_name;
    }
    goals_json.push_back(j);
    spdlog::info("  {} {} ({}): {}{}", g.goal.map_class, g.goal.map_id, c.true_name, c.success ? "ok" : "failed",
                 c.success ? "" : ": " + why);
  }
  nlohmann::json j;
  j["task"] = o.task;
  j["success"] = check->success;
  j["why"] = check->success ? "" : !check->order_ok && done == static_cast<int>(run->goals.size()) ? "the order is wrong" : "a goal failed";
  j["scene"] = scene->file.string();
  j["map"] = map_source;
  j["seed"] = o.seed;
  j["goals_met"] = done;
  j["goals_total"] = run->goals.size();
  j["order_ok"] = check->order_ok;
  j["sim_s"] = run->duration_s;
  j["goals"] = goals_json;
  j["true_left_out"] = check->true_left_out;  // true objects of the task's class no goal moved (map misses)
  j["video"] = video->writer().path().filename().string();
  j["video_render_ms_per_frame"] = 1000.0 * video->mean_render_s();
  slam::io::write_file_atomic(o.out / "place.json", j.dump(2) + "\n");

  std::ostringstream md;
  md << "# " << o.task << " on " << scene->file.filename().string() << "\n\nMap: " << map_source << "; seed " << o.seed
     << ". **" << (check->success ? "Success" : "Failed") << "**: " << done << " / " << run->goals.size()
     << " goals met" << (*task == hw::grasp::PlaceTask::kBlocksIntoCup ? "" : check->order_ok ? ", order right" : ", order wrong")
     << "; " << run->duration_s << " s simulated. Video: " << video->writer().path().filename().string() << ".\n\n";
  if (!check->true_left_out.empty()) {
    md << "True objects of the task's class that no goal moved (not in the map as that class):";
    for (const auto& n : check->true_left_out) md << " " << n;
    md << ".\n\n";
  }
  md << "| map object | true object | goal | grasp | met | error (cm) | why |\n|---|---|---|---|---|---|---|\n";
  for (size_t k = 0; k < run->goals.size(); ++k) {
    const pipeline::PlaceGoalResult& g = run->goals[k];
    const hw::grasp::PlaceGoalCheck& c = check->goals[k];
    char err[32];
    std::snprintf(err, sizeof err, "%.1f", 100.0 * c.error_m);
    md << "| " << g.goal.map_class << " " << g.goal.map_id << " | " << c.true_name << " | "
       << (g.goal.into_cup ? "into cup " + std::to_string(g.goal.cup_map_id) : "slot " + std::to_string(g.goal.slot))
       << " | " << g.grasp_kind << " | " << (c.success ? "yes" : "no") << " | " << (c.error_m >= 0 ? err : "-") << " | "
       << (g.placed ? c.why : g.why) << " |\n";
  }
  slam::io::write_file_atomic(o.out / "place.md", md.str());

  RunInfo info;
  info.command = "place";
  info.seed = std::to_string(o.seed);
  info.config = {{"scene", o.scene.string()}, {"map", map_source}, {"task", o.task}, {"seed", o.seed},
                 {"force_n", o.force_n}, {"place", pipeline::to_json(popt)}};
  info.wall_s = seconds_since(t0);
  info.timings_s = {{"explore", explore_s}, {"place", place_s}};
  info.results = {{"success", check->success ? 1.0 : 0.0},
                  {"goals_met", static_cast<double>(done)},
                  {"goals_total", static_cast<double>(run->goals.size())},
                  {"sim_s", run->duration_s}};
  write_run_info(o.out, info);
  for (const auto& n : check->true_left_out)
    spdlog::warn("{}: the true {} is not in the map as one (no goal moved it)", o.task, n);
  std::printf("place: %s on %s: %s (%d / %zu goals met%s), %.0f s\n", o.task.c_str(), scene->file.filename().c_str(),
              check->success ? "success" : "failed", done, run->goals.size(),
              *task == hw::grasp::PlaceTask::kBlocksIntoCup ? "" : check->order_ok ? ", order right" : ", order wrong",
              info.wall_s);
  std::printf("wrote %s/{place.json, place.md, run.json, %s, place_sheet.png}\n", shown_path(o.out).c_str(),
              video->writer().path().filename().c_str());
  return check->success ? kExitOk : kExitFailure;
}

}  // namespace activemap::app
