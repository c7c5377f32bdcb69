#include "activemap/hw/arm/wrist_reach.hpp"

#include <kdl/chain.hpp>
#include <vector>

namespace activemap::hw::arm {

namespace {
bool revolute(const KDL::Joint& j) {
  switch (j.getType()) {
    case KDL::Joint::RotAxis:
    case KDL::Joint::RotX:
    case KDL::Joint::RotY:
    case KDL::Joint::RotZ:
      return true;
    default:
      return false;
  }
}
Eigen::Vector3d to_eigen(const KDL::Vector& v) { return {v.x(), v.y(), v.z()}; }
}  // namespace

WristReach::WristReach(const ArmModel& model) : model_(model) {
  const KDL::Chain& chain = model.chain();
  // Joint axis points at q = 0 in the base frame; the distance between consecutive ones is
  // the same at every q (both are fixed in the link between the two joints).
  std::vector<Eigen::Vector3d> axis_points;
  KDL::Frame T = KDL::Frame::Identity();  // base -> the current segment's root
  KDL::Frame T_last_joint_root = KDL::Frame::Identity();
  KDL::Vector last_origin;
  for (unsigned s = 0; s < chain.getNrOfSegments(); ++s) {
    const KDL::Segment& seg = chain.getSegment(s);
    const KDL::Joint& j = seg.getJoint();
    if (j.getType() != KDL::Joint::Fixed) {
      if (!revolute(j)) return;  // a prismatic joint: no such bound, the test stays off
      axis_points.push_back(to_eigen(T * j.JointOrigin()));
      T_last_joint_root = T;
      last_origin = j.JointOrigin();
    }
    T = T * seg.pose(0.0);
  }
  if (axis_points.size() < 2) return;
  // o_L in the end-effector (chain tip) frame: tip = root_L * J_L(q) * rest, and J_L(q)
  // fixes o_L, so o_L_tip = (root_L^-1 T_tip(0))^-1 o_L, the same at every q.
  const KDL::Frame T_root_tip = T_last_joint_root.Inverse() * T;
  wrist_ee_ = to_eigen(T_root_tip.Inverse() * last_origin);
  shoulder_base_ = axis_points.front();
  for (size_t k = 0; k + 1 < axis_points.size(); ++k) bound_m_ += (axis_points[k + 1] - axis_points[k]).norm();
  enabled_ = true;
}

bool WristReach::certainly_unreachable(const slam::Isometry3& T_world_camera, double margin_m) const {
  if (!enabled_) return false;
  const slam::Isometry3 T_base_ee = model_.T_world_base().inverse() * T_world_camera * model_.T_ee_camera().inverse();
  const Eigen::Vector3d wrist_base = T_base_ee * wrist_ee_;
  if (!wrist_base.allFinite()) return false;  // IK reports it
  return (wrist_base - shoulder_base_).norm() > bound_m_ + margin_m;
}

}  // namespace activemap::hw::arm
