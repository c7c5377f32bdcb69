#include "activemap/pipeline/exploration_session.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <random>
#include <stdexcept>

#include "activemap/hw/arm/arm_collision.hpp"
#include "activemap/hw/arm/candidate_views.hpp"
#include "activemap/hw/arm/inverse_kinematics.hpp"
#include "activemap/hw/arm/joint_path.hpp"
#include "activemap/hw/arm/map_collision_scene.hpp"
#include "activemap/pipeline/map_builder.hpp"
#include "activemap/pipeline/pose_source.hpp"
#include "activemap/pipeline/timing.hpp"
#include "checked_next.hpp"
#include "activemap/slam/completeness/completeness_map.hpp"
#include "activemap/slam/map/desk_occupancy.hpp"
#include "activemap/slam/mapping/border_leads.hpp"
#include "activemap/slam/nbv/init_views.hpp"
#include "activemap/slam/nbv/strategy.hpp"
#include "activemap/slam/seed_mix.hpp"

namespace activemap::pipeline {

namespace {
using slam::Isometry3;
using slam::mix_seed;
namespace arm = hw::arm;

bool finite_positive(double v) { return std::isfinite(v) && v > 0.0; }
constexpr int kSurveyTargets = 2;  // caps around the two least surveyed windows of the desk per step
}  // namespace

bool Workspace::validate(std::string* why) const {
  if (!desk_centre.allFinite() || !std::isfinite(desk_height) || !finite_positive(desk_size.x()) ||
      !finite_positive(desk_size.y())) {
    *why = "the workspace's desk needs a finite centre and height and a size > 0";
    return false;
  }
  if (desk_size.maxCoeff() > 10.0 || desk_centre.cwiseAbs().maxCoeff() > 10.0 || std::abs(desk_height) > 10.0) {
    *why = "the workspace's desk is more than 10 m from the arm or across: not a desk an arm reaches";
    return false;
  }
  return true;
}

bool ExplorationOptions::validate(std::string* why) const {
  const auto& names = slam::nbv::strategy_names();
  if (std::find(names.begin(), names.end(), strategy) == names.end()) {
    *why = "unknown strategy '" + strategy + "' (known: init, random, coverage, object)";
    return false;
  }
  if (steps < 0 || steps > 1000) {
    *why = "steps must be in 0..1000";
    return false;
  }
  if (!finite_positive(frame_spacing_m) || !finite_positive(frame_turn_rad)) {
    *why = "frame_spacing_m and frame_turn_rad must be finite and > 0";
    return false;
  }
  if (!std::isfinite(travel_scale_m) || travel_scale_m < 0.0) {
    *why = "travel_scale_m must be finite and >= 0 (0: rank by utility alone)";
    return false;
  }
  if (!std::isfinite(collision_margin_m) || collision_margin_m < 0.0 || collision_margin_m > 0.2) {
    *why = "collision_margin_m must be in 0..0.2 m";
    return false;
  }
  if (!std::isfinite(survey_weight) || survey_weight < 0.0 || survey_weight > 1000.0 || !std::isfinite(survey_done) ||
      survey_done < 0.0 || survey_done > 1.0) {
    *why = "survey_weight must be in 0..1000 (0: no survey) and survey_done in 0..1";
    return false;
  }
  if (cluster_azimuth_step_deg < 1 || cluster_azimuth_step_deg > 180 || cluster_elevation_steps < 1 ||
      object_samples < 0 || min_candidates < 0 || random_views < 1 || restart_after_lost < 0 ||
      relocalise_keyframes < 1) {
    *why = "candidate counts out of range (cluster_azimuth_step_deg 1..180, cluster_elevation_steps >= 1, "
           "object_samples >= 0, min_candidates >= 0, random_views >= 1, restart_after_lost >= 0, "
           "relocalise_keyframes >= 1)";
    return false;
  }
  return true;
}

struct ExplorationSession::Loop {
  hw::FrameSource& camera;
  hw::Arm& robot;
  hw::DetectionSource& detections;
  const Workspace ws;
  const ExplorationOptions cfg;
  const Evaluation* evaluation;
  const arm::ArmModel& model;
  arm::ArmCollision collision;
  arm::InverseKinematics ik;
  TrackedPoses poses;
  MapBuilder run;
  slam::completeness::CompletenessMap grids;
  slam::DeskOccupancy seen;  // what depth showed on the desk: the obstacles the map does not explain
  slam::nbv::VolumeHistory volumes;
  slam::nbv::DeskSurvey survey;  // object, survey_weight > 0: where an object not found yet may hide
  std::unique_ptr<slam::nbv::Strategy> strategy;
  std::vector<Isometry3> init;
  ExploreResult result;
  std::function<void(const std::string&)> progress;
  enum class Phase { kInit, kNbv, kDone } phase = Phase::kInit;
  size_t init_index = 0;
  int nbv_step = 0;
  bool started = false;  // frames are captured along the paths after the first view
  bool camera_stopped = false;  // the camera gave its last frame
  double ba_s = 0.0;
  double frame_s = 0.0, track_s = 0.0, detect_s = 0.0, grid_s = 0.0, candidate_s = 0.0, plan_s = 0.0,
         strategy_s = 0.0, evaluation_s = 0.0, history_s = 0.0;
  int history_scores = 0;  // evaluations of the map for the object history
  std::vector<double> pose_sq_errors;

  static TrackedPoseOptions pose_options(const ExplorationOptions& c) {
    TrackedPoseOptions t;
    t.tracker.seed = c.seed;
    t.tracker.relocalise.max_keyframes = c.relocalise_keyframes;  // a lost frame costs a brute-force match per keyframe
    t.restart_after_lost = c.restart_after_lost;
    return t;
  }
  static MapBuilderOptions map_options(const ExplorationOptions& c) {
    MapBuilderOptions m;
    m.mapper.seed = c.seed;
    m.up_world = Eigen::Vector3d::UnitZ();  // the arm's base frame
    return m;
  }
  static slam::DeskOccupancyOptions occupancy_options(const Workspace& w) {
    slam::DeskOccupancyOptions o;
    o.min = w.min_corner() - Eigen::Vector2d::Constant(0.1);
    o.max = w.max_corner() + Eigen::Vector2d::Constant(0.1);
    return o;
  }
  static const ExplorationOptions& checked(const ExplorationOptions& c, const Workspace& w) {
    std::string why;
    if (!c.validate(&why) || !w.validate(&why)) throw std::invalid_argument("ExplorationSession: " + why);
    return c;
  }

  Loop(hw::FrameSource& cam, hw::Arm& a, hw::DetectionSource& det, slam::objects::ShapeTable shapes, Workspace w,
       const ExplorationOptions& c, const Evaluation* ev)
      : camera(cam),
        robot(a),
        detections(det),
        ws(std::move(w)),
        cfg(checked(c, ws)),
        evaluation(ev),
        model(a.model()),
        collision(model),
        ik(model),
        poses(pose_options(cfg)),
        run(std::move(shapes), map_options(cfg)),
        seen(occupancy_options(ws)),
        survey(ws.min_corner(), ws.max_corner(), ws.desk_height) {
    slam::nbv::StrategyOptions so;
    so.max_steps = cfg.steps;
    so.seed = cfg.seed;
    so.utility.occlusion_penalty = cfg.occlusion_penalty;
    so.utility.class_uncertainty = cfg.class_uncertainty;
    so.utility.max_steps = cfg.steps;
    so.desk_min = ws.min_corner();
    so.desk_max = ws.max_corner();
    so.desk_z = ws.desk_height;
    so.base_xy = base_xy();
    so.travel_scale_m = cfg.travel_scale_m;
    so.follow_leads = cfg.follow_leads;
    so.survey_weight = cfg.survey_weight;
    so.survey_done = cfg.survey_done;
    strategy = slam::nbv::make_strategy(cfg.strategy, so);
    if (!strategy) throw std::invalid_argument("strategy '" + cfg.strategy + "' is not available in this build");
    init = slam::nbv::init_views(ws.min_corner(), ws.max_corner(), ws.desk_height, base_xy());
    result.stop_reason = "step budget spent";
  }

  Eigen::Vector2d base_xy() const { return model.T_world_base().translation().head<2>(); }

  void say(const std::string& line) const {
    if (progress) progress(line);
  }

  double total_entropy() const {
    double h = 0.0;
    for (const auto& st : grids.stats()) h += st.entropy;
    return h;
  }

  // The collision scene a real robot has: the desk plane (the map's table at the desk's
  // centre once there is one), the map's objects and what depth showed on the desk that
  // no map object explains, with the safety margin.
  void update_collision_scene(const slam::ObjectMap& map) {
    double desk_z = ws.desk_height;
    std::vector<slam::DeskBox> unexplained;
    if (run.has_table() && std::abs(map.table.normal.z()) > 0.5) {
      const Eigen::Vector2d c = ws.desk_centre;
      desk_z = -(map.table.d + map.table.normal.x() * c.x() + map.table.normal.y() * c.y()) / map.table.normal.z();
      // A cell is the map's when its centre is within an object's footprint grown by the
      // margin and half a cell (points of a mapped object's sides fall just outside its fit).
      unexplained = seen.unexplained_boxes(map, cfg.collision_margin_m + 0.5 * slam::DeskOccupancyOptions{}.cell_m);
    }
    collision.set_scene(arm::collision_scene_from_map(map, desk_z, cfg.collision_margin_m, unexplained));
    if (!unexplained.empty())
      spdlog::debug("collision scene: {} map objects, {} unmapped boxes seen in depth", map.objects.size(),
                    unexplained.size());
    for (const auto& b : unexplained)
      spdlog::debug("  unmapped: centre ({:.3f}, {:.3f}), yaw {:.0f} deg, {:.3f} x {:.3f} x {:.3f} m, {} cells",
                    b.footprint.centre.x(), b.footprint.centre.y(), b.footprint.yaw * 57.2957795,
                    2 * b.footprint.half_extent.x(), 2 * b.footprint.half_extent.y(), b.top_z - b.bottom_z, b.cells);
  }

  // Takes, tracks and (keyframes and views) maps one frame at the arm's sample.
  void capture(const hw::ArmSample& s, bool is_view, ExploreView* view) {
    const auto t0 = Clock::now();
    hw::FrameRead read = checked_next(camera);
    frame_s += seconds_since(t0);
    if (read.kind == hw::FrameRead::Kind::kEnd) {
      // No more frames: the exploration ends after this move (blind, it could map nothing).
      camera_stopped = true;
      result.stop_reason = "the camera stopped: " + read.why;
      spdlog::error("the camera stopped: {}; the exploration ends", read.why);
      return;
    }
    if (!read.ok()) {
      ++result.bad_frames;
      spdlog::warn("frame {}: unusable: {}", read.index, read.why);
      return;
    }
    slam::RgbdFrame& fr = read.frame;
    if (!fr.prior) fr.prior = hw::arm_prior(robot, s);
    const auto t1 = Clock::now();
    const PoseEstimate pose = poses.estimate(fr);
    track_s += seconds_since(t1);
    if (pose.track) ba_s += 1e-3 * pose.track->ba_ms;
    ++result.frames;
    if (!pose.usable) {
      ++result.lost_frames;
      spdlog::warn("frame {}: {}: not mapped", fr.index, pose.why);
      return;
    }
    result.tracked.push_back({fr.timestamp, pose.T_world_camera});
    const std::optional<Isometry3> T_true = evaluation ? evaluation->truth_T_world_camera(fr) : std::nullopt;
    if (T_true) result.truth.push_back({fr.timestamp, *T_true});
    if (view) {
      view->T_tracked = pose.T_world_camera;
      view->T_true = T_true;
    }
    if (!pose.keyframe && !is_view) return;
    if (T_true) pose_sq_errors.push_back((pose.T_world_camera.translation() - T_true->translation()).squaredNorm());
    const auto t2 = Clock::now();
    std::vector<std::string> warnings;
    detections.detect(fr, &warnings);
    for (const auto& w : warnings) spdlog::warn("{}", w);
    detect_s += seconds_since(t2);
    if (!run.add(fr, pose.T_world_camera, pose.line_segments())) return;
    ++result.mapped_frames;
    seen.add(fr, pose.T_world_camera, run.mapper().table_plane());
    survey.add_frame(pose.T_world_camera, fr.K);
    const auto t3 = Clock::now();
    grids.update(run.mapper().map(), fr, pose.T_world_camera);
    grid_s += seconds_since(t3);
  }

  // Moves the arm to the view (IK from the current reading, a collision-checked joint
  // path), capturing frames on the way. False (and why) when it cannot.
  bool visit(const Isometry3& T_goal, ExploreView* view, std::string* why) {
    const auto t0 = Clock::now();
    const hw::ArmSample now = robot.read();
    const arm::JointVector& q_now = now.q;
    const arm::IkResult sol = ik.reach_camera_pose(T_goal, q_now);
    if (!sol.ok) {
      *why = "unreachable: " + sol.why;
      plan_s += seconds_since(t0);
      return false;
    }
    const auto coll = collision.check(sol.q);
    if (coll.collides) {
      *why = "the arm collides there: " + coll.str();
      plan_s += seconds_since(t0);
      return false;
    }
    const arm::PathResult path = arm::plan_joint_path(model, &collision, q_now, sol.q);
    plan_s += seconds_since(t0);
    if (!path.ok) {
      *why = "no free joint path: " + path.why;
      return false;
    }
    // Frames are spaced by the commanded camera motion (the planned path the controller
    // follows), which a real arm knows as well as a simulated one (else its reading).
    const auto commanded = [&](const hw::ArmSample& s) -> const arm::JointVector& {
      return s.q_commanded.size() == static_cast<Eigen::Index>(model.dof()) ? s.q_commanded : s.q;
    };
    const Isometry3 T_start = model.T_world_camera(commanded(now));
    Eigen::Vector3d last_pos = T_start.translation();
    Eigen::Vector3d last_frame_pos = last_pos;
    Eigen::Matrix3d last_frame_rot = T_start.rotation();
    double travel = 0.0;
    // Nothing is thrown through the arm's driver: an error while a frame is taken is kept
    // and thrown again once the arm has stopped.
    std::exception_ptr error;
    const auto on_sample = [&](const hw::ArmSample& s) {
      if (error) return;
      try {
        const Isometry3 T_cmd = model.T_world_camera(commanded(s));
        const Eigen::Vector3d p = T_cmd.translation();
        travel += (p - last_pos).norm();
        last_pos = p;
        if (s.stopped) return;             // the end: the view frame below
        if (!started || camera_stopped) return;  // from the folded home pose: the map starts at the first view
        const Eigen::Matrix3d R = T_cmd.rotation();
        const double turn = Eigen::AngleAxisd(last_frame_rot.transpose() * R).angle();
        if ((p - last_frame_pos).norm() >= cfg.frame_spacing_m || turn >= cfg.frame_turn_rad) {
          last_frame_pos = p;
          last_frame_rot = R;
          capture(s, false, nullptr);
        }
      } catch (...) {
        error = std::current_exception();
      }
    };
    const hw::ExecuteResult ex = robot.execute(path.path, on_sample, 0.02);
    if (error) std::rethrow_exception(error);
    if (!ex.ok) {
      *why = "the arm did not move: " + ex.why;
      return false;
    }
    if (evaluation) {
      const auto te = Clock::now();
      view->arm_hit = evaluation->arm_path_collision(path.path);
      evaluation_s += seconds_since(te);
      if (!view->arm_hit.empty()) {
        ++result.arm_hits;
        spdlog::warn("evaluation: on its way to view {} the arm hit the true scene: {}", result.views.size() + 1,
                     view->arm_hit);
      }
    }
    started = true;
    view->path_m = travel;
    result.path_m += travel;
    if (!camera_stopped) capture(robot.read(), true, view);  // the view itself, the arm at rest
    return true;
  }

  void after_view(ExploreView& v) {
    slam::ObjectMap map = run.map();
    volumes.add(map);
    ExploreStep st;
    st.step = v.step;
    st.kind = v.kind;
    st.objects = static_cast<int>(map.objects.size());
    st.entropy = total_entropy();
    st.utility = v.utility;
    result.steps.push_back(st);
    v.objects_after = st.objects;
    v.survey_left = survey.remaining();
    v.entropy_after = st.entropy;
    if (evaluation) {  // reads the map only: the exploration is the same without it
      const auto te = Clock::now();
      if (const auto scored = evaluation->score(map)) {
        const auto rows = object_history_rows(v.step, static_cast<int>(result.views.size()), *scored, map);
        result.object_history.insert(result.object_history.end(), rows.begin(), rows.end());
        ++history_scores;
      }
      history_s += seconds_since(te);
    }
    result.views.push_back(v);
  }

  // Candidate views of a random step: uniform points of the desk (inset 10 %), each seen
  // from one uniform position on its cap (radius, elevation, azimuth); reachable and free
  // ones kept until `random_views` (the strategy then takes them in a seeded random order).
  // The map is not consulted: the camera explores blind, as SPEC 5's baseline.
  std::vector<arm::CandidateView> random_candidates(int step) {
    const auto t0 = Clock::now();
    std::mt19937_64 rng(mix_seed(cfg.seed, 50000 + static_cast<uint64_t>(step)));
    const Eigen::Vector2d lo = ws.min_corner(), hi = ws.max_corner();
    const Eigen::Vector2d inset = 0.1 * (hi - lo);
    std::uniform_real_distribution<double> ux(lo.x() + inset.x(), hi.x() - inset.x()),
        uy(lo.y() + inset.y(), hi.y() - inset.y());
    std::vector<arm::CandidateView> all;
    const arm::JointVector q_now = robot.joints();
    for (int k = 0; k < 40 * cfg.random_views && static_cast<int>(all.size()) < cfg.random_views; ++k) {
      const double x = ux(rng), y = uy(rng);
      arm::ViewSamplingOptions ro;
      ro.random = true;
      ro.random_samples = 1;
      ro.seed = rng();
      auto v = arm::sample_candidate_views(ik, collision, {x, y, ws.desk_height}, q_now, ro);
      all.insert(all.end(), std::make_move_iterator(v.begin()), std::make_move_iterator(v.end()));
    }
    candidate_s += seconds_since(t0);
    spdlog::info("step {}: {} random views of the desk", step, all.size());
    return all;
  }

  // Candidate views of an object NBV step: a grid cap around the cluster centre, random
  // caps around each still-uncertain object and each open lead (the step's map and leads).
  std::vector<arm::CandidateView> candidates(int step, const slam::ObjectMap& map,
                                             const std::vector<slam::BorderLead>& leads) {
    if (cfg.strategy == "random") return random_candidates(step);
    const auto t0 = Clock::now();
    Eigen::Vector3d centre(ws.desk_centre.x(), ws.desk_centre.y(), ws.desk_height);
    if (!map.objects.empty()) {
      centre.setZero();
      for (const auto& o : map.objects) centre += o.centre;
      centre /= static_cast<double>(map.objects.size());
    }
    std::vector<arm::CandidateView> all;
    arm::ViewSamplingOptions grid;
    grid.azimuth_step_deg = cfg.cluster_azimuth_step_deg;
    grid.elevation_steps = cfg.cluster_elevation_steps;
    grid.elevation_min_deg = 35.0;
    grid.seed = mix_seed(cfg.seed, 100 + static_cast<uint64_t>(step));
    arm::CandidateStats cs;
    const arm::JointVector q_now = robot.joints();
    auto add = [&](const Eigen::Vector3d& target, const arm::ViewSamplingOptions& vo) {
      auto v = arm::sample_candidate_views(ik, collision, target, q_now, vo, &cs);
      all.insert(all.end(), std::make_move_iterator(v.begin()), std::make_move_iterator(v.end()));
    };
    // object_samples random views on the cap around a target, seeded by `key`.
    auto add_cap = [&](const Eigen::Vector3d& target, uint64_t key) {
      arm::ViewSamplingOptions ro;
      ro.random = true;
      ro.random_samples = cfg.object_samples;
      ro.seed = mix_seed(cfg.seed, key);
      add(target, ro);
    };
    add(centre, grid);
    int uncertain = 0;
    for (const auto& o : map.objects) {
      const auto st = grids.stats(o.id);
      slam::nbv::UtilityOptions uo;
      uo.class_uncertainty = cfg.class_uncertainty;
      if (st && slam::nbv::object_still_uncertain(*st, volumes, &o, uo) == 0) continue;
      ++uncertain;
      add_cap(o.centre, 1000 * static_cast<uint64_t>(step) + static_cast<uint64_t>(o.id));
    }
    for (const auto& l : leads)
      add_cap(l.centre, 900000 + 1000 * static_cast<uint64_t>(step) + static_cast<uint64_t>(l.id));
    // The least surveyed parts of the desk (the object strategy's survey).
    int survey_targets = 0;
    if (cfg.survey_weight > 0.0 && survey.remaining() > cfg.survey_done)
      for (const auto& t : survey.targets(kSurveyTargets))
        add_cap(t, 800000 + 1000 * static_cast<uint64_t>(step) + static_cast<uint64_t>(survey_targets++));
    for (int round = 0; round < 2 && static_cast<int>(all.size()) < cfg.min_candidates; ++round) {
      arm::ViewSamplingOptions ro;
      ro.random = true;
      ro.random_samples = 3 * (cfg.min_candidates - static_cast<int>(all.size())) + 20;
      ro.elevation_min_deg = 30.0;
      ro.seed = mix_seed(cfg.seed, 7000 + 10 * static_cast<uint64_t>(step) + static_cast<uint64_t>(round));
      add(centre, ro);
    }
    candidate_s += seconds_since(t0);
    spdlog::info("step {}: {} candidate views (cluster centre, {} uncertain objects, {} open leads, {} survey targets)",
                 step, all.size(), uncertain, leads.size(), survey_targets);
    return all;
  }

  void init_view(size_t i) {
    update_collision_scene(run.map());
    ExploreView v;
    v.step = 0;
    v.kind = "init";
    v.T_planned = init[i];
    std::string why;
    if (!visit(init[i], &v, &why)) {
      spdlog::warn("init view {}: skipped: {}", i + 1, why);
      return;
    }
    after_view(v);
    char line[160];
    std::snprintf(line, sizeof line, "init view %zu/%zu: %zu objects, entropy %.1f", i + 1, init.size(),
                  run.mapper().object_count(), result.steps.back().entropy);
    say(line);
  }

  // One NBV step; false when the strategy stops.
  bool nbv() {
    const int step = nbv_step++;
    slam::ObjectMap map = run.map();
    update_collision_scene(map);
    slam::nbv::StrategyContext ctx;
    ctx.step = step;
    ctx.map = &map;
    ctx.grids = &grids;
    ctx.volumes = &volumes;
    ctx.K = camera.intrinsics();
    if (cfg.survey_weight > 0.0) ctx.survey = &survey;
    std::vector<arm::CandidateView> cands;
    if (strategy->uses_candidates() && step < cfg.steps) {
      const std::vector<slam::BorderLead> leads =
          cfg.follow_leads ? run.mapper().border_leads() : std::vector<slam::BorderLead>{};
      cands = candidates(step + 1, map, leads);
      for (const auto& c : cands) ctx.candidates.push_back(c.T_world_camera);
      ctx.camera_position = model.T_world_camera(robot.joints()).translation();  // FK of a joint reading
      for (const auto& l : leads) ctx.leads.push_back({l.id, l.min, l.max});
    }
    const auto ts = Clock::now();
    const slam::nbv::StrategyStep proposal = strategy->propose(ctx);
    strategy_s += seconds_since(ts);
    if (proposal.stop) {
      result.stop_reason = proposal.why;
      spdlog::info("exploration stops after {} NBV steps: {}", step, proposal.why);
      return false;
    }
    ExploreView v;
    v.step = step + 1;
    v.kind = cfg.strategy;
    v.candidates = static_cast<int>(ctx.candidates.size());
    bool moved = false;
    for (const auto& p : proposal.ranked) {
      std::string why;
      ExploreView tryv = v;
      tryv.T_planned = p.T_world_camera;
      tryv.utility = p.utility;
      tryv.rank_score = p.rank_score;
      tryv.survey_gain = p.survey_gain;
      tryv.leads = p.leads;
      tryv.objects = p.objects;
      if (visit(p.T_world_camera, &tryv, &why)) {
        v = std::move(tryv);
        moved = true;
        break;
      }
      ++v.skipped;
      spdlog::info("step {}: view skipped: {}; trying the next best", step + 1, why);
    }
    if (!moved) {
      spdlog::warn("step {}: no proposed view could be reached", step + 1);
      ExploreStep st;
      st.step = step + 1;
      st.kind = cfg.strategy;
      st.objects = static_cast<int>(run.mapper().object_count());
      st.entropy = total_entropy();
      result.steps.push_back(st);
      return true;
    }
    after_view(v);
    char line[200];
    std::snprintf(line, sizeof line, "step %d/%d (%s): %zu objects, entropy %.1f, utility %.2f, %d candidates, %.2f m",
                  step + 1, cfg.steps, cfg.strategy.c_str(), run.mapper().object_count(), result.steps.back().entropy,
                  v.utility, v.candidates, v.path_m);
    say(line);
    return true;
  }

  void finish() {
    result.map = run.map();
    grids.annotate(result.map);
    result.last_frame = run.last_frame();
    result.last_pose = run.last_pose();
    result.tracker_restarts = poses.restarts();
    double s = 0.0;
    for (double e : pose_sq_errors) s += e;
    result.tracked_position_rms_m = pose_sq_errors.empty() ? 0.0 : std::sqrt(s / pose_sq_errors.size());
    result.timings_s = run.timings_s();
    result.timings_s.insert(result.timings_s.end(), {{"frames", frame_s},
                                                     {"tracking", track_s},
                                                     {"tracking_local_ba", ba_s},
                                                     {"detections", detect_s},
                                                     {"completeness", grid_s},
                                                     {"candidates", candidate_s},
                                                     {"planning", plan_s},
                                                     {"strategy", strategy_s},
                                                     {"evaluation", evaluation_s},
                                                     {"object_history", history_s}});
    if (history_scores > 0)
      spdlog::info("object history: {} evaluations of the map, {:.2f} ms each", history_scores,
                   1e3 * history_s / history_scores);
    phase = Phase::kDone;
  }

  bool step() {
    if (phase == Phase::kDone) return false;
    if (camera_stopped) {
      finish();
      return false;
    }
    if (phase == Phase::kInit) {
      if (init_index < init.size()) {
        init_view(init_index++);
        if (init_index == init.size()) phase = Phase::kNbv;
        return true;
      }
      phase = Phase::kNbv;
    }
    if (nbv()) return true;
    finish();
    return false;
  }
};

ExplorationSession::ExplorationSession(hw::FrameSource& camera, hw::Arm& arm, hw::DetectionSource& detections,
                                       slam::objects::ShapeTable shapes, Workspace workspace,
                                       ExplorationOptions options, const Evaluation* evaluation)
    : loop_(std::make_unique<Loop>(camera, arm, detections, std::move(shapes), std::move(workspace), options,
                                   evaluation)) {}

ExplorationSession::~ExplorationSession() = default;

Result<std::unique_ptr<ExplorationSession>> ExplorationSession::create(
    hw::FrameSource& camera, hw::Arm& arm, hw::DetectionSource& detections, slam::objects::ShapeTable shapes,
    Workspace workspace, ExplorationOptions options, const Evaluation* evaluation) {
  std::string why;
  if (!options.validate(&why)) return Status::bad_input("exploration options: " + why);
  if (!workspace.validate(&why)) return Status::bad_input(why);
  try {
    return std::make_unique<ExplorationSession>(camera, arm, detections, std::move(shapes), std::move(workspace),
                                                std::move(options), evaluation);
  } catch (const std::exception& e) {
    return Status::failure(std::string("the exploration could not start: ") + e.what());
  }
}

void ExplorationSession::set_progress(std::function<void(const std::string&)> progress) {
  loop_->progress = std::move(progress);
}

bool ExplorationSession::step() { return loop_->step(); }

const ExploreResult& ExplorationSession::run() {
  while (loop_->step()) {
  }
  return loop_->result;
}

const ExploreResult& ExplorationSession::result() const { return loop_->result; }
ExploreResult ExplorationSession::take_result() {
  if (!done()) run();
  return std::move(loop_->result);
}
slam::ObjectMap ExplorationSession::map() const { return loop_->run.map(); }
MapBuilder& ExplorationSession::map_builder() { return loop_->run; }
bool ExplorationSession::done() const { return loop_->phase == Loop::Phase::kDone; }

}  // namespace activemap::pipeline
