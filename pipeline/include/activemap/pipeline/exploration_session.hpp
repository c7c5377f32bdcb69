#pragma once
// pipeline::ExplorationSession: the closed exploration loop (SPEC 4-5, `activemap explore`).
// The arm moves along a collision-checked joint path to each chosen view; the camera's
// frames on the way (every frame_spacing_m of commanded camera travel or frame_turn_rad of
// turn, plus the view itself) get the arm's FK prior and are tracked; the tracked pose is
// the only pose the map sees. The mapper runs on tracker keyframes and on every view frame,
// the completeness grids after each mapped frame, the volume history after each view.
// Views: the four init views over the workspace's desk, then one view per NBV step chosen
// by the strategy from the step's candidates (sample_candidate_views around the object
// cluster centre, around every still-uncertain object and, with follow_leads, every open
// lead); a view the arm cannot reach by a free path is skipped (logged) for the next best.
// The arm's collision scene is what a real robot knows: the desk plane (the map's table
// once it has one), the map's objects, and what depth saw on the desk that no map object
// explains (slam/map/desk_occupancy.hpp), grown by collision_margin_m, renewed before every
// move. A camera that stops (FrameRead::Kind::kEnd) ends the exploration after the move in
// progress. Truth enters only through the optional Evaluation, for scores (the final map's
// and, after every view, each true object's IoU: ExploreResult::object_history).
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "activemap/hw/arm.hpp"
#include "activemap/hw/detection_source.hpp"
#include "activemap/hw/frame_source.hpp"
#include "activemap/pipeline/evaluation.hpp"
#include "activemap/pipeline/map_builder.hpp"
#include "activemap/pipeline/object_history.hpp"
#include "activemap/slam/eval/trajectory_metrics.hpp"
#include "activemap/slam/map/object_map.hpp"
#include "activemap/slam/nbv/view_utility.hpp"
#include "activemap/slam/objects/shape_table.hpp"
#include "activemap/slam/status.hpp"

namespace activemap::pipeline {

// The desk the arm works on, in the world (arm base) frame, as its user measures it: the
// init views look at its quarters, the random baseline samples it, and it is the arm's
// floor until the map has a table plane.
struct Workspace {
  Eigen::Vector2d desk_centre{0.4, 0.0};  // centre of the desk top, world x-y, m
  Eigen::Vector2d desk_size{0.6, 0.8};    // full extent along world x and y, m
  double desk_height = 0.0;               // z of the desk top, m
  Eigen::Vector2d min_corner() const { return desk_centre - 0.5 * desk_size; }
  Eigen::Vector2d max_corner() const { return desk_centre + 0.5 * desk_size; }
  bool validate(std::string* why) const;
};

struct ExplorationOptions {
  std::string strategy = "object";   // init | random | coverage | object
  uint64_t seed = 1;                 // strategy, tracker, mapper, candidates
  int steps = 10;                    // NBV step budget after the init views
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
  // object: follow leads (beyond SPEC 4 and the paper; --leads): detections cut by the image
  // border that started no object (slam/mapping/border_leads.hpp) get candidate views around
  // them, and views that take them in whole come first (slam/nbv/strategy.hpp).
  bool follow_leads = false;
  // object: an object's class is uncertain while its detections disagree or are few
  // (beyond the paper; --class-uncertainty, slam/nbv/view_utility.hpp): views of it gain
  // H_c and the stop rule waits for p_c >= 0.8.
  bool class_uncertainty = false;
  // object: survey the desk for objects the map does not hold yet (beyond the paper;
  // --survey, slam/nbv/desk_survey.hpp): views rank by f + survey_weight ln 2 g, g the desk
  // cells a view would newly rule out, candidates also around the least surveyed parts, and
  // the stop rule waits until at most survey_done of the desk is left. 0: off.
  double survey_weight = 0.0;
  double survey_done = 0.1;
  // random: views kept per step (each around a uniform random point of the desk, from a
  // uniform cap position); the map is not consulted.
  int random_views = 8;
  double collision_margin_m = 0.02;  // map objects grow by this in the arm's collision scene, m
  int restart_after_lost = 2;        // the tracker restarts from the arm's prior after this many lost frames
  int relocalise_keyframes = 10;     // keyframes a lost frame is matched against (brute force each)
  bool validate(std::string* why) const;
};

struct ExploreView {
  int step = 0;                       // 0: init views; 1..steps: NBV steps
  std::string kind;                   // "init" or the strategy
  slam::Isometry3 T_planned = slam::Isometry3::Identity();   // the chosen camera pose
  slam::Isometry3 T_tracked = slam::Isometry3::Identity();   // tracked at the view frame
  std::optional<slam::Isometry3> T_true;                     // evaluation: where the camera truly was
  double utility = 0.0;
  double rank_score = 0.0;            // what the strategy ranked by (f, or f discounted by travel)
  double survey_gain = 0.0;           // object with the survey: expected desk cells the view rules out
  double survey_left = 1.0;           // object with the survey: the desk's mean m after the view
  std::vector<int> leads;             // object: the open leads the view takes in (ids)
  int candidates = 0;                 // candidates the strategy saw
  int skipped = 0;                    // better-ranked views skipped (unreachable / blocked)
  double path_m = 0.0;                // commanded camera travel to this view
  int objects_after = 0;              // map objects after the view
  double entropy_after = 0.0;         // total entropy after the view, nats
  std::string arm_hit;                // evaluation: what the arm truly hit on the way ("": nothing)
  std::vector<slam::nbv::ObjectViewFeatures> objects;
};

struct ExploreStep {                  // after each view (or a step without one)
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
  std::vector<slam::eval::StampedPose> tracked;  // every tracked frame
  std::vector<slam::eval::StampedPose> truth;    // evaluation: the same frames' true poses
  double path_m = 0.0;                // commanded camera path length, m
  int frames = 0, mapped_frames = 0, lost_frames = 0, bad_frames = 0;
  int tracker_restarts = 0;           // the tracker lost for restart_after_lost frames: a fresh map from the FK prior
  int arm_hits = 0;                   // evaluation: executed paths on which the arm truly hit something
  std::string stop_reason;
  double tracked_position_rms_m = 0.0;  // evaluation: tracked vs true camera position at the mapped frames
  // Evaluation: every true object after every view (pipeline/object_history.hpp), in view order.
  std::vector<ObjectHistoryRow> object_history;
  slam::RgbdFrame last_frame;         // the last mapped frame, for the overlay
  slam::Isometry3 last_pose = slam::Isometry3::Identity();
  std::vector<std::pair<std::string, double>> timings_s;
};

class ExplorationSession {
 public:
  // The camera, arm, detections and evaluation (optional) must outlive the session. Bad
  // input when the options or the workspace do not validate; a failure when the arm's
  // collision meshes cannot be loaded.
  static Result<std::unique_ptr<ExplorationSession>> create(hw::FrameSource& camera, hw::Arm& arm,
                                                            hw::DetectionSource& detections,
                                                            slam::objects::ShapeTable shapes, Workspace workspace,
                                                            ExplorationOptions options,
                                                            const Evaluation* evaluation = nullptr);
  // The same, for options already validated: invalid ones are a programmer error
  // (std::invalid_argument); throws hw::arm::ArmError when the collision meshes cannot be loaded.
  ExplorationSession(hw::FrameSource& camera, hw::Arm& arm, hw::DetectionSource& detections,
                     slam::objects::ShapeTable shapes, Workspace workspace, ExplorationOptions options,
                     const Evaluation* evaluation = nullptr);
  ~ExplorationSession();
  ExplorationSession(const ExplorationSession&) = delete;
  ExplorationSession& operator=(const ExplorationSession&) = delete;

  // Called with a line for a person after each view ("step 3/10 (object): 5 objects, ...").
  void set_progress(std::function<void(const std::string&)> progress);

  // One view: the next init view, or one NBV step (propose, move, map). False once the
  // exploration is over (the stop rule, the step budget); then result() is final.
  bool step();
  // Steps to the end and returns the result.
  const ExploreResult& run();

  const ExploreResult& result() const;
  ExploreResult take_result();
  slam::ObjectMap map() const;  // the map so far
  // The map builder behind map(): after the exploration, the mission session keeps mapping
  // with it (the living map: moved objects, views after a placement).
  MapBuilder& map_builder();
  bool done() const;

 private:
  struct Loop;
  std::unique_ptr<Loop> loop_;
};

}  // namespace activemap::pipeline
