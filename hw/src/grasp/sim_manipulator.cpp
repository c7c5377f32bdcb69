#include "activemap/hw/grasp/sim_manipulator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "activemap/hw/grasp/gripper_geometry.hpp"
#include "activemap/hw/grasp/map_scene_match.hpp"
#include "activemap/hw/grasp/scene_grasp_world.hpp"
#include "format_cm.hpp"
#include "framed_motion.hpp"
#include "joint_follower.hpp"
#include "noisy_execution.hpp"

namespace activemap::hw::grasp {
namespace {

bool finite_pose(const slam::Isometry3& T) { return T.matrix().allFinite(); }

Status bad_speed(const char* what, double speed_mps) {
  return Status::bad_input(std::string(what) + ": the speed must be > 0 m/s (got " + std::to_string(speed_mps) + ")");
}

// Joint waypoints from the current joints along a planned approach to the executed
// pre-grasp, timed by the joint velocity limits (scaled as the path planner does).
void approach_waypoints(const arm::ArmModel& model, const arm::JointVector& q_now, const arm::JointPath& approach,
                        const arm::JointVector& q_pregrasp, std::vector<arm::JointVector>* q,
                        std::vector<double>* t_s) {
  const double scale = arm::PathOptions{}.velocity_scale;
  q->assign(1, q_now);
  t_s->assign(1, 0.0);
  auto add = [&](const arm::JointVector& next) {
    const arm::JointVector d = model.delta(q->back(), next);
    double duration = 0.0;
    for (size_t j = 0; j < model.dof(); ++j)
      duration = std::max(duration, std::abs(d[static_cast<Eigen::Index>(j)]) / (scale * model.joints()[j].velocity_limit));
    if (duration <= 0.0) return;  // already there
    q->push_back(next);
    t_s->push_back(t_s->back() + duration);
  };
  // The planned path's last waypoint is the planned pre-grasp: the executed one replaces it.
  for (size_t k = 0; k + 1 < approach.q.size(); ++k) add(approach.q[k]);
  add(q_pregrasp);
}

}  // namespace

SimManipulator::SimManipulator(const sim::Scene& scene, const arm::ArmModel& model, const slam::ObjectMap& map,
                               SimManipulatorOptions options)
    : scene_(scene), model_(model), options_(options) {
  const GripperGeometry g = gripper_geometry(model);
  const slam::Isometry3 T_world_ee_home = model.T_world_ee(model.home());
  const slam::Isometry3 T_world_ee_start =
      options.follow_approach ? T_world_ee_home : T_world_ee_home * Eigen::Translation3d(0, 0, -0.05);
  world_ = std::make_unique<physics::GraspWorld>(
      scene.desk.height, grasp_objects(scene, options.object_friction, options.hollow_cups),
      gripper_bodies(g, options.finger_force_n), T_world_ee_start);
  motion_ = std::make_unique<FramedMotion>(*world_, options.frame_dt_s, g.pad_front_z_m);
  joints_ = std::make_unique<JointFollower>(model, model.home());
  if (!options.follow_approach && !joints_->place(T_world_ee_start))
    std::fprintf(stderr, "simulated arm: no joints put the hand at its start; the readings start at home\n");
  motion_->set_observer([this](const Eigen::Isometry3d& T_world_ee, const arm::JointVector* q) {
    if (q)
      joints_->set(*q);
    else
      joints_->follow(T_world_ee);
  });
  true_of_map_ = match_map_to_scene(map, scene, options.match_gate_m);
  for (const auto& o : map.objects) map_ids_.push_back(o.id);
  const double sigma = options.joint_noise_rad >= 0.0 ? options.joint_noise_rad : scene.arm.encoder_noise_rad;
  executed_ = std::make_unique<NoisyExecution>(model, sigma, options.seed);
}

SimManipulator::~SimManipulator() = default;

void SimManipulator::set_frame_sink(GraspWorldFrameSink sink) {
  motion_->set_sink(std::move(sink));
  motion_->frame();
}

int SimManipulator::true_index(int map_id) const {
  for (size_t k = 0; k < map_ids_.size(); ++k)
    if (map_ids_[k] == map_id) return true_of_map_[k];
  return -1;
}

Result<GraspReport> SimManipulator::grasp(const slam::MapObject& target, const PlannedGrasp& grasp,
                                          const GraspMotion& motion) {
  bool known = false;
  for (int id : map_ids_) known = known || id == target.id;
  if (!known)
    return Status::bad_input("map object " + std::to_string(target.id) +
                             " is not in the map the simulator matched to the scene");
  const int t = true_index(target.id);
  if (t < 0)
    return Status::failure("no true object within " + std::to_string(static_cast<int>(100 * options_.match_gate_m)) +
                           " cm of the map object (a false positive)");
  const size_t ti = static_cast<size_t>(t);
  if (!world_->present(ti))
    return Status::failure("the true object of map object " + std::to_string(target.id) + " was put away");
  if (held_ >= 0)
    return Status::bad_input("the gripper still holds " + scene_.objects[static_cast<size_t>(held_)].name);
  if (!(motion.approach_speed_mps > 0.0)) return bad_speed("grasp", motion.approach_speed_mps);

  NoisyExecution& executed = *executed_;
  const NoisyExecution::Executed pregrasp = executed(grasp.q_pregrasp);
  const NoisyExecution::Executed at_grasp = executed(grasp.q_grasp);
  const NoisyExecution::Executed lift = executed(grasp.q_lift);
  world_->set_open_gap(grasp.open_gap_m > 0.0 ? grasp.open_gap_m : 1e9);
  world_->set_pad_front(grasp.pad_front_z_m);
  motion_->set_pad_front(grasp.pad_front_z_m);
  if (options_.follow_approach) {
    // Along the planned approach in joint space, the fingers opening to the pre-shape.
    std::vector<arm::JointVector> q;
    std::vector<double> t_s;
    approach_waypoints(model_, joints_->q(), grasp.approach, pregrasp.q, &q, &t_s);
    world_->open_fingers(0.0);
    motion_->move_joints(model_, q, t_s);
  } else {
    world_->teleport_ee(pregrasp.T_world_ee);  // the way there is the planner's
    joints_->set(pregrasp.q);
  }
  motion_->wait(0.1);
  motion_->move(at_grasp.T_world_ee, motion.approach_speed_mps, &at_grasp.q);
  motion_->close(motion.close_s);
  motion_->move(lift.T_world_ee, motion.approach_speed_mps, &lift.q);
  motion_->wait(motion.hold_s);

  GraspReport r;
  r.lift_m = world_->lowest_z(ti) - world_->desk_z();
  r.between_fingers = world_->between_fingers(ti);
  r.held = r.between_fingers && r.lift_m >= motion.min_lift_m;
  if (r.held) {
    held_ = t;
  } else if (!r.between_fingers && world_->finger_gap_m() < 0.003) {
    r.why = "the fingers closed on nothing";
  } else if (!r.between_fingers) {
    r.why = "the object is not between the fingers (" + format_cm(r.lift_m) + " above the desk)";
  } else {
    r.why = "the object slipped: " + format_cm(r.lift_m) + " above the desk after the hold (need " +
            format_cm(motion.min_lift_m) + ")";
  }
  return r;
}

Status SimManipulator::move_hand(const std::vector<slam::Isometry3>& T_world_ee, double speed_mps) {
  if (!(speed_mps > 0.0)) return bad_speed("move_hand", speed_mps);
  for (size_t k = 0; k < T_world_ee.size(); ++k)
    if (!finite_pose(T_world_ee[k]))
      return Status::bad_input("move_hand: hand pose " + std::to_string(k) + " is not finite");
  for (const auto& T : T_world_ee) motion_->move(T, speed_mps);
  return {};
}

Status SimManipulator::move_to(const arm::JointVector& q, double speed_mps) {
  if (!(speed_mps > 0.0)) return bad_speed("move_to", speed_mps);
  if (q.size() != static_cast<Eigen::Index>(model_.dof()) || !q.allFinite())
    return Status::bad_input("move_to: the joints are not " + std::to_string(model_.dof()) + " finite angles");
  const NoisyExecution::Executed e = (*executed_)(q);
  motion_->move(e.T_world_ee, speed_mps, &e.q);
  return {};
}

Status SimManipulator::raise_hand(double height_m, double speed_mps) {
  if (!(speed_mps > 0.0)) return bad_speed("raise_hand", speed_mps);
  if (!std::isfinite(height_m)) return Status::bad_input("raise_hand: the height is not finite");
  Eigen::Isometry3d up = world_->ee_pose();
  up.translation().z() += height_m;
  motion_->move(up, speed_mps);
  return {};
}

Status SimManipulator::open_gripper(double duration_s) {
  if (!(duration_s >= 0.0)) return Status::bad_input("open_gripper: the duration must be >= 0 s");
  motion_->open(duration_s);
  held_ = -1;
  return {};
}

Status SimManipulator::put_away() {
  if (held_ < 0) return Status::bad_input("put_away: the gripper holds nothing");
  world_->remove_object(static_cast<size_t>(held_));
  held_ = -1;
  return {};
}

Status SimManipulator::wait(double duration_s) {
  if (!(duration_s >= 0.0)) return Status::bad_input("wait: the duration must be >= 0 s");
  motion_->wait(duration_s);
  return {};
}

double SimManipulator::time_s() const { return world_->time_s(); }

ArmReading SimManipulator::reading() const {
  ArmReading r;
  r.q = joints_->q();
  r.T_world_ee = joints_->T_world_ee();
  r.finger_gap_m = world_->finger_gap_m();
  r.pad_front_z_m = motion_->pad_front();
  return r;
}

}  // namespace activemap::hw::grasp
