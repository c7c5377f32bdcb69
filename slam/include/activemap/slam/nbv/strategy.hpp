#pragma once
// Exploration strategies (SPEC 5) behind one interface. Every strategy starts with the
// four `init` views (the app visits them first) and then proposes one view per NBV step,
// up to the same step budget. slam knows nothing of the arm: the app passes in the
// reachable, collision-free candidate views of the step (hw::arm::sample_candidate_views)
// and moves the arm; a strategy ranks views, best first, and the app takes the first one
// it can reach by a collision-free joint path (the others are the fall-backs).
//   init     : no NBV step (the four init views only);
//   object   : the object-driven NBV: every candidate scored by nbv::score_view, best
//              first; stops when exploration_done (s(x) = 0 for every object). Beyond
//              the paper (switch, travel_scale_m > 0): ranked by f exp(-d / travel_scale_m),
//              d the camera's straight-line travel to the candidate, so that of two views
//              with about the same gain the nearer one wins (the paper's utility has no
//              path term; 0 ranks by f alone). Also beyond the paper (switch,
//              follow_leads): while the map has open leads (cut-off detections of
//              something it does not hold, nbv/lead_view.hpp), views that take in the
//              most of them come first, each lead for at most lead_steps steps, and the
//              stop rule waits for them. Also beyond the paper (survey_weight > 0): the
//              desk survey (nbv/desk_survey.hpp) adds survey_weight ln 2 g to f, g the
//              view's expected desk cells ruled out for objects not found yet, and the
//              stop rule waits for the survey too;
//   random   : the candidates in a seeded uniform random order (the app samples them
//              without the map: uniform desk points seen from uniform caps);
//   coverage : a boustrophedon (lawn-mower) sweep over the desk at a fixed height,
//              looking down (its own poses; no candidates needed), one sweep point per step.
#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "activemap/slam/completeness/completeness_map.hpp"
#include "activemap/slam/geometry/pinhole_camera.hpp"
#include "activemap/slam/geometry/pose.hpp"
#include "activemap/slam/map/object_map.hpp"
#include "activemap/slam/nbv/desk_survey.hpp"
#include "activemap/slam/nbv/lead_view.hpp"
#include "activemap/slam/nbv/view_utility.hpp"

namespace activemap::slam::nbv {

struct StrategyOptions {
  int max_steps = 10;           // NBV steps after the init views (the same for all)
  uint64_t seed = 1;            // random
  UtilityOptions utility;       // object
  double travel_scale_m = 0.0;  // object: rank by f exp(-travel / travel_scale_m); 0: by f
  bool follow_leads = false;    // object: views that take in open leads first (beyond the paper)
  int lead_steps = 2;           // object: NBV steps a lead may claim before it is given up
  LeadViewOptions lead_view;
  // object: the desk survey (beyond the paper, desk_survey.hpp; 0: off). A view ranks by
  // f + survey_weight * ln 2 * g, g its survey gain (expected cells ruled out), and the stop
  // rule also waits until the survey's remaining() is at most survey_done.
  double survey_weight = 0.0;
  double survey_done = 0.1;
  // The desk (coverage): its corners on the surface, its height and the arm base (x, y).
  Eigen::Vector2d desk_min{0.1, -0.4}, desk_max{0.7, 0.4};
  double desk_z = 0.0;
  Eigen::Vector2d base_xy{0.0, 0.0};
  double coverage_height_m = 0.45;   // camera height above the desk
  double coverage_margin = 0.2;      // sweep inset from the desk edges, fraction of its size
  double coverage_tilt = 0.35;       // eye moved this fraction of the way from the point toward the base
};

// What a strategy sees at an NBV step.
struct StrategyContext {
  int step = 0;                                 // 0-based NBV step
  const ObjectMap* map = nullptr;               // the current object map
  const completeness::CompletenessMap* grids = nullptr;
  const VolumeHistory* volumes = nullptr;
  PinholeCamera K;
  std::vector<Isometry3> candidates;            // reachable views of this step (T_world_camera)
  std::optional<Eigen::Vector3d> camera_position;  // where the camera is now (world, m)
  std::vector<ViewLead> leads;                  // open leads of the map (object, follow_leads)
  const DeskSurvey* survey = nullptr;           // object, survey_weight > 0: the desk survey so far
};

// One proposed view.
struct ViewProposal {
  Isometry3 T_world_camera = Isometry3::Identity();
  int candidate = -1;                           // index into StrategyContext::candidates, -1: own pose
  double utility = 0.0;                         // object: f; others: 0
  double travel_m = 0.0;                        // object: straight-line camera travel to the view
  double rank_score = 0.0;                      // object: what the ranking sorts by (f, or f discounted by travel)
  double survey_gain = 0.0;                     // object with the survey: expected desk cells ruled out
  std::vector<int> leads;                       // object: ids of the open leads the view takes in
  std::vector<ObjectViewFeatures> objects;      // object: the per-object features x
};

struct StrategyStep {
  bool stop = false;                 // explore no further (budget spent, or done)
  std::string why;                   // when stop
  std::vector<ViewProposal> ranked;  // best first
};

class Strategy {
 public:
  virtual ~Strategy() = default;
  virtual std::string name() const = 0;
  // Whether propose() uses StrategyContext::candidates (the app may skip sampling them).
  virtual bool uses_candidates() const = 0;
  // The ranked proposals of NBV step ctx.step (stop once ctx.step >= max_steps).
  virtual StrategyStep propose(const StrategyContext& ctx) = 0;
};

// "init", "object", "random", "coverage"; nullptr for another name.
std::unique_ptr<Strategy> make_strategy(const std::string& name, const StrategyOptions& options = {});
const std::vector<std::string>& strategy_names();

// The coverage sweep itself: n poses in boustrophedon order over the desk's inset
// rectangle (lanes along y, alternating direction), each at desk_z + coverage_height_m
// looking at its sweep point on the desk.
std::vector<Isometry3> coverage_sweep(const StrategyOptions& options, int n);

}  // namespace activemap::slam::nbv
