#pragma once
// The closed exploration loop of `activemap explore` (SPEC 4-5, DESIGN "data flow"):
//   the simulated arm moves along a collision-checked joint path to each chosen view;
//   frames are rendered along the way (every `frame_spacing_m` of camera travel, plus the
//   view itself), each with the FK prior of the noisy joint readings, and tracked; the
//   tracked pose is the only pose the map sees. The mapper runs on tracker keyframes and
//   on every view frame; the completeness grids are updated after each mapped frame; the
//   volume history after each view. Views: the four init views, then one view per NBV
//   step chosen by the strategy from the step's candidates (sample_candidate_views around
//   the object cluster centre and around every still-uncertain object); a view the arm
//   cannot reach by a free path is skipped (logged) for the strategy's next best.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "activemap/hw/sim/scene.hpp"
#include "activemap/slam/eval/object_metrics.hpp"
#include "activemap/slam/eval/trajectory_metrics.hpp"
#include "activemap/slam/map/object_map.hpp"
#include "activemap/slam/nbv/view_utility.hpp"

namespace activemap::app {

struct ExploreConfig {
  std::string strategy = "object";
  uint64_t seed = 1;                 // strategy, tracker, mapper, arm encoders, candidates
  std::optional<uint64_t> noise_seed;  // sensor and detector (default: the scene's)
  int steps = 10;                    // NBV step budget after the init views
  bool noise = true;
  double frame_spacing_m = 0.035;    // a frame every this much camera travel on a path ...
  double frame_turn_rad = 0.07;      // ... or this much camera rotation (4 deg)
  bool occlusion_penalty = false;    // the (1 - R_IoU)-weighted utility
  // Candidates per step: a grid cap around the cluster centre, random caps around each
  // still-uncertain object.
  int cluster_azimuth_step_deg = 24;
  int cluster_elevation_steps = 5;
  int object_samples = 30;
  int min_candidates = 100;          // fewer: more random samples around the cluster centre (2 rounds at most)
  // object: rank candidates by f exp(-travel / travel_scale_m) (beyond the paper; 0: by f).
  double travel_scale_m = 0.3;
  // object: follow leads (beyond SPEC 4 and the paper; --leads): detections cut by the image border that
  // started no object (slam/mapping/border_leads.hpp) get candidate views around them,
  // and views that take them in whole come first (slam/nbv/strategy.hpp).
  bool follow_leads = false;
  // random: views kept per step (each around a uniform random point of the desk, from a
  // uniform cap position); the map is not consulted.
  int random_views = 8;
};

struct ExploreView {
  int step = 0;                       // 0: init views; 1..steps: NBV steps
  std::string kind;                   // "init" or the strategy
  slam::Isometry3 T_planned = slam::Isometry3::Identity();   // the chosen camera pose
  slam::Isometry3 T_tracked = slam::Isometry3::Identity();   // tracked at the view frame
  slam::Isometry3 T_true = slam::Isometry3::Identity();      // where the camera truly was
  double utility = 0.0;
  double rank_score = 0.0;            // what the strategy ranked by (f, or f discounted by travel)
  std::vector<int> leads;             // object: the open leads the view takes in (ids)
  int candidates = 0;                 // candidates the strategy saw
  int skipped = 0;                    // better-ranked views skipped (unreachable / blocked)
  double path_m = 0.0;                // camera travel to this view
  int objects_after = 0;              // map objects after the view
  double entropy_after = 0.0;         // total entropy after the view, nats
  std::vector<slam::nbv::ObjectViewFeatures> objects;
};

struct ExploreStep {                  // after each view
  int step = 0;
  std::string kind;
  int objects = 0;
  double entropy = 0.0;               // sum of H_obj over the objects, nats
  double utility = 0.0;
};

struct ExploreResult {
  slam::ObjectMap map;
  std::vector<ExploreView> views;
  std::vector<ExploreStep> steps;
  std::vector<slam::eval::StampedPose> tracked, truth;  // every frame
  double path_m = 0.0;                // camera path length (true), m
  int frames = 0, mapped_frames = 0, lost_frames = 0;
  int tracker_restarts = 0;           // the tracker lost for 2 frames in a row: a fresh map from the FK prior
  std::string stop_reason;
  double tracked_position_rms_m = 0.0;
  slam::RgbdFrame last_frame;         // for the overlay
  slam::Isometry3 last_pose = slam::Isometry3::Identity();
  std::vector<std::pair<std::string, double>> timings_s;
};

// Throws std::runtime_error (bad strategy, no arm), render::RenderError (no GL).
ExploreResult run_exploration(const hw::sim::Scene& scene, const ExploreConfig& config);

}  // namespace activemap::app
