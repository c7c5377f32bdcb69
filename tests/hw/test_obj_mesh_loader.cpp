#include <gtest/gtest.h>

#include "activemap/hw/sim/obj_mesh_loader.hpp"
#include "common/temp_dir.hpp"

using namespace activemap::hw::sim;

TEST(ObjMeshLoader, LoadsATexturedMesh) {
  const ObjMesh m = load_obj_mesh(activemap::testing::source_dir() /
                                  "assets/models/household/cc0/tetrapak/tetrapak.obj");
  EXPECT_TRUE(m.mesh.valid());
  EXPECT_GT(m.mesh.triangle_count(), 100u);
  EXPECT_EQ(m.diffuse_texture.filename(), "label.jpg");
  for (const auto& n : m.mesh.normals) EXPECT_NEAR(n.norm(), 1.0f, 1e-4f);
}

TEST(ObjMeshLoader, ATriangleWithoutNormalsGetsTheFaceNormal) {
  activemap::testing::TempDir dir;
  const auto f = dir.write("tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  const ObjMesh m = load_obj_mesh(f);
  ASSERT_EQ(m.mesh.triangle_count(), 1u);
  EXPECT_NEAR((m.mesh.normals[0] - Eigen::Vector3f::UnitZ()).norm(), 0.0f, 1e-6f);
}

TEST(ObjMeshLoader, BadFilesAreClearErrors) {
  activemap::testing::TempDir dir;
  EXPECT_THROW(load_obj_mesh(dir.path() / "none.obj"), ObjLoadError);
  EXPECT_THROW(load_obj_mesh(dir.write("empty.obj", "# nothing\n")), ObjLoadError);
  EXPECT_THROW(load_obj_mesh(dir.write("bad.obj", "v 0 0 0\nf 1 2 7\n")), ObjLoadError);
}
