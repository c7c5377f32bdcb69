#include "activemap/hw/grasp/sim_manipulator.hpp"

#include <cmath>

#include "activemap/hw/grasp/gripper_geometry.hpp"
#include "activemap/hw/grasp/map_scene_match.hpp"
#include "activemap/hw/grasp/scene_grasp_world.hpp"
#include "format_cm.hpp"
#include "framed_motion.hpp"
#include "noisy_execution.hpp"

namespace activemap::hw::grasp {
namespace {

bool finite_pose(const slam::Isometry3& T) { return T.matrix().allFinite(); }

Status bad_speed(const char* what, double speed_mps) {
  return Status::bad_input(std::string(what) + ": the speed must be > 0 m/s (got " + std::to_string(speed_mps) + ")");
}

}  // namespace

SimManipulator::SimManipulator(const sim::Scene& scene, const arm::ArmModel& model, const slam::ObjectMap& map,
                               SimManipulatorOptions options)
    : scene_(scene), model_(model), options_(options) {
  const GripperGeometry g = gripper_geometry(model);
  world_ = std::make_unique<physics::GraspWorld>(
      scene.desk.height, grasp_objects(scene, options.object_friction, options.hollow_cups),
      gripper_bodies(g, options.finger_force_n), model.T_world_ee(model.home()) * Eigen::Translation3d(0, 0, -0.05));
  motion_ = std::make_unique<FramedMotion>(*world_, options.frame_dt_s, g.pad_front_z_m);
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
  const slam::Isometry3 T_pregrasp = executed(grasp.q_pregrasp);
  const slam::Isometry3 T_grasp = executed(grasp.q_grasp);
  const slam::Isometry3 T_lift = executed(grasp.q_lift);
  world_->set_open_gap(grasp.open_gap_m > 0.0 ? grasp.open_gap_m : 1e9);
  world_->set_pad_front(grasp.pad_front_z_m);
  motion_->set_pad_front(grasp.pad_front_z_m);
  world_->teleport_ee(T_pregrasp);  // the way there is the planner's
  motion_->wait(0.1);
  motion_->move(T_grasp, motion.approach_speed_mps);
  motion_->close(motion.close_s);
  motion_->move(T_lift, motion.approach_speed_mps);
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
  motion_->move((*executed_)(q), speed_mps);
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

}  // namespace activemap::hw::grasp
