#include "activemap/hw/arm/arm_model.hpp"

#include <algorithm>
#include <cmath>
#include <kdl/frames.hpp>
#include <kdl/segment.hpp>
#include <numbers>

namespace activemap::hw::arm {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

slam::Isometry3 to_eigen(const KDL::Frame& F) {
  slam::Isometry3 T = slam::Isometry3::Identity();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) T.linear()(r, c) = F.M(r, c);
  T.translation() = Eigen::Vector3d(F.p.x(), F.p.y(), F.p.z());
  return T;
}

// Tip frames of every chain segment, T_base_segment, for joint vector q.
std::vector<KDL::Frame> segment_frames(const KDL::Chain& chain, const JointVector& q) {
  std::vector<KDL::Frame> out;
  out.reserve(chain.getNrOfSegments());
  KDL::Frame T = KDL::Frame::Identity();
  unsigned j = 0;
  for (unsigned s = 0; s < chain.getNrOfSegments(); ++s) {
    const KDL::Segment& seg = chain.getSegment(s);
    const bool moving = seg.getJoint().getType() != KDL::Joint::Fixed;
    T = T * seg.pose(moving ? q[j++] : 0.0);
    out.push_back(T);
  }
  return out;
}

}  // namespace

slam::Isometry3 default_T_ee_camera() {
  slam::Isometry3 T = slam::Isometry3::Identity();
  T.translation() = Eigen::Vector3d(0.0, 0.05, -0.08);  // m
  return T;
}

JointVector default_mico_home() {
  // Kinova's home for the MICO (kinova-ros, rad), continuous joints 1 and 4 wrapped.
  JointVector q(6);
  q << 4.8046852 - kTwoPi, 2.92482, 1.002, 4.2031852 - kTwoPi, 1.4458, 1.3233;
  return q;
}

ArmModel ArmModel::load(const std::filesystem::path& urdf, const ArmModelOptions& options) {
  return ArmModel(build_arm_description(urdf, options.base_link, options.tip_link), options);
}

ArmModel::ArmModel(ArmDescription description, const ArmModelOptions& options)
    : description_(std::move(description)),
      joints_(description_.joints),
      T_world_base_(options.T_world_base),
      T_ee_camera_(options.T_ee_camera.value_or(default_T_ee_camera())) {
  if (description_.chain.getNrOfJoints() != joints_.size())
    throw ArmError("internal: KDL chain has " + std::to_string(description_.chain.getNrOfJoints()) +
                   " joints but " + std::to_string(joints_.size()) + " were described");
  if (options.home) {
    check_size(*options.home);
    const auto h = into_limits(*options.home);
    if (!h) throw ArmError("home joints are outside the joint limits");
    home_ = *h;
  } else {
    const JointVector mico = default_mico_home();
    if (mico.size() == static_cast<Eigen::Index>(dof()) && within_limits(mico)) {
      home_ = mico;
    } else {
      home_ = JointVector::Zero(dof());
      for (size_t i = 0; i < dof(); ++i)
        if (!joints_[i].continuous()) home_[i] = 0.5 * (joints_[i].lower + joints_[i].upper);
    }
  }
}

int ArmModel::link_index(const std::string& name) const {
  for (size_t i = 0; i < links().size(); ++i)
    if (links()[i].name == name) return static_cast<int>(i);
  return -1;
}

void ArmModel::check_size(const JointVector& q) const {
  if (q.size() != static_cast<Eigen::Index>(dof()))
    throw ArmError("joint vector has " + std::to_string(q.size()) + " values, the arm has " +
                   std::to_string(dof()) + " joints");
}

std::vector<slam::Isometry3> ArmModel::T_base_links(const JointVector& q) const {
  check_size(q);
  const auto frames = segment_frames(chain(), q);
  std::vector<slam::Isometry3> out;
  out.reserve(links().size());
  for (const auto& l : links()) {
    const slam::Isometry3 T_base_segment =
        l.segment < 0 ? slam::Isometry3::Identity() : to_eigen(frames[static_cast<size_t>(l.segment)]);
    out.push_back(T_base_segment * l.T_segment_link);
  }
  return out;
}

slam::Isometry3 ArmModel::T_base_ee(const JointVector& q) const {
  check_size(q);
  return to_eigen(segment_frames(chain(), q).back());
}

JointVector ArmModel::wrap(const JointVector& q) const {
  check_size(q);
  JointVector out = q;
  for (size_t i = 0; i < dof(); ++i)
    if (joints_[i].continuous()) out[i] = slam::wrap_angle(q[i]);
  return out;
}

bool ArmModel::within_limits(const JointVector& q, double tol) const {
  if (q.size() != static_cast<Eigen::Index>(dof())) return false;
  for (size_t i = 0; i < dof(); ++i) {
    if (!std::isfinite(q[i])) return false;
    if (!joints_[i].continuous() && (q[i] < joints_[i].lower - tol || q[i] > joints_[i].upper + tol))
      return false;
  }
  return true;
}

std::optional<JointVector> ArmModel::into_limits(const JointVector& q) const {
  check_size(q);
  JointVector out = wrap(q);
  for (size_t i = 0; i < dof(); ++i) {
    if (!std::isfinite(out[i])) return std::nullopt;
    if (joints_[i].continuous()) continue;
    const double lo = joints_[i].lower, hi = joints_[i].upper;
    double v = out[i];
    if (v < lo) v += kTwoPi * std::ceil((lo - v) / kTwoPi);
    if (v > hi) v -= kTwoPi * std::ceil((v - hi) / kTwoPi);
    if (v < lo - 1e-9 || v > hi + 1e-9) return std::nullopt;
    out[i] = std::clamp(v, lo, hi);
  }
  return out;
}

JointVector ArmModel::delta(const JointVector& from, const JointVector& to) const {
  check_size(from);
  check_size(to);
  JointVector d = to - from;
  for (size_t i = 0; i < dof(); ++i)
    if (joints_[i].continuous()) d[i] = slam::wrap_angle(d[i]);
  return d;
}

JointVector ArmModel::random_within_limits(std::mt19937_64& rng) const {
  JointVector q(dof());
  for (size_t i = 0; i < dof(); ++i) {
    const auto& j = joints_[i];
    std::uniform_real_distribution<double> u(j.continuous() ? -std::numbers::pi : j.lower,
                                             j.continuous() ? std::numbers::pi : j.upper);
    q[i] = u(rng);
  }
  return q;
}

double rotation_error_rad(const slam::Isometry3& a, const slam::Isometry3& b) {
  return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
}

double position_error_m(const slam::Isometry3& a, const slam::Isometry3& b) {
  return (a.translation() - b.translation()).norm();
}

}  // namespace activemap::hw::arm
