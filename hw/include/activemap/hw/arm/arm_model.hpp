#pragma once
// The arm's kinematic model: the KDL chain built from the URDF, joint limits (continuous
// joints wrapped into (-pi, pi]), forward kinematics of every link, the end effector and
// the wrist camera. Frames: world (the scene) <- base (URDF base link) <- links <- ee
// (tip link, z = gripper approach axis) <- camera (OpenCV: x right, y down, z forward).
// Thread-safe: every const method may run concurrently.
#include <filesystem>
#include <kdl/chain.hpp>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "activemap/hw/arm/joint_types.hpp"
#include "activemap/hw/arm/urdf_chain_builder.hpp"
#include "activemap/slam/geometry/pose.hpp"

namespace activemap::hw::arm {

inline constexpr const char* kMicoTipLink = "m1n6s200_end_effector";

struct ArmModelOptions {
  std::string base_link;                       // empty: the URDF's root link
  std::string tip_link = kMicoTipLink;
  slam::Isometry3 T_world_base = slam::Isometry3::Identity();
  std::optional<slam::Isometry3> T_ee_camera;  // unset: default_T_ee_camera()
  std::optional<JointVector> home;             // unset: default_home() when it fits
};

// The default wrist camera mount: optical axis along the approach axis (ee z), the camera
// on the side of the hand, 5 cm off that axis along ee +y (the hand's narrow side, clear
// of the fingers, which spread along ee x) and 8 cm behind the fingertips (ee z = -0.08;
// the fingertips stay out of the image); camera x = ee x, y = ee y.
slam::Isometry3 default_T_ee_camera();
// The MICO's folded home pose (Kinova's "home": rad, continuous joints wrapped).
JointVector default_mico_home();

class ArmModel {
 public:
  // Loads the URDF and builds the chain; throws ArmError with a clear message.
  static ArmModel load(const std::filesystem::path& urdf, const ArmModelOptions& options = {});
  ArmModel(ArmDescription description, const ArmModelOptions& options);

  size_t dof() const { return joints_.size(); }
  const std::vector<JointInfo>& joints() const { return joints_; }
  const std::vector<LinkInfo>& links() const { return description_.links; }
  const ArmDescription& description() const { return description_; }
  const KDL::Chain& chain() const { return description_.chain; }
  const std::string& tip_link() const { return description_.tip_link; }
  // Index into links() of a link name, or -1.
  int link_index(const std::string& name) const;

  const slam::Isometry3& T_world_base() const { return T_world_base_; }
  void set_T_world_base(const slam::Isometry3& T) { T_world_base_ = T; }
  const slam::Isometry3& T_ee_camera() const { return T_ee_camera_; }
  void set_T_ee_camera(const slam::Isometry3& T) { T_ee_camera_ = T; }

  // Forward kinematics; q has dof() values (rad), else ArmError.
  std::vector<slam::Isometry3> T_base_links(const JointVector& q) const;  // one per links()
  slam::Isometry3 T_base_ee(const JointVector& q) const;
  slam::Isometry3 T_base_camera(const JointVector& q) const { return T_base_ee(q) * T_ee_camera_; }
  slam::Isometry3 T_world_ee(const JointVector& q) const { return T_world_base_ * T_base_ee(q); }
  slam::Isometry3 T_world_camera(const JointVector& q) const {
    return T_world_base_ * T_base_camera(q);
  }

  // Joint space. Continuous joints live in (-pi, pi]; revolute joints in [lower, upper].
  JointVector wrap(const JointVector& q) const;  // continuous joints wrapped, others kept
  bool within_limits(const JointVector& q, double tolerance_rad = 1e-9) const;
  // q with continuous joints wrapped and revolute joints shifted by multiples of 2 pi into
  // their limits; nullopt when a revolute joint cannot be brought inside.
  std::optional<JointVector> into_limits(const JointVector& q) const;
  // to - from, the short way round for continuous joints (rad).
  JointVector delta(const JointVector& from, const JointVector& to) const;
  double distance(const JointVector& a, const JointVector& b) const { return delta(a, b).norm(); }
  JointVector random_within_limits(std::mt19937_64& rng) const;
  // The home pose (folded): options.home, else default_mico_home() when it has dof()
  // values inside the limits, else the middle of every joint range.
  const JointVector& home() const { return home_; }
  void check_size(const JointVector& q) const;

 private:
  ArmDescription description_;
  std::vector<JointInfo> joints_;
  slam::Isometry3 T_world_base_;
  slam::Isometry3 T_ee_camera_;
  JointVector home_;
};

// Rotation angle between two orientations, rad; position distance, m.
double rotation_error_rad(const slam::Isometry3& a, const slam::Isometry3& b);
double position_error_m(const slam::Isometry3& a, const slam::Isometry3& b);

}  // namespace activemap::hw::arm
