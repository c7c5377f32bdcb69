#include "activemap/pipeline/pick_session.hpp"

#include <stdexcept>

#include "activemap/hw/arm/joint_types.hpp"
#include "option_checks.hpp"
#include "planned_grasp.hpp"

namespace activemap::pipeline {
namespace {

// Whether some candidate of a failed plan failed on a collision (with the desk or a
// neighbour): only then can a pick elsewhere make it feasible.
bool blocked_by_neighbours(const hw::grasp::GraspPlan& plan) {
  for (const auto& c : plan.candidates)
    if (c.why.find("collision") != std::string::npos || c.why.find("joint path") != std::string::npos) return true;
  return false;
}

}  // namespace

bool PickSessionOptions::validate(std::string* why) const {
  using namespace manipulation;
  return valid_planner(planner, why) && valid_motion(motion, "motion", why) &&
         non_negative(replan_radius_m, "replan_radius_m", why) && non_negative(failed_open_s, "failed_open_s", why) &&
         non_negative(failed_raise_m, "failed_raise_m", why) &&
         positive(failed_raise_speed_mps, "failed_raise_speed_mps", why);
}

struct PickSession::State {
  State(const hw::arm::ArmModel& model, const slam::ObjectMap& start, hw::Manipulator& manip, PickSessionOptions opt)
      : arm_model(model),
        manipulator(manip),
        options(std::move(opt)),
        planner(model, hw::grasp::gripper_geometry(model), options.planner),
        home(model.home()),
        map(start),
        plans(start.objects.size()),
        planned(start.objects.size(), false),
        done(start.objects.size(), false) {
    run.map_after = start;
  }

  // Index in the current map of the starting map's object m.
  size_t current_index(size_t m) const {
    size_t idx = 0;
    while (idx < run.map_after.objects.size() && run.map_after.objects[idx].id != map.objects[m].id) ++idx;
    return idx;
  }
  // The next object: the first pending in map order, or the pending one with the best
  // feasible grasp (-1: none feasible). Plans what is not planned yet on the current map.
  int choose_next() {
    int next = -1;
    for (size_t m = 0; m < map.objects.size(); ++m) {
      if (done[m]) continue;
      if (!planned[m]) {
        plans[m] = planner.plan(run.map_after, current_index(m), home);
        planned[m] = true;
      }
      if (!options.best_first) return static_cast<int>(m);
      if (plans[m].ok && (next < 0 || plans[m].chosen().score > plans[static_cast<size_t>(next)].chosen().score))
        next = static_cast<int>(m);
    }
    return next;
  }
  // After a pick of `picked`: one obstacle fewer. The objects without a feasible grasp that
  // a neighbour blocked, and those near the picked one (a better grasp may be free now),
  // are planned again (a feasible plan stays feasible with an obstacle fewer).
  void replan_around(const slam::MapObject& picked) {
    for (size_t k = 0; k < map.objects.size(); ++k) {
      if (done[k] || !planned[k]) continue;
      const double d = (map.objects[k].centre.head<2>() - picked.centre.head<2>()).norm();
      if (plans[k].ok ? d <= options.replan_radius_m : blocked_by_neighbours(plans[k])) planned[k] = false;
    }
  }
  Result<PickAttempt> pick(size_t m);

  const hw::arm::ArmModel& arm_model;
  hw::Manipulator& manipulator;
  ManipulationObserver observer;
  PickSessionOptions options;
  hw::grasp::GraspPlanner planner;
  hw::arm::JointVector home;
  slam::ObjectMap map;  // as the session started
  PickRun run;
  std::vector<hw::grasp::GraspPlan> plans;  // by starting-map index, made from the map of their time
  std::vector<bool> planned, done;
  bool failed = false;  // the manipulator failed outside a grasp
};

Result<PickAttempt> PickSession::State::pick(size_t m) {
  done[m] = true;
  const slam::MapObject& target = map.objects[m];
  PickAttempt a;
  a.map_id = target.id;
  a.map_class = target.class_name;
  const hw::grasp::GraspPlan& plan = plans[m];
  if (!plan.ok) {  // map order, or nothing left that can be grasped
    a.why = plan.why;
    run.attempts.push_back(a);
    return a;
  }
  a.planned = true;
  const hw::grasp::GraspCandidate& c = plan.chosen();
  a.kind = c.kind;
  a.score = c.score;
  if (observer) observer({ManipulationEvent::Kind::grasp_started, target.id, target, arm_model.T_world_ee(c.q_grasp)});
  const Result<hw::GraspReport> report = manipulator.grasp(target, manipulation::planned_grasp(c), options.motion);
  if (observer && (!report || !report->held)) observer({ManipulationEvent::Kind::grasp_failed, target.id, target, {}});
  if (observer && report && report->held) observer({ManipulationEvent::Kind::grasp_held, target.id, target, {}});
  if (!report) {  // not executed: the arm stayed where it was
    a.why = report.why();
    run.attempts.push_back(a);
    return a;
  }
  a.success = report->held;
  a.lift_m = report->lift_m;
  a.why = report->why;
  const std::string context = "pick of map object " + std::to_string(target.id);
  if (report->held) {
    if (Status s = manipulator.put_away(); !s) return s.with_context(context);
    if (observer) observer({ManipulationEvent::Kind::put_away, target.id, target, {}});
    run.map_after.objects.erase(run.map_after.objects.begin() + static_cast<std::ptrdiff_t>(current_index(m)));
    replan_around(target);
  } else {
    if (Status s = manipulator.open_gripper(options.failed_open_s); !s) return s.with_context(context);
    if (Status s = manipulator.raise_hand(options.failed_raise_m, options.failed_raise_speed_mps); !s)
      return s.with_context(context);
  }
  run.attempts.push_back(a);
  return a;
}

Result<PickSession> PickSession::create(const hw::arm::ArmModel& model, const slam::ObjectMap& map,
                                        hw::Manipulator& manipulator, PickSessionOptions options) {
  std::string why;
  if (!options.validate(&why)) return Status::bad_input("pick session options: " + why);
  if (map.objects.size() > kMaxPickObjects)
    return Status::bad_input("pick session: the map has " + std::to_string(map.objects.size()) +
                             " objects, more than the limit of " + std::to_string(kMaxPickObjects) +
                             " (every pick plans its grasp against every other object and runs in the "
                             "physics world: the time grows with the square of the map)");
  try {
    return PickSession(std::make_unique<State>(model, map, manipulator, std::move(options)));
  } catch (const hw::arm::ArmError& e) {
    return Status::bad_input(std::string("pick session: the arm model: ") + e.what());
  }
}

PickSession::PickSession(std::unique_ptr<State> state) : state_(std::move(state)) {}
PickSession::PickSession(PickSession&&) noexcept = default;
PickSession& PickSession::operator=(PickSession&&) noexcept = default;
PickSession::~PickSession() = default;

bool PickSession::done() const {
  if (state_->failed) return true;
  for (bool d : state_->done)
    if (!d) return false;
  return true;
}

Result<PickAttempt> PickSession::step() {
  if (done()) throw std::logic_error("PickSession::step() after the session is done");
  State& s = *state_;
  int next = s.choose_next();
  if (next < 0) {
    // Nothing left that can be grasped: the rest fail, in map order, with their planner's reasons.
    next = 0;
    while (s.done[static_cast<size_t>(next)]) ++next;
  }
  Result<PickAttempt> a = s.pick(static_cast<size_t>(next));
  if (!a) s.failed = true;
  return a;
}

Result<PickRun> PickSession::run() {
  while (!done()) {
    Result<PickAttempt> a = step();
    if (!a) return a.status();
  }
  return state_->run;
}

const std::vector<PickAttempt>& PickSession::attempts() const { return state_->run.attempts; }
const slam::ObjectMap& PickSession::map() const { return state_->run.map_after; }
void PickSession::set_observer(ManipulationObserver observer) { state_->observer = std::move(observer); }

}  // namespace activemap::pipeline
