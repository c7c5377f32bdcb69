#pragma once
// The grasp world's motions, cut into frame-long pieces with a frame after each when a frame
// sink is set (the placement video); without one, the world's own motions as they are. An
// observer hears where the hand went after every piece, before that piece's frame (the
// arm's joint readings follow it).
#include <algorithm>
#include <cmath>
#include <functional>
#include <utility>
#include <vector>

#include "activemap/hw/arm/arm_model.hpp"
#include "activemap/hw/arm/joint_path.hpp"
#include "activemap/hw/grasp/sim_manipulator.hpp"
#include "activemap/physics/grasp_world.hpp"

namespace activemap::hw::grasp {

// The hand's new pose, and the joints that put it there when they are known (else null).
using HandObserver = std::function<void(const Eigen::Isometry3d& T_world_ee, const arm::JointVector* q)>;

class FramedMotion {
 public:
  FramedMotion(physics::GraspWorld& world, double frame_dt_s, double pad_front_z_m)
      : world_(world), frame_dt_s_(frame_dt_s), pad_front_z_m_(pad_front_z_m) {}

  void set_sink(GraspWorldFrameSink sink) { sink_ = std::move(sink); }
  void set_observer(HandObserver observer) { observer_ = std::move(observer); }
  void set_pad_front(double pad_front_z_m) { pad_front_z_m_ = pad_front_z_m; }
  double pad_front() const { return pad_front_z_m_; }
  void frame() const {
    if (sink_) sink_(world_, pad_front_z_m_);
  }
  // The hand in a straight line to `to`; q_to: the joints that put it there, when known.
  void move(const Eigen::Isometry3d& to, double speed_mps, const arm::JointVector* q_to = nullptr) {
    if (!sink_) {
      world_.move_ee(to, speed_mps);
      observe(to, q_to);
      return;
    }
    const Eigen::Isometry3d from = world_.ee_pose();
    const double dist = (to.translation() - from.translation()).norm();
    const double angle = Eigen::Quaterniond(from.linear()).angularDistance(Eigen::Quaterniond(to.linear()));
    const double duration = std::max(dist / speed_mps, angle / 0.5);
    const int n = std::max(1, static_cast<int>(std::ceil(duration / frame_dt_s_)));
    for (int i = 1; i <= n; ++i) {
      const Eigen::Isometry3d T = lerp(from, to, static_cast<double>(i) / n);
      world_.move_ee(T, speed_mps);
      observe(T, i == n ? q_to : nullptr);
      frame();
    }
  }
  // The hand through joint waypoints q (linear in joint space between them, continuous
  // joints the short way), reaching q[k] at t_s[k] (s from the start), in frame-long
  // pieces, each a straight piece of hand motion to FK of the joints at its end (with or
  // without a frame sink).
  void move_joints(const arm::ArmModel& model, const std::vector<arm::JointVector>& q, const std::vector<double>& t_s) {
    if (q.empty()) return;
    arm::JointPath path;
    path.q = q;
    path.t_s = t_s;
    const double duration = t_s.back();
    const int n = std::max(1, static_cast<int>(std::ceil(duration / frame_dt_s_ - 1e-9)));
    for (int i = 1; i <= n; ++i) {
      const arm::JointVector qi = i == n ? q.back() : arm::sample_path(model, path, duration * i / n);
      const Eigen::Isometry3d T = model.T_world_ee(qi);
      const double t0 = world_.time_s();
      const double dist = (T.translation() - world_.ee_pose().translation()).norm();
      world_.move_ee(T, std::max(dist / frame_dt_s_, 1e-6));
      const double rest = frame_dt_s_ - (world_.time_s() - t0);
      if (rest > 1e-6) world_.wait(rest);
      observe(T, &qi);
      frame();
    }
  }
  void wait(double s) {
    if (!sink_) return world_.wait(s);
    for (double left = s; left > 1e-9; left -= frame_dt_s_) {
      world_.wait(std::min(left, frame_dt_s_));
      frame();
    }
  }
  void close(double s) {
    world_.close_fingers(0.0);
    wait(s);
  }
  void open(double s) {
    world_.open_fingers(0.0);
    wait(s);
  }

 private:
  static Eigen::Isometry3d lerp(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double s) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = Eigen::Quaterniond(a.linear()).slerp(s, Eigen::Quaterniond(b.linear())).toRotationMatrix();
    T.translation() = (1.0 - s) * a.translation() + s * b.translation();
    return T;
  }
  void observe(const Eigen::Isometry3d& T, const arm::JointVector* q) const {
    if (observer_) observer_(T, q);
  }

  physics::GraspWorld& world_;
  double frame_dt_s_;
  double pad_front_z_m_;
  GraspWorldFrameSink sink_;
  HandObserver observer_;
};

}  // namespace activemap::hw::grasp
