#pragma once
// The grasp world's motions, cut into frame-long pieces with a frame after each when a frame
// sink is set (the placement video); without one, the world's own motions as they are.
#include <algorithm>
#include <cmath>
#include <utility>

#include "activemap/hw/grasp/sim_manipulator.hpp"
#include "activemap/physics/grasp_world.hpp"

namespace activemap::hw::grasp {

class FramedMotion {
 public:
  FramedMotion(physics::GraspWorld& world, double frame_dt_s, double pad_front_z_m)
      : world_(world), frame_dt_s_(frame_dt_s), pad_front_z_m_(pad_front_z_m) {}

  void set_sink(GraspWorldFrameSink sink) { sink_ = std::move(sink); }
  void set_pad_front(double pad_front_z_m) { pad_front_z_m_ = pad_front_z_m; }
  void frame() const {
    if (sink_) sink_(world_, pad_front_z_m_);
  }
  void move(const Eigen::Isometry3d& to, double speed_mps) {
    if (!sink_) return world_.move_ee(to, speed_mps);
    const Eigen::Isometry3d from = world_.ee_pose();
    const double dist = (to.translation() - from.translation()).norm();
    const double angle = Eigen::Quaterniond(from.linear()).angularDistance(Eigen::Quaterniond(to.linear()));
    const double duration = std::max(dist / speed_mps, angle / 0.5);
    const int n = std::max(1, static_cast<int>(std::ceil(duration / frame_dt_s_)));
    for (int i = 1; i <= n; ++i) {
      world_.move_ee(lerp(from, to, static_cast<double>(i) / n), speed_mps);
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

  physics::GraspWorld& world_;
  double frame_dt_s_;
  double pad_front_z_m_;
  GraspWorldFrameSink sink_;
};

}  // namespace activemap::hw::grasp
