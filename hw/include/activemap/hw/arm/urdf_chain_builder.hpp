#pragma once
// Reads a URDF with urdfdom and builds the KDL chain base_link -> tip_link by walking the
// urdfdom tree (no kdl_parser, which pulls ROS 1 in). Also collects, for every link that
// moves with the chain, its collision geometry: the chain's own links, and links hanging
// off them through joints outside the chain (the gripper fingers), frozen at joint value 0
// (clamped into their limits).
#include <Eigen/Core>
#include <filesystem>
#include <kdl/chain.hpp>
#include <string>
#include <vector>

#include "activemap/hw/arm/joint_types.hpp"
#include "activemap/slam/geometry/pose.hpp"

namespace activemap::hw::arm {

struct CollisionGeometry {
  enum class Kind { kMesh, kBox, kCylinder, kSphere };
  Kind kind = Kind::kMesh;
  slam::Isometry3 T_link_geometry = slam::Isometry3::Identity();
  std::filesystem::path mesh;                      // resolved STL file (kMesh)
  Eigen::Vector3d mesh_scale{1.0, 1.0, 1.0};
  Eigen::Vector3d box_size{0.0, 0.0, 0.0};         // full extents, m (kBox)
  double radius = 0.0;                             // m (kCylinder, kSphere)
  double length = 0.0;                             // m, along the geometry z (kCylinder)
};

struct LinkInfo {
  std::string name;
  // The link frame is rigidly attached to the tip of chain segment `segment`
  // (-1: the chain's base frame): T_base_link = T_base_segment * T_segment_link.
  int segment = -1;
  slam::Isometry3 T_segment_link = slam::Isometry3::Identity();
  int moving_joints_before = 0;  // actuated chain joints between the base and this link
  bool in_chain = true;          // false for links hanging off the chain (fingers)
  std::vector<CollisionGeometry> collisions;
};

struct ArmDescription {
  std::filesystem::path urdf;
  std::string robot_name;
  std::string base_link;
  std::string tip_link;
  KDL::Chain chain;               // segments named after their child links
  std::vector<JointInfo> joints;  // actuated joints of the chain, root to tip
  std::vector<LinkInfo> links;    // chain links root to tip, then the hanging-off links
};

// Maps a URDF mesh URI (package://pkg/meshes/x.dae, file://..., relative) to the STL of
// the same base name beside the URDF (../meshes, meshes/, the URDF folder, or the URI's own
// folder). Returns an empty path when there is none.
std::filesystem::path resolve_urdf_mesh(const std::string& uri, const std::filesystem::path& urdf_dir);

// base_link empty: the URDF's root link. Throws ArmError (missing file, parse errors with
// urdfdom's own message, missing link, tip not below base, unsupported joint type, missing
// mesh).
ArmDescription build_arm_description(const std::filesystem::path& urdf, const std::string& base_link,
                                     const std::string& tip_link);

}  // namespace activemap::hw::arm
