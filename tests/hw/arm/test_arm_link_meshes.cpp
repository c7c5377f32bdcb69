// The arm's link meshes (hw/arm/arm_link_meshes.hpp) on the MICO: every link with geometry
// gets its mesh, the mesh frames follow forward kinematics (rigid on their links), the hand
// and finger meshes lie where the end effector is, and the render meshes are flat shaded
// with outward normals.
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "activemap/hw/arm/arm_link_meshes.hpp"
#include "arm_test_util.hpp"

namespace activemap::hw::arm {
namespace {

const std::vector<ArmLinkMesh>& mico_meshes() {
  static const std::vector<ArmLinkMesh> m = load_arm_link_meshes(test::mico());
  return m;
}

const ArmLinkMesh& mesh_of(const std::string& link) {
  for (const auto& m : mico_meshes())
    if (m.link == link) return m;
  throw std::runtime_error("no mesh for " + link);
}

TEST(ArmLinkMeshes, EveryLinkOfTheMicoWithGeometryGetsItsMesh) {
  std::set<std::string> with_mesh;
  for (const auto& m : mico_meshes()) {
    with_mesh.insert(m.link);
    ASSERT_GE(m.link_index, 0);
    EXPECT_EQ(test::mico().links()[static_cast<size_t>(m.link_index)].name, m.link);
    EXPECT_GT(m.mesh.triangles.size(), 50u) << m.link;
  }
  for (const char* link : {"m1n6s200_link_base", "m1n6s200_link_1", "m1n6s200_link_2", "m1n6s200_link_3",
                           "m1n6s200_link_4", "m1n6s200_link_5", "m1n6s200_link_6", "m1n6s200_link_finger_1",
                           "m1n6s200_link_finger_tip_1", "m1n6s200_link_finger_2", "m1n6s200_link_finger_tip_2"})
    EXPECT_TRUE(with_mesh.count(link)) << link;
  for (const auto& l : test::mico().links())
    EXPECT_EQ(with_mesh.count(l.name) > 0, !l.collisions.empty()) << l.name;
}

TEST(ArmLinkMeshes, MeshFramesFollowForwardKinematicsRigidlyOnTheirLinks) {
  ArmModel model = test::mico();
  slam::Isometry3 T_world_base = slam::Isometry3::Identity();
  T_world_base.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T_world_base.translation() = Eigen::Vector3d(0.1, -0.2, 0.05);
  model.set_T_world_base(T_world_base);
  const auto& meshes = mico_meshes();
  std::mt19937_64 rng(5);
  // Each mesh frame, seen from its own link, stays put whatever the joints; the hand's and
  // the fingers' frames, seen from the end effector, stay put too (they ride on it).
  std::vector<slam::Isometry3> first_in_link, first_in_ee;
  for (int trial = 0; trial < 6; ++trial) {
    const JointVector q = trial == 0 ? model.home() : model.random_within_limits(rng);
    const auto T_world_mesh = T_world_link_meshes(model, meshes, q);
    ASSERT_EQ(T_world_mesh.size(), meshes.size());
    const auto T_base_links = model.T_base_links(q);
    const slam::Isometry3 T_world_ee = model.T_world_ee(q);
    for (size_t k = 0; k < meshes.size(); ++k) {
      const slam::Isometry3 T_world_link = T_world_base * T_base_links[static_cast<size_t>(meshes[k].link_index)];
      const slam::Isometry3 in_link = T_world_link.inverse() * T_world_mesh[k];
      const slam::Isometry3 in_ee = T_world_ee.inverse() * T_world_mesh[k];
      if (trial == 0) {
        first_in_link.push_back(in_link);
        first_in_ee.push_back(in_ee);
        EXPECT_LT(position_error_m(in_link, meshes[k].T_link_mesh), 1e-9);
        continue;
      }
      EXPECT_LT(position_error_m(in_link, first_in_link[k]), 1e-9) << meshes[k].link;
      EXPECT_LT(rotation_error_rad(in_link, first_in_link[k]), 1e-9) << meshes[k].link;
      const bool on_hand = meshes[k].link.find("finger") != std::string::npos || meshes[k].link == "m1n6s200_link_6";
      if (on_hand) {
        EXPECT_LT(position_error_m(in_ee, first_in_ee[k]), 1e-9) << meshes[k].link;
        EXPECT_LT(rotation_error_rad(in_ee, first_in_ee[k]), 1e-9) << meshes[k].link;
      }
    }
  }
  EXPECT_THROW(T_world_link_meshes(model, meshes, JointVector::Zero(3)), ArmError);
}

TEST(ArmLinkMeshes, TheHandAndFingerMeshesLieAtTheEndEffector) {
  const ArmModel& model = test::mico();
  const JointVector q = model.home();
  const auto T_world_mesh = T_world_link_meshes(model, mico_meshes(), q);
  const slam::Isometry3 T_ee_world = model.T_world_ee(q).inverse();
  Eigen::AlignedBox3d hand, tips;
  for (size_t k = 0; k < mico_meshes().size(); ++k) {
    const ArmLinkMesh& m = mico_meshes()[k];
    const bool is_hand = m.link == "m1n6s200_link_6", is_tip = m.link.find("finger_tip") != std::string::npos;
    if (!is_hand && !is_tip) continue;
    for (const auto& v : m.mesh.vertices) (is_hand ? hand : tips).extend(T_ee_world * T_world_mesh[k] * v);
  }
  // The hand sits behind the fingertip plane (ee z = 0) around the approach axis, within
  // the MICO's hand size (about 9 cm across, 15 cm long); the fingertips reach the plane.
  EXPECT_LT(hand.max().z(), 0.0);
  EXPECT_GT(hand.min().z(), -0.25);
  EXPECT_LT(hand.max().head<2>().norm(), 0.09);
  EXPECT_LT(hand.min().head<2>().norm(), 0.09);
  EXPECT_NEAR(tips.max().z(), 0.0, 0.03);
  EXPECT_LT(tips.max().head<2>().norm(), 0.12);
}

TEST(ArmLinkMeshes, SimplifiedMeshesHaveFewerTrianglesWithinACell) {
  const double cell = 0.01;
  const auto simple = load_arm_link_meshes(test::mico(), cell);
  ASSERT_EQ(simple.size(), mico_meshes().size());
  size_t full = 0, reduced = 0;
  for (size_t k = 0; k < simple.size(); ++k) {
    full += mico_meshes()[k].mesh.triangles.size();
    reduced += simple[k].mesh.triangles.size();
    Eigen::AlignedBox3d a, b;
    for (const auto& v : mico_meshes()[k].mesh.vertices) a.extend(v);
    for (const auto& v : simple[k].mesh.vertices) b.extend(v);
    EXPECT_LT((a.min() - b.min()).cwiseAbs().maxCoeff(), cell) << simple[k].link;
    EXPECT_LT((a.max() - b.max()).cwiseAbs().maxCoeff(), cell) << simple[k].link;
  }
  EXPECT_LT(reduced, full / 5);
}

TEST(ArmLinkMeshes, RenderMeshesAreFlatShadedWithOutwardNormals) {
  TriangleMesh box;  // a unit cube, counter-clockwise seen from outside
  for (int i = 0; i < 8; ++i) box.vertices.emplace_back(i & 1 ? 0.5 : -0.5, i & 2 ? 0.5 : -0.5, i & 4 ? 0.5 : -0.5);
  box.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                   {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  const render::MeshData d = arm_render_mesh(box);
  ASSERT_TRUE(d.valid());
  EXPECT_EQ(d.triangle_count(), 12u);
  ASSERT_EQ(d.colours.size(), d.positions.size());
  EXPECT_TRUE(d.colours[0].isApprox(kArmColour));
  for (size_t k = 0; k < d.indices.size(); k += 3) {
    const Eigen::Vector3f c = (d.positions[d.indices[k]] + d.positions[d.indices[k + 1]] + d.positions[d.indices[k + 2]]) / 3;
    const Eigen::Vector3f& n = d.normals[d.indices[k]];
    EXPECT_NEAR(n.norm(), 1.0f, 1e-5f);
    Eigen::Index axis = 0;  // the face a triangle lies on: its centroid's largest coordinate
    c.cwiseAbs().maxCoeff(&axis);
    const Eigen::Vector3f outward = Eigen::Vector3f::Unit(axis) * (c[axis] > 0 ? 1.0f : -1.0f);
    EXPECT_LT((n - outward).norm(), 1e-5f) << "triangle " << k / 3;
  }
  const render::MeshData hand = arm_render_mesh(mesh_of("m1n6s200_link_6").mesh);
  EXPECT_TRUE(hand.valid());
  EXPECT_GT(hand.triangle_count(), 1000u);
}

}  // namespace
}  // namespace activemap::hw::arm
