// activemap grasp: pick every object of a map on the simulated desk N times (the pick
// session of pipeline/ executing through the simulator's manipulator) and report per true
// object and overall: grasp.json, grasp.md, run.json.
#include <spdlog/spdlog.h>

#include <cstdio>
#include <map>
#include <optional>
#include <nlohmann/json.hpp>
#include <sstream>

#include "activemap/hw/arm/scene_arm.hpp"
#include "activemap/hw/grasp/sim_manipulator.hpp"
#include "activemap/pipeline/pick_session.hpp"
#include "activemap/slam/io/atomic_file.hpp"
#include "commands.hpp"
#include "map_for_manipulation.hpp"
#include "activemap/pipeline/options_io.hpp"
#include "run_info.hpp"
#include "scene_input.hpp"
#include "output_folder.hpp"

namespace activemap::app {
namespace {

struct ObjectTally {
  std::string name, class_name;
  bool fits = true;  // the true object's narrowest horizontal extent fits the open gripper
  int successes = 0, failures = 0;
  std::map<std::string, int> reasons;
};

// The true object's narrowest width across a top pinch, m.
double true_width(const hw::sim::SceneObject& o) {
  return o.shape == hw::sim::Shape::kCylinder ? o.size.x() : std::min(o.size.x(), o.size.y());
}

}  // namespace

int run_grasp(const GraspOptions& o) {
  const auto t0 = Clock::now();
  if (o.trials < 1) {
    std::fprintf(stderr, "activemap grasp: --trials must be >= 1\n");
    return kExitBadInput;
  }
  if (const int rc = check_map_options("grasp", o.map, o.explore)) return rc;
  if (!(o.force_n > 0.0)) {
    std::fprintf(stderr, "activemap grasp: --force must be > 0\n");
    return kExitBadInput;
  }
  const auto scene = load_scene_for_command(o.scene);
  if (!scene) return kExitBadInput;

  MapForManipulation source;
  if (const int rc = map_for_manipulation("grasp", *scene, o.map, o.explore, o.seed, o.out, &source)) return rc;
  slam::ObjectMap& map = source.map;
  const std::string& map_source = source.source;
  const double explore_s = source.explore_s;

  std::optional<hw::arm::ArmModel> model;
  try {
    model.emplace(hw::arm::load_arm_model(scene->arm));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "activemap grasp: %s\n", e.what());
    return kExitBadInput;
  }
  const hw::grasp::GripperGeometry gripper = hw::grasp::gripper_geometry(*model);
  const pipeline::PickSessionOptions popt;
  hw::grasp::SimManipulatorOptions sim_options;
  sim_options.finger_force_n = o.force_n;
  const double usable = gripper.max_opening_m - 2.0 * popt.planner.min_margin_m;

  std::vector<ObjectTally> tally(scene->objects.size());
  for (size_t i = 0; i < scene->objects.size(); ++i) {
    tally[i].name = scene->objects[i].name;
    tally[i].class_name = scene->objects[i].class_name;
    tally[i].fits = true_width(scene->objects[i]) <= usable;
  }
  int false_positive_attempts = 0;
  nlohmann::json trials_json = nlohmann::json::array();
  const auto tp = Clock::now();
  for (int t = 0; t < o.trials; ++t) {
    sim_options.seed = o.seed * 1000 + static_cast<uint64_t>(t);
    std::optional<pipeline::PickRun> run;
    std::optional<hw::grasp::SimManipulator> sim;
    try {
      sim.emplace(*scene, *model, map, sim_options);
      auto session = pipeline::PickSession::create(*model, map, *sim, popt);
      if (!session) {
        std::fprintf(stderr, "activemap grasp: %s\n", session.why().c_str());
        return session.status().kind() == ErrorKind::kBadInput ? kExitBadInput : kExitFailure;
      }
      auto picked = session->run();
      if (!picked) {
        std::fprintf(stderr, "activemap grasp: %s\n", picked.why().c_str());
        return kExitFailure;
      }
      run = std::move(picked).value();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "activemap grasp: %s\n", e.what());
      return kExitFailure;
    }
    std::vector<bool> tried(scene->objects.size(), false);
    nlohmann::json attempts = nlohmann::json::array();
    for (const auto& a : run->attempts) {
      // Which true object it was: the simulator's to say (evaluation, not the session's).
      const int true_index = sim->true_index(a.map_id);
      const std::string true_name = true_index >= 0 ? scene->objects[static_cast<size_t>(true_index)].name : "";
      attempts.push_back({{"map_id", a.map_id},
                          {"map_class", a.map_class},
                          {"true_name", true_name},
                          {"planned", a.planned},
                          {"kind", a.planned ? hw::grasp::grasp_kind_name(a.kind) : ""},
                          {"success", a.success},
                          {"lift_m", a.lift_m},
                          {"why", a.why}});
      if (true_index < 0) {
        ++false_positive_attempts;
        continue;
      }
      ObjectTally& ot = tally[static_cast<size_t>(true_index)];
      tried[static_cast<size_t>(true_index)] = true;
      if (a.success) {
        ++ot.successes;
      } else {
        ++ot.failures;
        ++ot.reasons[a.why];
      }
    }
    for (size_t i = 0; i < tried.size(); ++i) {
      if (tried[i]) continue;
      ++tally[i].failures;
      ++tally[i].reasons["not in the map (no map object within 10 cm)"];
    }
    trials_json.push_back({{"trial", t}, {"seed", sim_options.seed}, {"attempts", attempts}});
    spdlog::info("trial {}/{}: {} map objects tried", t + 1, o.trials, run->attempts.size());
  }
  const double pick_s = seconds_since(tp);

  int succ = 0, total = 0, succ_fit = 0, total_fit = 0;
  nlohmann::json objects = nlohmann::json::array();
  for (const auto& ot : tally) {
    succ += ot.successes;
    total += ot.successes + ot.failures;
    if (ot.fits) {
      succ_fit += ot.successes;
      total_fit += ot.successes + ot.failures;
    }
    nlohmann::json reasons = nlohmann::json::array();
    for (const auto& [why, n] : ot.reasons) reasons.push_back({{"reason", why}, {"count", n}});
    objects.push_back({{"name", ot.name},
                       {"class", ot.class_name},
                       {"fits_gripper", ot.fits},
                       {"successes", ot.successes},
                       {"failures", ot.failures},
                       {"reasons", reasons}});
  }
  const double rate = total > 0 ? static_cast<double>(succ) / total : 0.0;
  const double rate_fit = total_fit > 0 ? static_cast<double>(succ_fit) / total_fit : 0.0;
  nlohmann::json j;
  j["scene"] = scene->file.string();
  j["map"] = map_source;
  j["trials"] = o.trials;
  j["seed"] = o.seed;
  j["success_rate"] = rate;
  j["successes"] = succ;
  j["attempts"] = total;
  j["success_rate_fitting"] = rate_fit;  // over the true objects narrow enough for the gripper
  j["successes_fitting"] = succ_fit;
  j["attempts_fitting"] = total_fit;
  j["false_positive_attempts"] = false_positive_attempts;
  j["gripper"] = {{"max_opening_m", gripper.max_opening_m}, {"usable_opening_m", usable}, {"finger_force_n", o.force_n}};
  j["objects"] = objects;
  j["trial_details"] = trials_json;
  std::filesystem::create_directories(o.out);
  slam::io::write_file_atomic(o.out / "grasp.json", j.dump(2) + "\n");

  std::ostringstream md;
  md << "# Grasps on " << scene->file.filename().string() << "\n\nMap: " << map_source << "; " << o.trials
     << " trial(s), seed " << o.seed << ", finger force " << o.force_n << " N, gripper opening "
     << 100.0 * gripper.max_opening_m << " cm.\n\n";
  md << "| object | class | fits | successes | failures | reasons |\n|---|---|---|---|---|---|\n";
  for (const auto& ot : tally) {
    md << "| " << ot.name << " | " << ot.class_name << " | " << (ot.fits ? "yes" : "no") << " | " << ot.successes
       << " | " << ot.failures << " | ";
    bool first = true;
    for (const auto& [why, n] : ot.reasons) {
      md << (first ? "" : "; ") << why << " (" << n << ")";
      first = false;
    }
    md << " |\n";
  }
  char line[256];
  std::snprintf(line, sizeof line, "\nSuccess rate: %.1f %% (%d / %d); over the objects that fit the gripper: %.1f %% (%d / %d).\n",
                100.0 * rate, succ, total, 100.0 * rate_fit, succ_fit, total_fit);
  md << line;
  slam::io::write_file_atomic(o.out / "grasp.md", md.str());

  RunInfo info;
  info.command = "grasp";
  info.seed = std::to_string(o.seed);
  info.config = {{"scene", o.scene.string()}, {"map", map_source}, {"trials", o.trials}, {"seed", o.seed},
                 {"force_n", o.force_n}, {"pick", pipeline::to_json(popt)}};
  info.wall_s = seconds_since(t0);
  info.timings_s = {{"explore", explore_s}, {"picks", pick_s}};
  info.results = {{"success_rate", rate},
                  {"success_rate_fitting", rate_fit},
                  {"successes", static_cast<double>(succ)},
                  {"attempts", static_cast<double>(total)}};
  write_run_info(o.out, info);
  std::printf("grasp: %s: success %.1f %% (%d / %d), objects that fit the gripper %.1f %% (%d / %d), %d trial(s)\n",
              scene->file.filename().c_str(), 100.0 * rate, succ, total, 100.0 * rate_fit, succ_fit, total_fit,
              o.trials);
  std::printf("wrote %s/{grasp.json, grasp.md, run.json}\n", shown_path(o.out).c_str());
  return kExitOk;
}

}  // namespace activemap::app
