#include "activemap/pipeline/place_session.hpp"

#include <cmath>
#include <ios>
#include <sstream>
#include <stdexcept>

#include "activemap/hw/arm/joint_types.hpp"
#include "option_checks.hpp"
#include "planned_grasp.hpp"

namespace activemap::pipeline {
namespace {

std::string format_cm(double m) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(1);
  s << 100.0 * m << " cm";
  return s.str();
}

size_t index_of(const slam::ObjectMap& map, int id) {
  for (size_t i = 0; i < map.objects.size(); ++i)
    if (map.objects[i].id == id) return i;
  throw std::out_of_range("place session: no map object " + std::to_string(id));
}

std::string goal_label(const hw::grasp::TaskGoal& goal) {
  return goal.map_class + " " + std::to_string(goal.map_id) + " -> " +
         (goal.into_cup ? "cup " + std::to_string(goal.cup_map_id) : "slot " + std::to_string(goal.slot));
}

}  // namespace

bool PlaceSessionOptions::validate(std::string* why) const {
  using namespace manipulation;
  return valid_planner(planner, why) && valid_motion(motion, "motion", why) &&
         non_negative(place.above_m, "place.above_m", why) && non_negative(place.retreat_m, "place.retreat_m", why) &&
         positive(place.straight_step_m, "place.straight_step_m", why) &&
         non_negative(release.desk_release_m, "release.desk_release_m", why) &&
         non_negative(release.cup_release_m, "release.cup_release_m", why) &&
         non_negative(release.cup_bottom_m, "release.cup_bottom_m", why) &&
         positive(carry_speed_mps, "carry_speed_mps", why) && non_negative(release_open_s, "release_open_s", why) &&
         non_negative(failed_open_s, "failed_open_s", why) && non_negative(failed_raise_m, "failed_raise_m", why) &&
         positive(failed_raise_speed_mps, "failed_raise_speed_mps", why) && non_negative(settle_s, "settle_s", why);
}

struct PlaceSession::State {
  State(const hw::arm::ArmModel& model, const slam::ObjectMap& map, hw::grasp::PlaceTask task,
        hw::Manipulator& manip, PlaceSessionOptions opt, PlaceProgress say_line)
      : arm_model(model),
        manipulator(manip),
        options(std::move(opt)),
        progress(std::move(say_line)),
        grasp_planner(model, hw::grasp::gripper_geometry(model), options.planner),
        place_planner(model, options.place),
        home(model.home()) {
    run.task = task;
    run.map_after = map;
  }

  void say(const std::string& line) const {
    if (progress) progress(line);
  }
  void tell(ManipulationEvent::Kind kind, const slam::MapObject& object,
            const slam::Isometry3& T_world_ee_grasp = slam::Isometry3::Identity(), int container_id = -1) const {
    if (observer) observer({kind, object.id, object, T_world_ee_grasp, container_id});
  }
  // The goal's grasp and place, executed; the map follows a placed object.
  Result<PlaceGoalResult> carry_out(const hw::grasp::TaskGoal& goal);
  // After the last goal: what was let go settles.
  Status finish() {
    finished = true;
    if (Status s = manipulator.wait(options.settle_s); !s) return s.with_context("place session: the settle");
    run.duration_s = manipulator.time_s() - t0_s;
    return {};
  }

  const hw::arm::ArmModel& arm_model;
  hw::Manipulator& manipulator;
  PlaceSessionOptions options;
  PlaceProgress progress;
  ManipulationObserver observer;
  hw::grasp::GraspPlanner grasp_planner;
  hw::grasp::PlacePlanner place_planner;
  hw::arm::JointVector home;
  std::vector<hw::grasp::TaskGoal> goals;
  size_t next = 0;
  PlaceRun run;
  double t0_s = 0.0;
  bool finished = false;  // the settle is done (or the manipulator failed)
};

Result<PlaceGoalResult> PlaceSession::State::carry_out(const hw::grasp::TaskGoal& goal) {
  PlaceGoalResult gr;
  gr.goal = goal;
  const std::string label = goal_label(goal);
  say(label + ": planning");
  const size_t idx = index_of(run.map_after, goal.map_id);
  const hw::grasp::TaskPlaceTarget target = hw::grasp::place_target(run.map_after, goal, options.release);
  // The best grasp that can also be placed there.
  hw::grasp::PlacePlan pp;
  std::string place_why;
  const hw::grasp::GraspPlan plan =
      grasp_planner.plan(run.map_after, idx, home, [&](hw::grasp::GraspCandidate& cand) {
        hw::grasp::PlacePlan p = place_planner.plan(run.map_after, idx, cand, target.release);
        if (!p.ok) {
          cand.why = "place: " + p.why;
          if (place_why.empty()) place_why = cand.why;
          return false;
        }
        pp = std::move(p);
        return true;
      });
  if (!plan.ok) {
    gr.why = place_why.empty() ? "grasp: " + plan.why : "no grasp that can be placed: " + plan.why;
    say(label + ": " + gr.why);
    return gr;
  }
  const hw::grasp::GraspCandidate& c = plan.chosen();
  gr.grasp_kind = hw::grasp::grasp_kind_name(c.kind);
  say(label + ": " + gr.grasp_kind + " grasp, carry over " + std::to_string(pp.T_world_ee_carry.size()) +
      " poses; executing");
  const slam::MapObject held = run.map_after.objects[idx];
  tell(ManipulationEvent::Kind::grasp_started, held, arm_model.T_world_ee(c.q_grasp));
  const Result<hw::GraspReport> report = manipulator.grasp(held, manipulation::planned_grasp(c), options.motion);
  if (!report || !report->held) tell(ManipulationEvent::Kind::grasp_failed, held);
  if (report && report->held) tell(ManipulationEvent::Kind::grasp_held, held);
  if (!report) {  // not executed: the arm stayed where it was
    gr.why = report.why();
    say(label + ": " + gr.why);
    return gr;
  }
  const std::string context = "place of map object " + std::to_string(goal.map_id);
  if (!report->held) {
    gr.why = "the grasp did not hold: the object is " + format_cm(report->lift_m) + " above the desk after the lift" +
             (report->between_fingers ? "" : ", not between the fingers");
    say(label + ": " + gr.why);
    if (Status s = manipulator.open_gripper(options.failed_open_s); !s) return s.with_context(context);
    if (Status s = manipulator.raise_hand(options.failed_raise_m, options.failed_raise_speed_mps); !s)
      return s.with_context(context);
    return gr;
  }
  gr.grasped = true;
  // Carry (from the lift pose on), put down, release, retreat.
  const std::vector<slam::Isometry3> carry(pp.T_world_ee_carry.begin() + (pp.T_world_ee_carry.empty() ? 0 : 1),
                                           pp.T_world_ee_carry.end());
  if (Status s = manipulator.move_hand(carry, options.carry_speed_mps); !s)
    return s.with_context(context + ": the carry");
  if (Status s = manipulator.move_to(pp.q_place, options.motion.approach_speed_mps); !s)
    return s.with_context(context + ": the put-down");
  // The map follows the object to where it is let go (before the fingers open, so that
  // whoever draws the map sees it stay there while the hand leaves).
  slam::MapObject& moved = run.map_after.objects[idx];
  moved.centre = target.rest_centre;
  moved.rpy.z() += pp.yaw_offset_rad;
  moved.rpy.z() = std::atan2(std::sin(moved.rpy.z()), std::cos(moved.rpy.z()));
  tell(ManipulationEvent::Kind::placed, moved, slam::Isometry3::Identity(), goal.into_cup ? goal.cup_map_id : -1);
  if (Status s = manipulator.open_gripper(options.release_open_s); !s) return s.with_context(context + ": the release");
  if (Status s = manipulator.move_to(pp.q_retreat, options.motion.approach_speed_mps); !s)
    return s.with_context(context + ": the retreat");
  gr.placed = true;
  say(label + ": released");
  return gr;
}

Result<PlaceSession> PlaceSession::create(const hw::arm::ArmModel& model, const slam::ObjectMap& map,
                                          hw::grasp::PlaceTask task, hw::Manipulator& manipulator,
                                          PlaceSessionOptions options, PlaceProgress progress) {
  std::string why;
  if (!options.validate(&why)) return Status::bad_input("place session options: " + why);
  const hw::grasp::TaskGoals goals = hw::grasp::plan_task_goals(task, map, options.layout);
  if (!goals.ok) return Status::failure(goals.why);
  if (goals.goals.empty())
    return Status::failure(std::string(hw::grasp::place_task_name(task)) + ": no goals in the map");
  std::unique_ptr<State> state;
  try {
    state = std::make_unique<State>(model, map, task, manipulator, std::move(options), std::move(progress));
  } catch (const hw::arm::ArmError& e) {
    return Status::bad_input(std::string("place session: the arm model: ") + e.what());
  }
  state->goals = goals.goals;
  state->t0_s = manipulator.time_s();
  return PlaceSession(std::move(state));
}

PlaceSession::PlaceSession(std::unique_ptr<State> state) : state_(std::move(state)) {}
PlaceSession::PlaceSession(PlaceSession&&) noexcept = default;
PlaceSession& PlaceSession::operator=(PlaceSession&&) noexcept = default;
PlaceSession::~PlaceSession() = default;

const std::vector<hw::grasp::TaskGoal>& PlaceSession::goals() const { return state_->goals; }
bool PlaceSession::done() const { return state_->finished; }
const slam::ObjectMap& PlaceSession::map() const { return state_->run.map_after; }
void PlaceSession::set_observer(ManipulationObserver observer) { state_->observer = std::move(observer); }

Result<PlaceGoalResult> PlaceSession::step() {
  State& s = *state_;
  if (s.finished || s.next >= s.goals.size()) throw std::logic_error("PlaceSession::step() after the session is done");
  Result<PlaceGoalResult> gr = s.carry_out(s.goals[s.next++]);
  if (!gr) {
    s.finished = true;
    return gr;
  }
  s.run.goals.push_back(*gr);
  if (s.next == s.goals.size())
    if (Status st = s.finish(); !st) return st;
  return gr;
}

Result<PlaceRun> PlaceSession::run() {
  while (!done()) {
    Result<PlaceGoalResult> gr = step();
    if (!gr) return gr.status();
  }
  return state_->run;
}

}  // namespace activemap::pipeline
