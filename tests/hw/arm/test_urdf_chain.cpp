// The URDF -> KDL chain walk: joints, limits, links, meshes, and clear errors.
#include <gtest/gtest.h>

#include <fstream>

#include "activemap/hw/arm/stl_mesh.hpp"
#include "activemap/hw/arm/urdf_chain_builder.hpp"
#include "arm_test_util.hpp"

namespace activemap::hw::arm {
namespace {
namespace fs = std::filesystem;
using test::mico;
using test::mico_urdf;

fs::path temp_file(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / ("activemap_arm_" + name);
  std::ofstream(p) << text;
  return p;
}

TEST(UrdfChain, MicoHasSixJointsWithTheUrdfLimits) {
  const ArmModel& m = mico();
  ASSERT_EQ(m.dof(), 6u);
  EXPECT_EQ(m.chain().getNrOfJoints(), 6u);
  const bool continuous[6] = {true, false, false, true, true, true};
  for (size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(m.joints()[i].name, "m1n6s200_joint_" + std::to_string(i + 1));
    EXPECT_EQ(m.joints()[i].continuous(), continuous[i]) << i;
  }
  EXPECT_NEAR(m.joints()[1].lower, 0.8726646259971648, 1e-12);
  EXPECT_NEAR(m.joints()[1].upper, 5.410520681182422, 1e-12);
  EXPECT_NEAR(m.joints()[2].lower, 0.6108652381980153, 1e-12);
  EXPECT_NEAR(m.joints()[2].upper, 5.672320068981571, 1e-12);
  EXPECT_NEAR(m.joints()[0].velocity_limit, 0.6283185307179586, 1e-12);
  EXPECT_NEAR(m.joints()[5].velocity_limit, 0.8377580409572781, 1e-12);
  // Zero is outside the limits of joints 2 and 3.
  EXPECT_FALSE(m.within_limits(JointVector::Zero(6)));
  EXPECT_TRUE(m.within_limits(m.home()));
}

TEST(UrdfChain, LinksIncludeTheFingersWithResolvedStlMeshes) {
  const ArmModel& m = mico();
  for (const char* name : {"m1n6s200_link_base", "m1n6s200_link_1", "m1n6s200_link_6", "m1n6s200_end_effector",
                           "m1n6s200_link_finger_1", "m1n6s200_link_finger_tip_2"})
    EXPECT_GE(m.link_index(name), 0) << name;
  const auto& hand = m.links()[static_cast<size_t>(m.link_index("m1n6s200_link_6"))];
  ASSERT_EQ(hand.collisions.size(), 1u);
  EXPECT_EQ(hand.collisions[0].mesh.filename(), "hand_2finger.STL");
  EXPECT_TRUE(fs::exists(hand.collisions[0].mesh));
  const auto& finger = m.links()[static_cast<size_t>(m.link_index("m1n6s200_link_finger_1"))];
  EXPECT_FALSE(finger.in_chain);
  EXPECT_EQ(finger.moving_joints_before, 6);
}

TEST(UrdfChain, PackageUriResolvesToTheStlOfTheSameBaseName) {
  const fs::path dir = mico_urdf().parent_path();
  const fs::path p = resolve_urdf_mesh("package://kinova_description/meshes/wrist.dae", dir);
  EXPECT_EQ(p.filename(), "wrist.STL");
  EXPECT_TRUE(resolve_urdf_mesh("package://kinova_description/meshes/no_such_mesh.dae", dir).empty());
}

TEST(UrdfChain, StlLoaderReadsBinaryMeshes) {
  const TriangleMesh mesh = load_stl(mico_urdf().parent_path().parent_path() / "meshes/ring_small.STL");
  EXPECT_EQ(mesh.triangles.size(), 452u);
  EXPECT_LT(mesh.vertices.size(), 3 * mesh.triangles.size());  // duplicates merged
  const TriangleMesh coarse = simplify_by_clustering(mesh, 0.01);
  EXPECT_LT(coarse.triangles.size(), mesh.triangles.size());
}

TEST(UrdfChain, MissingFileIsAClearError) {
  try {
    ArmModel::load("/no/such/arm.urdf");
    FAIL() << "no exception";
  } catch (const ArmError& e) {
    EXPECT_NE(std::string(e.what()).find("not found"), std::string::npos) << e.what();
  }
}

TEST(UrdfChain, BrokenXmlIsAClearError) {
  const fs::path p = temp_file("broken.urdf", "<robot name=\"x\"><link name=\"a\"></robot");
  try {
    ArmModel::load(p);
    FAIL() << "no exception";
  } catch (const ArmError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot parse URDF"), std::string::npos) << e.what();
  }
}

TEST(UrdfChain, MissingTipLinkIsAClearError) {
  ArmModelOptions o;
  o.tip_link = "no_such_link";
  try {
    ArmModel::load(mico_urdf(), o);
    FAIL() << "no exception";
  } catch (const ArmError& e) {
    EXPECT_NE(std::string(e.what()).find("no link named 'no_such_link'"), std::string::npos) << e.what();
  }
}

TEST(UrdfChain, MissingMeshIsAClearError) {
  const fs::path p = temp_file("nomesh.urdf", R"(<robot name="r">
  <link name="base"/>
  <link name="tip"><collision><geometry><mesh filename="package://x/meshes/ghost.dae"/></geometry></collision></link>
  <joint name="j" type="continuous"><parent link="base"/><child link="tip"/><axis xyz="0 0 1"/></joint>
</robot>)");
  ArmModelOptions o;
  o.tip_link = "tip";
  try {
    ArmModel::load(p, o);
    FAIL() << "no exception";
  } catch (const ArmError& e) {
    EXPECT_NE(std::string(e.what()).find("ghost"), std::string::npos) << e.what();
  }
}

TEST(UrdfChain, WrongJointVectorSizeIsAClearError) {
  EXPECT_THROW(mico().T_base_ee(JointVector::Zero(5)), ArmError);
}

}  // namespace
}  // namespace activemap::hw::arm
