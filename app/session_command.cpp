// activemap session: the whole mission on the simulated desk (issue 16). Explore with the
// object strategy (explore's run folder in OUT/explore), then a pick-and-place task on the
// map while the map follows the objects the arm moves (pipeline::LivingMap), with virtual
// glTF models in an AR physics world that holds the map's solids, the arm's links as
// kinematic bodies and the object in the hand (pipeline::ArmArWorld); after each placement
// the wrist camera looks at the placed object and the map refines it. Writes wrist.mp4 and
// observer.mp4 (AR over the wrist and the observer camera, the arm drawn), their contact
// sheets, map_before.json / map_after.json (+ .glb), session.json (metrics), report.md
// and run.json; --window shows the observer view live.
#include <spdlog/spdlog.h>

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <sstream>

#include "activemap/hw/arm/inverse_kinematics.hpp"
#include "activemap/hw/arm/scene_arm.hpp"
#include "activemap/hw/grasp/place_tasks.hpp"
#include "activemap/hw/grasp/sim_manipulator.hpp"
#include "activemap/hw/grasp/sim_place_check.hpp"
#include "activemap/pipeline/arm_ar_world.hpp"
#include "activemap/pipeline/living_map.hpp"
#include "activemap/pipeline/pick_session.hpp"
#include "activemap/pipeline/place_session.hpp"
#include "activemap/pipeline/sim/scene_evaluation.hpp"
#include "activemap/render/render_error.hpp"
#include "activemap/slam/eval/object_metrics.hpp"
#include "activemap/render/window_viewer.hpp"
#include "activemap/slam/io/atomic_file.hpp"
#include "activemap/slam/map/map_glb.hpp"
#include "activemap/slam/map/map_json.hpp"
#include "ar_model.hpp"
#include "body_contacts.hpp"
#include "commands.hpp"
#include "map_outputs.hpp"
#include "mission_video.hpp"
#include "number_list.hpp"
#include "run_info.hpp"
#include "scene_exploration.hpp"
#include "scene_input.hpp"
#include "session_placements.hpp"
#include "output_folder.hpp"

namespace activemap::app {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

int bad_input(const std::string& msg) {
  std::fprintf(stderr, "activemap session: %s\n", msg.c_str());
  return kExitBadInput;
}

std::string task_list() {
  std::string s = "pick";
  for (const auto& n : hw::grasp::place_task_names()) s += ", " + n;
  return s;
}

nlohmann::json xyz(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

// Camera poses that look at `target` from the arm's side (the wrist camera looks away from
// the base), nearest first.
std::vector<slam::Isometry3> views_of(const Eigen::Vector3d& target, const slam::Isometry3& T_world_base) {
  Eigen::Vector2d away = target.head<2>() - T_world_base.translation().head<2>();
  if (away.norm() < 1e-6) away = Eigen::Vector2d::UnitX();
  const double heading = std::atan2(away.y(), away.x());
  std::vector<slam::Isometry3> out;
  for (double range : {0.32, 0.38, 0.28})
    for (double elevation : {55.0, 45.0, 65.0})
      for (double az : {0.0, 25.0, -25.0, 50.0, -50.0}) {
        const double a = heading + std::numbers::pi + az * kDeg;
        const double e = elevation * kDeg;
        const Eigen::Vector3d eye = target + range * Eigen::Vector3d(std::cos(e) * std::cos(a), std::cos(e) * std::sin(a),
                                                                     std::sin(e));
        slam::Isometry3 T;
        slam::camera_look_at(eye, target, &T);
        out.push_back(T);
      }
  return out;
}

}  // namespace

int run_session(const SessionOptions& o) {
  const auto t0 = Clock::now();
  // --- inputs ---------------------------------------------------------------------------
  const bool pick_task = o.task == "pick";
  const auto place_task = hw::grasp::parse_place_task(o.task);
  if (!pick_task && !place_task) return bad_input("unknown --task '" + o.task + "' (tasks: " + task_list() + ")");
  if (o.out.empty()) return bad_input("give --out DIR");
  if (o.models.empty()) return bad_input("give at least one --model FILE.glb");
  if (!(o.fps > 0.0) || o.fps > 60.0) return bad_input("--fps must be in (0, 60]");
  if (!(o.size_m > 0.0) || o.size_m > 0.5) return bad_input("--size must be in (0, 0.5] m");
  if (o.steps < 0 || o.steps > 50) return bad_input("--steps must be in [0, 50]");
  if (o.window) {
    std::string why;
    if (!render::window_display_available(&why)) return bad_input("--window: " + why);
  }
  std::vector<ArModel> models;
  for (const auto& file : o.models) {
    try {
      models.push_back(make_ar_model(render::load_gltf(file), o.size_m));
    } catch (const std::exception& e) {
      return bad_input("--model " + file.string() + ": " + e.what());
    }
  }
  std::vector<Eigen::Vector3d> drops;
  for (const std::string& d : o.drop) {
    std::string error;
    const auto v = parse_number_list(d, 3, &error);
    if (!v) return bad_input("--drop \"" + d + "\": " + error);
    drops.push_back({(*v)[0], (*v)[1], (*v)[2]});
  }
  const auto loaded = load_scene_for_command(o.scene);
  if (!loaded) return kExitBadInput;
  const hw::sim::Scene& scene = *loaded;

  // --- explore ----------------------------------------------------------------------------
  ExploreOptions eo;
  eo.scene = o.scene;
  eo.exploration.strategy = "object";
  eo.exploration.follow_leads = true;
  eo.exploration.class_uncertainty = true;
  eo.exploration.survey_weight = kDefaultSurveyWeight;
  eo.exploration.steps = o.steps;
  eo.detector_model = o.detector_model;
  if (o.seed) {  // as explore --seed: the sensor and detector noise too
    eo.exploration.seed = *o.seed;
    eo.noise_seed = *o.seed;
  }
  const uint64_t seed = eo.exploration.seed;
  std::printf("session: exploring %s (object strategy, up to %d NBV steps)\n", scene.file.filename().c_str(), o.steps);
  std::fflush(stdout);
  const auto te = Clock::now();
  auto kept = explore_scene_kept(scene, eo, [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); });
  if (!kept) {
    std::fprintf(stderr, "activemap session: %s\n", kept.why().c_str());
    return exit_code(kept.status());
  }
  if (kept->explored.result.mapped_frames == 0) {
    std::fprintf(stderr, "activemap session: no frame could be mapped (no reachable view, or no table plane)\n");
    return kExitFailure;
  }
  const double explore_s = seconds_since(te);
  write_explore_run(o.out / "explore", scene, eo, kept->explored, explore_s);
  std::fflush(stdout);
  const slam::ObjectMap map_before = kept->session->map();
  slam::write_object_map(o.out / "map_before.json", map_before);
  slam::write_object_map_glb(o.out / "map_before.glb", map_before);

  // --- the manipulation with the living map, the AR world and the videos -------------------
  const hw::arm::ArmModel& arm = kept->rig->arm_model();
  pipeline::LivingMap living(kept->session->map_builder());
  hw::grasp::SimManipulatorOptions so;
  so.seed = seed;
  so.hollow_cups = place_task.has_value();
  so.frame_dt_s = 1.0 / o.fps;
  so.follow_approach = true;
  std::optional<hw::grasp::SimManipulator> sim;
  std::optional<hw::sim::SimCamera> camera;
  std::optional<pipeline::ArmArWorld> ar_world;
  std::unique_ptr<MissionVideo> video;
  std::string phase = "manipulation";
  BodyContacts contacts;
  std::vector<physics::BodyId> model_bodies;
  std::vector<int> model_index;
  std::map<physics::BodyId, std::set<std::string>> links_touched;
  nlohmann::json goals_json = nlohmann::json::array();
  nlohmann::json placed_json = nlohmann::json::array();
  bool task_success = false;
  int goals_met = 0, goals_total = 0;
  double manipulation_s = 0.0;
  slam::ObjectMap map_after;
  std::vector<std::pair<int, Eigen::Vector3d>> true_final;  // (scene index, final centre) for the report
  try {
    sim.emplace(scene, arm, map_before, so);
    hw::sim::SimCameraOptions co;
    co.seed = eo.noise_seed;
    co.detector_model = hw::sim::parse_detector_model(o.detector_model);
    camera.emplace(scene, co);
    camera->set_arm(arm);
    camera->set_arm_joints(arm.home());
    pipeline::ArmArWorldOptions wo;
    ar_world.emplace(arm, arm.home(), wo);
    ar_world->world().on_contact([&](const physics::Contact& c) {
      contacts.record(c);
      for (auto [mine, other] : {std::pair{c.a, c.b}, std::pair{c.b, c.a}}) {
        if (ar_world->is_arm_body(other)) links_touched[mine].insert(ar_world->arm_body_name(other));
        if (ar_world->held_body() == other) links_touched[mine].insert("the object in the hand");
      }
    });
    std::filesystem::create_directories(o.out);
    video = std::make_unique<MissionVideo>(*camera, arm, scene, o.out, o.fps, o.window);
    for (const ArModel& m : models) model_index.push_back(video->add_model(m));
    ar_world->world().sync_map(map_before);

    // The virtual models: on the first task object, beside it, then on the desk.
    const std::vector<SessionPlacement> placements =
        plan_session_placements(map_before, pick_task ? std::nullopt : place_task, models, drops, scene);
    const auto add_model_body = [&](size_t k, const Eigen::Vector3d& position, const std::string& what) {
      physics::VirtualBodyShape shape;
      shape.points_m = models[k].hull_points_m;
      Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
      T.translation() = position;
      model_bodies[k] = ar_world->world().add_virtual_body(shape, o.density, T);
      spdlog::info("model {} ({}): {} at ({:.3f}, {:.3f}, {:.3f})", k, o.models[k].filename().string(), what,
                   position.x(), position.y(), position.z());
    };
    model_bodies.assign(placements.size(), -1);
    for (size_t k = 0; k < placements.size(); ++k)
      if (!placements[k].in_hands_way) add_model_body(k, placements[k].position, placements[k].what);
    // The model in the arm's way: dropped onto the hand once the hand of the first grasp
    // stands above the object (within 1 cm of the grasp pose's vertical, 2 cm or more up).
    std::optional<slam::Isometry3> hand_way_grasp;
    bool hand_way_done = false;
    const auto drop_in_hands_way = [&](const slam::Isometry3& T_world_ee) {
      if (hand_way_done || !hand_way_grasp) return;
      const Eigen::Vector3d d = T_world_ee.translation() - hand_way_grasp->translation();
      if (d.head<2>().norm() > 0.01 || d.z() < 0.02) return;
      hand_way_done = true;
      for (size_t k = 0; k < placements.size(); ++k)
        if (placements[k].in_hands_way) add_model_body(k, hand_way_position(T_world_ee, 0.25), placements[k].what);
    };
    const pipeline::ManipulationObserver living_observer = living.observer();
    const pipeline::ManipulationObserver observer = [&](const pipeline::ManipulationEvent& e) {
      living_observer(e);
      if (e.kind == pipeline::ManipulationEvent::Kind::grasp_started && !hand_way_grasp)
        hand_way_grasp = e.T_world_ee_grasp;
    };
    ar_world->update(arm.home(), living.map(), std::nullopt, 0.5);  // the models settle

    const double dt = 1.0 / o.fps;
    auto frame = [&]() {
      const hw::ArmReading reading = sim->reading();
      living.set_hand(reading.T_world_ee);
      drop_in_hands_way(reading.T_world_ee);
      const physics::GraspWorld& w = sim->world();
      for (size_t i = 0; i < w.object_count(); ++i) {
        camera->set_object_visible(i, w.present(i));
        if (w.present(i)) camera->set_object_pose(i, w.object_pose(i));
      }
      camera->set_arm_joints(reading.q);
      const std::optional<slam::MapObject> held = living.held();
      const slam::ObjectMap now = living.map();
      contacts.new_frame();
      ar_world->update(reading.q, now, held, dt);
      MissionFrame mf;
      mf.q = reading.q;
      mf.map = now;
      mf.caption = phase;
      mf.time_s = sim->time_s();
      for (size_t k = 0; k < model_bodies.size(); ++k) {
        if (model_bodies[k] < 0 || !ar_world->world().has_body(model_bodies[k])) continue;
        const Eigen::Matrix4f T = ar_world->world().T_world_body(model_bodies[k]).matrix().cast<float>() *
                                  models[k].T_body_gltf;
        mf.models.push_back({model_index[k], T});
      }
      video->add_frame(mf);
      if (video->wrist().frames_written() % 150 == 0)
        std::fprintf(stderr, "  %s: %.1f s simulated, %d frames\n", phase.c_str(), sim->time_s(),
                     video->wrist().frames_written());
    };
    sim->set_frame_sink([&](const physics::GraspWorld&, double) { frame(); });
    const auto progress = [&](const std::string& line) {
      phase = line;
      std::fprintf(stderr, "  %s\n", line.c_str());
    };
    const auto tm = Clock::now();
    std::vector<std::pair<pipeline::PlaceGoalResult, hw::grasp::PlaceGoalCheck>> place_results;
    if (pick_task) {
      auto session = pipeline::PickSession::create(arm, map_before, *sim);
      if (!session) {
        std::fprintf(stderr, "activemap session: %s\n", session.why().c_str());
        return exit_code(session.status());
      }
      session->set_observer(observer);
      while (!session->done()) {
        auto a = session->step();
        if (!a) {
          std::fprintf(stderr, "activemap session: %s\n", a.why().c_str());
          return kExitFailure;
        }
        progress("pick " + a->map_class + " " + std::to_string(a->map_id) + ": " + (a->success ? "picked" : a->why));
        goals_json.push_back({{"map_id", a->map_id}, {"map_class", a->map_class}, {"success", a->success}, {"why", a->why}});
        goals_met += a->success ? 1 : 0;
        ++goals_total;
      }
      task_success = goals_total > 0 && goals_met == goals_total;
    } else {
      pipeline::PlaceSessionOptions popt;
      popt.layout.desk_min = scene.desk.min_corner();
      popt.layout.desk_max = scene.desk.max_corner();
      auto session = pipeline::PlaceSession::create(arm, map_before, *place_task, *sim, popt, progress);
      if (!session) {
        std::fprintf(stderr, "activemap session: %s\n", session.why().c_str());
        return exit_code(session.status());
      }
      session->set_observer(observer);
      auto run = session->run();
      if (!run) {
        std::fprintf(stderr, "activemap session: %s\n", run.why().c_str());
        return kExitFailure;
      }
      std::vector<hw::grasp::ExecutedPlaceGoal> executed;
      for (const auto& g : run->goals) executed.push_back({g.goal, g.placed});
      const hw::grasp::PlaceTaskCheck check = hw::grasp::check_place_task(*sim, *place_task, executed);
      task_success = check.success;
      goals_total = static_cast<int>(run->goals.size());
      for (size_t k = 0; k < run->goals.size(); ++k) {
        const auto& g = run->goals[k];
        const auto& c = check.goals[k];
        goals_met += c.success ? 1 : 0;
        goals_json.push_back({{"map_id", g.goal.map_id}, {"map_class", g.goal.map_class}, {"true_name", c.true_name},
                              {"goal", g.goal.into_cup ? "into cup" : "slot " + std::to_string(g.goal.slot)},
                              {"placed", g.placed}, {"success", c.success}, {"error_m", c.error_m},
                              {"why", g.placed ? c.why : g.why}});
      }
    }

    // --- re-observation: the wrist camera looks at every placed object --------------------
    hw::arm::InverseKinematics ik(arm);
    for (int id : living.placed_ids()) {
      const slam::ObjectMap now = living.map();
      const slam::MapObject* placed = now.find(id);
      if (!placed) continue;
      phase = "re-observing " + placed->class_name + " " + std::to_string(id);
      if (living.container_of(id) >= 0) {  // hidden in its cup: the look goes to the cup
        placed = now.find(living.container_of(id));
        if (!placed) continue;
        phase += " in cup " + std::to_string(placed->id);
      }
      std::fprintf(stderr, "  %s\n", phase.c_str());
      std::optional<hw::arm::JointVector> q_view;
      for (const slam::Isometry3& T : views_of(placed->centre, arm.T_world_base())) {
        const hw::arm::IkResult r = ik.reach_camera_pose(T, sim->reading().q);
        if (r.ok && arm.T_world_ee(r.q).translation().z() > scene.desk.height + 0.15) {
          q_view = r.q;
          break;
        }
      }
      if (!q_view) {
        spdlog::warn("no reachable view of placed object {}: it keeps its placed pose", id);
        continue;
      }
      if (Status s = sim->move_to(*q_view, 0.12); !s) {
        spdlog::warn("the move to the view of object {} failed: {}", id, s.why());
        continue;
      }
      if (Status s = sim->wait(0.4); !s) continue;
      for (int k = 0; k < 2; ++k) {
        living.add_frame(hw::sim::to_rgbd_frame(video->last_wrist()), arm.T_world_camera(sim->reading().q));
        if (Status s = sim->wait(dt); !s) break;
      }
    }
    phase = "done";
    if (Status s = sim->wait(1.0); !s) spdlog::warn("the final wait failed: {}", s.why());
    manipulation_s = seconds_since(tm);
    video->close();
    write_png_atomic(o.out / "wrist_sheet.png", video->wrist_sheet());
    write_png_atomic(o.out / "observer_sheet.png", video->observer_sheet());
    map_after = living.map();
    slam::write_object_map(o.out / "map_after.json", map_after);
    slam::write_object_map_glb(o.out / "map_after.glb", map_after);

    // --- the placed objects against the truth ----------------------------------------------
    const physics::GraspWorld& w = sim->world();
    for (int id : living.placed_ids()) {
      const slam::MapObject* m = map_after.find(id);
      const int ti = sim->true_index(id);
      nlohmann::json j = {{"map_id", id}};
      if (!m || ti < 0 || !w.present(static_cast<size_t>(ti))) {
        j["why"] = !m ? "not in the map after" : "no true object";
        placed_json.push_back(j);
        continue;
      }
      const Eigen::Isometry3d T_true = w.object_pose(static_cast<size_t>(ti));
      const double true_yaw = std::atan2(T_true.linear()(1, 0), T_true.linear()(0, 0));
      const slam::eval::YawSymmetry symmetry =
          m->shape == slam::ObjectShape::cylinder ? slam::eval::YawSymmetry::none
          : std::abs(m->half_extents.x() - m->half_extents.y()) < 0.005 ? slam::eval::YawSymmetry::quarter
                                                                         : slam::eval::YawSymmetry::half;
      int duplicates = 0;
      for (const auto& other : map_after.objects)
        if (other.id != id && other.class_name == m->class_name &&
            (other.centre.head<2>() - T_true.translation().head<2>()).norm() < 0.05)
          ++duplicates;
      j["class"] = m->class_name;
      if (living.container_of(id) >= 0) j["inside"] = living.container_of(id);
      j["true_name"] = scene.objects[static_cast<size_t>(ti)].name;
      j["true_centre"] = xyz(T_true.translation());
      j["map_centre"] = xyz(m->centre);
      j["position_error_m"] = (m->centre - T_true.translation()).norm();
      j["yaw_error_deg"] = slam::eval::yaw_error_deg(m->rpy.z(), true_yaw, symmetry);
      j["duplicates"] = duplicates;
      placed_json.push_back(j);
    }
  } catch (const render::RenderError& e) {
    std::fprintf(stderr, "activemap session: the renderer or a video writer failed: %s\n", e.what());
    return kExitFailure;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "activemap session: %s\n", e.what());
    return kExitFailure;
  }

  // --- what the virtual models did --------------------------------------------------------
  nlohmann::json models_json = nlohmann::json::array();
  for (size_t k = 0; k < model_bodies.size(); ++k) {
    const physics::BodyId id = model_bodies[k];
    nlohmann::json j = {{"model", o.models[k].filename().string()}, {"body", id}};
    if (id < 0) {
      j["placed"] = false;  // in the hand's way, but no grasp started
    } else if (ar_world->world().has_body(id)) {
      const Eigen::Vector3d p = ar_world->world().T_world_body_latest(id).translation();
      j["final_position"] = xyz(p);
    } else {
      j["fell_off_the_desk"] = true;
    }
    j["touched_map"] = contacts.ever_hit_map(id);
    j["touched_arm"] = links_touched.count(id) ? std::vector<std::string>(links_touched[id].begin(), links_touched[id].end())
                                                     : std::vector<std::string>{};
    models_json.push_back(j);
  }
  const MissionVideoStats vs = video->stats();
  nlohmann::json j;
  j["scene"] = scene.file.string();
  j["task"] = o.task;
  j["seed"] = seed;
  j["task_success"] = task_success;
  j["goals_met"] = goals_met;
  j["goals_total"] = goals_total;
  j["goals"] = goals_json;
  j["placed"] = placed_json;
  j["models"] = models_json;
  j["objects_before"] = map_before.objects.size();
  j["objects_after"] = map_after.objects.size();
  j["explore_iou3d"] = kept->explored.metrics.mean_iou3d;
  j["video_frames"] = vs.frames;
  j["videos"] = {video->wrist().path().filename().string(), video->observer().path().filename().string()};
  j["frame_ms"] = {{"wrist_capture", vs.wrist_capture_ms}, {"observer_render", vs.observer_render_ms},
                   {"compose_both", vs.compose_ms}};
  slam::io::write_file_atomic(o.out / "session.json", j.dump(2) + "\n");

  std::ostringstream md;
  md << "# Session on " << scene.file.filename().string() << ": " << o.task << "\n\n"
     << "Exploration (object strategy, " << o.steps << " NBV steps at most): " << map_before.objects.size()
     << " objects, mean 3D IoU " << kept->explored.metrics.mean_iou3d << " (explore/report.md). Task: **"
     << (task_success ? "success" : "failed") << "**, " << goals_met << " / " << goals_total << " goals met.\n\n"
     << "Videos: " << video->wrist().path().filename().string() << " (wrist camera), "
     << video->observer().path().filename().string() << " (observer), " << vs.frames
     << " frames each; contact sheets wrist_sheet.png, observer_sheet.png.\n\n"
     << "![observer](observer_sheet.png)\n\n## Placed objects after re-observation\n\n"
     << "| map object | true object | position error (cm) | yaw error (deg) | duplicates |\n|---|---|---|---|---|\n";
  for (const auto& p : placed_json) {
    if (!p.contains("position_error_m")) {
      md << "| " << p["map_id"] << " | - | - | - | " << p.value("why", "") << " |\n";
      continue;
    }
    char buf[160];
    const std::string where = p.contains("inside") ? " (in cup " + std::to_string(p["inside"].get<int>()) + ")" : "";
    std::snprintf(buf, sizeof buf, "| %s %d%s | %s | %.2f | %.1f | %d |\n", p["class"].get<std::string>().c_str(),
                  p["map_id"].get<int>(), where.c_str(), p["true_name"].get<std::string>().c_str(),
                  100.0 * p["position_error_m"].get<double>(), p["yaw_error_deg"].get<double>(),
                  p["duplicates"].get<int>());
    md << buf;
  }
  md << "\nAn object put into a cup is hidden there: its map pose is where the robot put it (the view after the "
        "placement refines the cup around it).\n";
  md << "\n## Virtual models\n\n| model | final position (m) | touched the map | touched the arm |\n|---|---|---|---|\n";
  for (const auto& m : models_json) {
    md << "| " << m["model"].get<std::string>() << " | "
       << (m.contains("final_position")      ? m["final_position"].dump()
           : m.value("placed", true) ? std::string("fell off the desk")
                                     : std::string("not placed (no grasp)"))
       << " | "
       << (m["touched_map"].get<bool>() ? "yes" : "no") << " | ";
    for (const auto& l : m["touched_arm"]) md << l.get<std::string>() << " ";
    md << "|\n";
  }
  char timing[200];
  std::snprintf(timing, sizeof timing,
                "\nPer frame: wrist capture (render + sensor noise) %.1f ms, observer render %.1f ms, both AR "
                "composites %.1f ms.\n",
                vs.wrist_capture_ms, vs.observer_render_ms, vs.compose_ms);
  md << timing;
  slam::io::write_file_atomic(o.out / "report.md", md.str());

  RunInfo info;
  info.command = "session";
  info.seed = std::to_string(seed);
  nlohmann::json model_files = nlohmann::json::array();
  for (const auto& m : o.models) model_files.push_back(m.string());
  info.config = {{"scene", o.scene.string()}, {"task", o.task}, {"models", model_files}, {"seed", seed},
                 {"steps", o.steps}, {"fps", o.fps}, {"size_m", o.size_m}, {"drop", o.drop}};
  info.wall_s = seconds_since(t0);
  info.timings_s = {{"explore", explore_s}, {"manipulation", manipulation_s}};
  info.results = {{"task_success", task_success ? 1.0 : 0.0}, {"goals_met", static_cast<double>(goals_met)},
                  {"goals_total", static_cast<double>(goals_total)}, {"video_frames", static_cast<double>(vs.frames)}};
  write_run_info(o.out, info);
  std::printf("session: %s on %s: %s (%d / %d goals met); map %zu -> %zu objects; %d video frames; %.0f s\n",
              o.task.c_str(), scene.file.filename().c_str(), task_success ? "success" : "failed", goals_met, goals_total,
              map_before.objects.size(), map_after.objects.size(), vs.frames, info.wall_s);
  std::printf("wrote %s/{explore/, map_before.json, map_after.json, %s, %s, wrist_sheet.png, observer_sheet.png, "
              "session.json, report.md, run.json}\n",
              shown_path(o.out).c_str(), video->wrist().path().filename().c_str(), video->observer().path().filename().c_str());
  return task_success ? kExitOk : kExitFailure;
}

}  // namespace activemap::app
