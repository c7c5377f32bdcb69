#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "activemap/render/mesh_data.hpp"

using namespace activemap::render;

namespace {
// Signed volume by the divergence theorem: positive when every triangle winds
// counter-clockwise seen from outside.
double signed_volume(const MeshData& m) {
  double v = 0;
  for (size_t t = 0; t < m.indices.size(); t += 3) {
    const Eigen::Vector3d a = m.positions[m.indices[t]].cast<double>();
    const Eigen::Vector3d b = m.positions[m.indices[t + 1]].cast<double>();
    const Eigen::Vector3d c = m.positions[m.indices[t + 2]].cast<double>();
    v += a.dot(b.cross(c)) / 6.0;
  }
  return v;
}
}  // namespace

TEST(MeshData, CuboidIsClosedOutwardAndOfTheRightVolume) {
  const MeshData m = make_cuboid({0.05, 0.1, 0.02}, 0.0);
  ASSERT_TRUE(m.valid());
  EXPECT_EQ(m.triangle_count(), 12u);
  EXPECT_NEAR(signed_volume(m), 0.1 * 0.2 * 0.04, 1e-9);
  for (size_t i = 0; i < m.positions.size(); ++i)  // normals point away from the centre
    EXPECT_GT(m.normals[i].dot(m.positions[i]), 0.0f);
}

TEST(MeshData, CylinderVolumeApproachesPiR2H) {
  const MeshData m = make_cylinder(0.04, 0.05, 128, 0.0);
  ASSERT_TRUE(m.valid());
  const double exact = 3.14159265358979 * 0.04 * 0.04 * 0.1;
  EXPECT_NEAR(signed_volume(m), exact, exact * 0.002);
}

TEST(MeshData, InvalidMeshesAreDetected) {
  MeshData m = make_cuboid({0.1, 0.1, 0.1}, 0.0);
  m.indices.push_back(9999);
  m.indices.push_back(0);
  m.indices.push_back(1);
  EXPECT_FALSE(m.valid());
  EXPECT_FALSE(MeshData{}.valid());
}
