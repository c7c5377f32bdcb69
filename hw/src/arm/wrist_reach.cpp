#include "activemap/hw/arm/wrist_reach.hpp"

#include <cmath>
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
  KDL::Vector last_origin, last_axis;
  for (unsigned s = 0; s < chain.getNrOfSegments(); ++s) {
    const KDL::Segment& seg = chain.getSegment(s);
    const KDL::Joint& j = seg.getJoint();
    if (j.getType() != KDL::Joint::Fixed) {
      if (!revolute(j)) return;  // a prismatic joint: no such bound, the test stays off
      axis_points.push_back(to_eigen(T * j.JointOrigin()));
      T_last_joint_root = T;
      last_origin = j.JointOrigin();
      last_axis = j.JointAxis();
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
  if (axis_points.size() < 3) return;
  // o_(L-1) in the end-effector frame at q = 0; turning joint L moves it on a circle about
  // the last axis (through o_L, direction fixed in the end-effector frame).
  const KDL::Frame T_tip_base = T.Inverse();
  const Eigen::Vector3d o_prev_ee = to_eigen(T_tip_base * KDL::Vector(axis_points[axis_points.size() - 2].x(),
                                                                     axis_points[axis_points.size() - 2].y(),
                                                                     axis_points[axis_points.size() - 2].z()));
  Eigen::Vector3d axis_ee = to_eigen(T_root_tip.Inverse().M * last_axis);
  if (axis_ee.norm() < 1e-9) return;
  axis_ee.normalize();
  const Eigen::Vector3d rel = o_prev_ee - wrist_ee_;
  circle_axis_ee_ = axis_ee;
  circle_centre_ee_ = wrist_ee_ + rel.dot(axis_ee) * axis_ee;
  circle_radius_m_ = (rel - rel.dot(axis_ee) * axis_ee).norm();
  for (size_t k = 0; k + 2 < axis_points.size(); ++k)
    circle_bound_m_ += (axis_points[k + 1] - axis_points[k]).norm();
  circle_ = true;
}

bool WristReach::certainly_unreachable(const slam::Isometry3& T_world_camera, double margin_m) const {
  if (!enabled_) return false;
  const slam::Isometry3 T_base_ee = model_.T_world_base().inverse() * T_world_camera * model_.T_ee_camera().inverse();
  const Eigen::Vector3d wrist_base = T_base_ee * wrist_ee_;
  if (!wrist_base.allFinite()) return false;  // IK reports it
  if ((wrist_base - shoulder_base_).norm() > bound_m_ + margin_m) return true;
  if (!circle_) return false;
  // The nearest point of o_(L-1)'s circle to the shoulder.
  const Eigen::Vector3d c = T_base_ee * circle_centre_ee_, a = T_base_ee.linear() * circle_axis_ee_;
  const Eigen::Vector3d d = shoulder_base_ - c;
  const double axial = d.dot(a), radial = (d - axial * a).norm();
  const double nearest = std::hypot(axial, radial - circle_radius_m_);
  return nearest > circle_bound_m_ + margin_m;
}

}  // namespace activemap::hw::arm
