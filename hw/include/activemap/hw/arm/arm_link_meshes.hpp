#pragma once
// The arm's link geometry as triangle meshes, for drawing the arm (render/) and for physics
// hulls: every link's collision geometry of the URDF (LinkInfo::collisions: the STL files,
// boxes, cylinders and spheres as triangle meshes too), each in its own geometry frame,
// with the world pose of every mesh frame at given joints (forward kinematics). The fingers
// hang off the chain frozen at joint 0 (urdf_chain_builder.hpp), so they move with the hand.
// Units: metres, radians.
#include <string>
#include <vector>

#include "activemap/hw/arm/arm_model.hpp"
#include "activemap/hw/arm/stl_mesh.hpp"
#include "activemap/render/mesh_data.hpp"

namespace activemap::hw::arm {

struct ArmLinkMesh {
  std::string link;                                           // link name
  int link_index = -1;                                        // into ArmModel::links()
  slam::Isometry3 T_link_mesh = slam::Isometry3::Identity();  // geometry frame in the link
  TriangleMesh mesh;                                          // m, mesh frame
};

// Every link's mesh geometry, loaded once (a file used by several links is read once).
// simplify_cell_m > 0: simplified by vertex clustering (simplify_by_clustering) with that
// cell, e.g. for convex physics hulls. Throws ArmError on an unreadable STL.
std::vector<ArmLinkMesh> load_arm_link_meshes(const ArmModel& model, double simplify_cell_m = 0.0);

// World pose of each mesh's frame at joints q (rad): T_world_base * T_base_link * T_link_mesh.
// Throws ArmError on a q of the wrong size or a mesh whose link_index is not a link of model.
std::vector<slam::Isometry3> T_world_link_meshes(const ArmModel& model, const std::vector<ArmLinkMesh>& meshes,
                                                 const JointVector& q);

// The URDF's "carbon_fiber" material of the MICO (linear RGB).
inline const Eigen::Vector3f kArmColour{0.792f, 0.820f, 0.933f};

// A mesh for render::OffscreenRenderer: flat shaded (three vertices per triangle, the
// facet normal), per-vertex colour `colour`, no texture coordinates.
render::MeshData arm_render_mesh(const TriangleMesh& mesh, const Eigen::Vector3f& colour = kArmColour);

}  // namespace activemap::hw::arm
