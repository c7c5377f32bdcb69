#include "explore_session.hpp"

#include <spdlog/spdlog.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <stdexcept>

#include "activemap/hw/arm/candidate_views.hpp"
#include "activemap/hw/arm/joint_path.hpp"
#include "activemap/hw/arm/scene_arm.hpp"
#include "activemap/hw/asset_paths.hpp"
#include "activemap/hw/replay/sim_sequence.hpp"
#include "activemap/hw/sim/sim_camera.hpp"
#include "activemap/slam/completeness/completeness_map.hpp"
#include "activemap/slam/mapping/border_leads.hpp"
#include "activemap/slam/nbv/init_views.hpp"
#include "activemap/slam/nbv/strategy.hpp"
#include "activemap/slam/objects/shape_table.hpp"
#include "activemap/slam/tracking/tracker.hpp"
#include "map_session.hpp"


namespace activemap::app {

namespace {
using slam::Isometry3;
namespace arm = hw::arm;

struct Loop {
  const hw::sim::Scene& scene;
  const ExploreConfig& cfg;
  arm::ArmModel model;
  arm::ArmCollision collision;
  arm::InverseKinematics ik;
  std::unique_ptr<hw::SimArm> sim_arm;
  hw::sim::SimCamera camera;
  std::unique_ptr<slam::tracking::Tracker> tracker;
  MapRun run;
  slam::completeness::CompletenessMap grids;
  slam::nbv::VolumeHistory volumes;
  ExploreResult result;
  uint64_t frame_index = 0;
  static constexpr int kLostBeforeRestart = 2;
  int lost_in_a_row = 0;
  int keyframes = 0;
  bool started = false;  // frames are captured along the paths after the first view
  double ba_s = 0.0;
  double render_s = 0.0, track_s = 0.0, grid_s = 0.0, candidate_s = 0.0, plan_s = 0.0, strategy_s = 0.0;
  std::vector<double> pose_sq_errors;

  static hw::sim::SimCameraOptions camera_options(const ExploreConfig& c) {
    hw::sim::SimCameraOptions co;
    co.sensor_noise = c.noise;
    co.detector_noise = c.noise;
    co.seed = c.noise_seed;
    return co;
  }
  static slam::tracking::TrackerOptions tracker_options(const ExploreConfig& c) {
    slam::tracking::TrackerOptions to;
    to.seed = c.seed;
    to.relocalise.max_keyframes = 10;  // a lost frame costs a brute-force match per keyframe
    return to;
  }
  static slam::ObjectMapper make_mapper(const ExploreConfig& c) {
    std::string err;
    const auto shapes = slam::objects::ShapeTable::load((hw::asset_root() / "shapes.yaml").string(), &err);
    if (!shapes) throw std::runtime_error(err);
    slam::ObjectMapperOptions m;
    m.seed = c.seed;
    return slam::ObjectMapper(*shapes, m);
  }

  Loop(const hw::sim::Scene& s, const ExploreConfig& c)
      : scene(s),
        cfg(c),
        model(arm::load_arm_model(s.arm)),
        collision(model),
        ik(model),
        camera(s, camera_options(c)),
        tracker(std::make_unique<slam::tracking::Tracker>(tracker_options(c))),
        run(make_mapper(c)) {
    collision.set_scene(arm::collision_scene(s));
    sim_arm = std::make_unique<hw::SimArm>(model, model.home(), s.arm.encoder_noise_rad,
                                           hw::sim::mix_seed(s.arm.seed, c.seed));
  }

  double total_entropy() const {
    double h = 0.0;
    for (const auto& st : grids.stats()) h += st.entropy;
    return h;
  }

  // Renders, tracks and (keyframes and views) maps one frame at the arm's sample.
  void capture(const hw::ArmSample& s, bool is_view, ExploreView* view) {
    const auto t0 = Clock::now();
    const Isometry3 T_true = s.T_world_camera_true.value_or(s.T_world_camera);
    hw::sim::SimFrame f = camera.capture(T_true, frame_index, s.t_s);
    render_s += seconds_since(t0);
    slam::RgbdFrame fr;
    fr.timestamp = s.t_s;
    fr.index = frame_index++;
    fr.bgr = f.bgr;
    fr.depth = f.depth;
    fr.K = f.K;
    fr.detections = std::move(f.detections);
    slam::OdometryPrior prior;
    prior.T_world_camera = s.T_world_camera;
    prior.covariance = hw::replay::fk_prior_covariance(model, s.q, std::max(scene.arm.encoder_noise_rad, 1e-6));
    fr.prior = prior;
    const auto t1 = Clock::now();
    if (lost_in_a_row >= kLostBeforeRestart) {
      // Lost for good: a fresh map from this frame, anchored at the arm's FK prior (the
      // world frame stays the arm base frame).
      spdlog::warn("frame {}: tracking lost for {} frames: restarting the tracker from the arm's prior", fr.index,
                   lost_in_a_row);
      tracker = std::make_unique<slam::tracking::Tracker>(tracker_options(cfg));
      lost_in_a_row = 0;
      ++result.tracker_restarts;
    }
    const auto r = tracker->track(fr);
    track_s += seconds_since(t1);
    ba_s += 1e-3 * r.ba_ms;
    keyframes += r.keyframe ? 1 : 0;
    spdlog::debug("frame {}: tracking {}, {} features, {} inliers, {:.1f} ms, BA {:.1f} ms{}", fr.index,
                  slam::tracking::state_name(r.state), r.features, r.inliers, r.track_ms, r.ba_ms,
                  r.keyframe ? ", keyframe" : "");
    ++result.frames;
    using slam::tracking::TrackingState;
    lost_in_a_row = (r.state == TrackingState::kLost || r.state == TrackingState::kLostPrior) ? lost_in_a_row + 1 : 0;
    if (r.state == TrackingState::kLost || r.state == TrackingState::kSkipped) {
      ++result.lost_frames;
      spdlog::warn("frame {}: tracking {}{}{}: not mapped", fr.index, slam::tracking::state_name(r.state),
                   r.note.empty() ? "" : ": ", r.note);
      return;
    }
    result.tracked.push_back({fr.timestamp, r.T_world_camera});
    result.truth.push_back({fr.timestamp, T_true});
    if (view) {
      view->T_tracked = r.T_world_camera;
      view->T_true = T_true;
    }
    if (!r.keyframe && !is_view) return;
    pose_sq_errors.push_back((r.T_world_camera.translation() - T_true.translation()).squaredNorm());
    if (!run.add(fr, r.T_world_camera, &tracker->last_features().lines)) return;
    ++result.mapped_frames;
    const auto t2 = Clock::now();
    grids.update(run.mapper.map(), fr, r.T_world_camera);
    grid_s += seconds_since(t2);
  }

  // Moves the arm to the view (IK from the current reading, a collision-checked joint
  // path), capturing frames on the way. False (and why) when it cannot.
  bool visit(const Isometry3& T_goal, ExploreView* view, std::string* why) {
    const auto t0 = Clock::now();
    const arm::JointVector q_now = sim_arm->joints();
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
    const double t_end = sim_arm->time_s() + path.path.duration_s();
    Eigen::Vector3d last_pos = sim_arm->true_T_world_camera().translation();
    Eigen::Vector3d last_frame_pos = last_pos;
    Eigen::Matrix3d last_frame_rot = sim_arm->true_T_world_camera().rotation();
    double travel = 0.0;
    const auto on_sample = [&](const hw::ArmSample& s) {
      const Eigen::Vector3d p = s.T_world_camera_true->translation();
      travel += (p - last_pos).norm();
      last_pos = p;
      if (s.t_s >= t_end - 1e-9) return;  // the end: the view frame below
      if (!started) return;                // from the folded home pose: the map starts at the first view
      const Eigen::Matrix3d R = s.T_world_camera_true->rotation();
      const double turn = Eigen::AngleAxisd(last_frame_rot.transpose() * R).angle();
      if ((p - last_frame_pos).norm() >= cfg.frame_spacing_m || turn >= cfg.frame_turn_rad) {
        last_frame_pos = p;
        last_frame_rot = R;
        capture(s, false, nullptr);
      }
    };
    const hw::ExecuteResult ex = sim_arm->execute(path.path, on_sample, 0.02);
    if (!ex.ok) {
      *why = "the arm did not move: " + ex.why;
      return false;
    }
    started = true;
    view->path_m = travel;
    result.path_m += travel;
    capture(sim_arm->read(), true, view);  // the view itself, the arm at rest
    return true;
  }

  void after_view(ExploreView& v) {
    slam::ObjectMap map = run.mapper.map();
    volumes.add(map);
    ExploreStep st;
    st.step = v.step;
    st.kind = v.kind;
    st.objects = static_cast<int>(map.objects.size());
    st.entropy = total_entropy();
    st.utility = v.utility;
    result.steps.push_back(st);
    v.objects_after = st.objects;
    v.entropy_after = st.entropy;
    result.views.push_back(v);
  }

  // Candidate views of a random step: uniform points of the desk (inset 10 %), each seen
  // from one uniform position on its cap (radius, elevation, azimuth); reachable and free
  // ones kept until `random_views` (the strategy then takes them in a seeded random order).
  // The map is not consulted: the camera explores blind, as SPEC 5's baseline.
  std::vector<arm::CandidateView> random_candidates(int step) {
    const auto t0 = Clock::now();
    std::mt19937_64 rng(hw::sim::mix_seed(cfg.seed, 50000 + static_cast<uint64_t>(step)));
    const Eigen::Vector2d lo = scene.desk.min_corner(), hi = scene.desk.max_corner();
    const Eigen::Vector2d inset = 0.1 * (hi - lo);
    std::uniform_real_distribution<double> ux(lo.x() + inset.x(), hi.x() - inset.x()),
        uy(lo.y() + inset.y(), hi.y() - inset.y());
    std::vector<arm::CandidateView> all;
    const arm::JointVector q_now = sim_arm->joints();
    for (int k = 0; k < 40 * cfg.random_views && static_cast<int>(all.size()) < cfg.random_views; ++k) {
      const double x = ux(rng), y = uy(rng);
      arm::ViewSamplingOptions ro;
      ro.random = true;
      ro.random_samples = 1;
      ro.seed = rng();
      auto v = arm::sample_candidate_views(ik, collision, {x, y, scene.desk.height}, q_now, ro);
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
    Eigen::Vector3d centre(scene.desk.centre.x(), scene.desk.centre.y(), scene.desk.height);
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
    grid.seed = hw::sim::mix_seed(cfg.seed, 100 + static_cast<uint64_t>(step));
    arm::CandidateStats cs;
    const arm::JointVector q_now = sim_arm->joints();
    auto add = [&](const Eigen::Vector3d& target, const arm::ViewSamplingOptions& vo) {
      auto v = arm::sample_candidate_views(ik, collision, target, q_now, vo, &cs);
      all.insert(all.end(), std::make_move_iterator(v.begin()), std::make_move_iterator(v.end()));
    };
    // object_samples random views on the cap around a target, seeded by `key`.
    auto add_cap = [&](const Eigen::Vector3d& target, uint64_t key) {
      arm::ViewSamplingOptions ro;
      ro.random = true;
      ro.random_samples = cfg.object_samples;
      ro.seed = hw::sim::mix_seed(cfg.seed, key);
      add(target, ro);
    };
    add(centre, grid);
    int uncertain = 0;
    for (const auto& o : map.objects) {
      const auto st = grids.stats(o.id);
      if (st && slam::nbv::object_still_uncertain(*st, volumes) == 0) continue;
      ++uncertain;
      add_cap(o.centre, 1000 * static_cast<uint64_t>(step) + static_cast<uint64_t>(o.id));
    }
    for (const auto& l : leads)
      add_cap(l.centre, 900000 + 1000 * static_cast<uint64_t>(step) + static_cast<uint64_t>(l.id));
    for (int round = 0; round < 2 && static_cast<int>(all.size()) < cfg.min_candidates; ++round) {
      arm::ViewSamplingOptions ro;
      ro.random = true;
      ro.random_samples = 3 * (cfg.min_candidates - static_cast<int>(all.size())) + 20;
      ro.elevation_min_deg = 30.0;
      ro.seed = hw::sim::mix_seed(cfg.seed, 7000 + 10 * static_cast<uint64_t>(step) + static_cast<uint64_t>(round));
      add(centre, ro);
    }
    candidate_s += seconds_since(t0);
    spdlog::info("step {}: {} candidate views (cluster centre, {} uncertain objects, {} open leads)", step, all.size(),
                 uncertain, leads.size());
    return all;
  }

  void explore() {
    const Eigen::Vector2d base_xy = scene.arm.T_world_base.translation().head<2>();
    // The init views.
    const auto init = slam::nbv::init_views(scene.desk.min_corner(), scene.desk.max_corner(), scene.desk.height,
                                            base_xy);
    for (size_t i = 0; i < init.size(); ++i) {
      ExploreView v;
      v.step = 0;
      v.kind = "init";
      v.T_planned = init[i];
      std::string why;
      if (!visit(init[i], &v, &why)) {
        spdlog::warn("init view {}: skipped: {}", i + 1, why);
        continue;
      }
      after_view(v);
      std::fprintf(stderr, "init view %zu/%zu: %zu objects, entropy %.1f\n", i + 1, init.size(),
                   run.mapper.object_count(), result.steps.back().entropy);
    }
    // NBV steps.
    slam::nbv::StrategyOptions so;
    so.max_steps = cfg.steps;
    so.seed = cfg.seed;
    so.utility.occlusion_penalty = cfg.occlusion_penalty;
    so.utility.max_steps = cfg.steps;
    so.desk_min = scene.desk.min_corner();
    so.desk_max = scene.desk.max_corner();
    so.desk_z = scene.desk.height;
    so.base_xy = base_xy;
    so.travel_scale_m = cfg.travel_scale_m;
    so.follow_leads = cfg.follow_leads;
    auto strategy = slam::nbv::make_strategy(cfg.strategy, so);
    if (!strategy) throw std::runtime_error("strategy '" + cfg.strategy + "' is not available in this build");
    result.stop_reason = "step budget spent";
    for (int step = 0;; ++step) {
      slam::ObjectMap map = run.mapper.map();
      slam::nbv::StrategyContext ctx;
      ctx.step = step;
      ctx.map = &map;
      ctx.grids = &grids;
      ctx.volumes = &volumes;
      ctx.K = scene.camera.intrinsics;
      std::vector<arm::CandidateView> cands;
      if (strategy->uses_candidates() && step < cfg.steps) {
        const std::vector<slam::BorderLead> leads =
            cfg.follow_leads ? run.mapper.border_leads() : std::vector<slam::BorderLead>{};
        cands = candidates(step + 1, map, leads);
        for (const auto& c : cands) ctx.candidates.push_back(c.T_world_camera);
        ctx.camera_position = model.T_world_camera(sim_arm->joints()).translation();  // FK of a joint reading
        for (const auto& l : leads) ctx.leads.push_back({l.id, l.min, l.max});
      }
      const auto ts = Clock::now();
      const slam::nbv::StrategyStep proposal = strategy->propose(ctx);
      strategy_s += seconds_since(ts);
      if (proposal.stop) {
        result.stop_reason = proposal.why;
        spdlog::info("exploration stops after {} NBV steps: {}", step, proposal.why);
        break;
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
        st.objects = static_cast<int>(run.mapper.object_count());
        st.entropy = total_entropy();
        result.steps.push_back(st);
        continue;
      }
      after_view(v);
      std::fprintf(stderr, "step %d/%d (%s): %zu objects, entropy %.1f, utility %.2f, %d candidates, %.2f m\n",
                   step + 1, cfg.steps, cfg.strategy.c_str(), run.mapper.object_count(), result.steps.back().entropy,
                   v.utility, v.candidates, v.path_m);
    }
    result.map = run.mapper.map();
    grids.annotate(result.map);
    result.last_frame = run.last_frame;
    result.last_pose = run.last_pose;
    double s = 0.0;
    for (double e : pose_sq_errors) s += e;
    result.tracked_position_rms_m = pose_sq_errors.empty() ? 0.0 : std::sqrt(s / pose_sq_errors.size());
    result.timings_s = run.timings_s();
    result.timings_s.insert(result.timings_s.end(), {{"render", render_s},
                                                     {"tracking", track_s},
                                                     {"tracking_local_ba", ba_s},
                                                     {"completeness", grid_s},
                                                     {"candidates", candidate_s},
                                                     {"planning", plan_s},
                                                     {"strategy", strategy_s}});
  }
};
}  // namespace

ExploreResult run_exploration(const hw::sim::Scene& scene, const ExploreConfig& config) {
  auto loop = std::make_unique<Loop>(scene, config);
  loop->explore();
  return std::move(loop->result);
}

}  // namespace activemap::app
