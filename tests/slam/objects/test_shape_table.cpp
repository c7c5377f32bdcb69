#include <gtest/gtest.h>

#include <random>

#include "activemap/slam/objects/shape_table.hpp"
#include "synthetic.hpp"

using namespace activemap::slam;
using namespace activemap::slam::objects;

TEST(ShapeTable, ProjectTableLoads) {
  std::string error;
  const auto t = ShapeTable::load("assets/shapes.yaml", &error);
  ASSERT_TRUE(t) << error;
  for (const char* c : {"cup", "mug", "bottle", "can", "bowl", "jar"})
    EXPECT_EQ(t->lookup(c), ObjectShape::cylinder) << c;
  for (const char* c :
       {"box", "block", "book", "keyboard", "phone", "cell phone", "laptop", "remote"})
    EXPECT_EQ(t->lookup(c), ObjectShape::cuboid) << c;
  EXPECT_EQ(t->lookup("giraffe"), ObjectShape::unknown);
}

TEST(ShapeTable, MalformedFilesGiveFileAndLine) {
  std::string error;
  EXPECT_FALSE(ShapeTable::parse("classes:\n  cup: cylinder\n  box: sphere\n", "s.yaml", &error));
  EXPECT_EQ(error,
            "s.yaml:3: error: unknown shape 'sphere' for class 'box' (known: cuboid, cylinder)");
  EXPECT_FALSE(ShapeTable::parse("classes:\n  cup: cylinder\n  cup: cuboid\n", "s.yaml", &error));
  EXPECT_EQ(error, "s.yaml:3: error: duplicate class 'cup'");
  EXPECT_FALSE(ShapeTable::parse("classes:\n  cup: [cylinder\n", "s.yaml", &error));
  EXPECT_EQ(error.rfind("s.yaml:", 0), 0u) << error;
  EXPECT_FALSE(ShapeTable::parse("shapes:\n  cup: cylinder\n", "s.yaml", &error));
  EXPECT_EQ(error, "s.yaml:1: error: unknown key 'shapes' (known: classes)");
  EXPECT_FALSE(ShapeTable::parse("classes: [cup]\n", "s.yaml", &error));
  EXPECT_EQ(error.rfind("s.yaml:1: error:", 0), 0u) << error;
  EXPECT_FALSE(ShapeTable::parse("", "s.yaml", &error));
  EXPECT_FALSE(ShapeTable::load("no/such/file.yaml", &error));
  EXPECT_EQ(error.rfind("no/such/file.yaml:", 0), 0u);
}

TEST(ShapeFallback, CircleOrRectangleByFit) {
  std::mt19937_64 rng(2);
  std::normal_distribution<double> n(0.0, 0.001);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  // A cylinder seen from one side: an arc of its wall, and a full disc (top face).
  std::vector<Eigen::Vector3d> arc, disc;
  for (int i = 0; i < 400; ++i) {
    const double t = -2.2 + 2.5 * u(rng);
    arc.emplace_back(0.3 + 0.04 * std::cos(t) + n(rng), 0.1 + 0.04 * std::sin(t) + n(rng),
                     0.1 * u(rng));
    const double rr = 0.04 * std::sqrt(u(rng)), a = 2 * M_PI * u(rng);
    disc.emplace_back(0.3 + rr * std::cos(a), 0.1 + rr * std::sin(a), 0.1);
  }
  // A box: its five faces; and only two side faces (an L in the top view).
  const auto box = test::upright_box({0.4, 0.0, 0.05}, 0.4, {0.06, 0.04, 0.05});
  const auto faces = test::face_points(box, 200, 0.001, 5);
  std::vector<Eigen::Vector3d> two_faces(faces.begin(), faces.begin() + 200);
  two_faces.insert(two_faces.end(), faces.begin() + 400, faces.begin() + 600);
  EXPECT_EQ(choose_shape_by_fit(arc).shape, ObjectShape::cylinder);
  EXPECT_EQ(choose_shape_by_fit(disc).shape, ObjectShape::cylinder);
  EXPECT_EQ(choose_shape_by_fit(faces).shape, ObjectShape::cuboid);
  EXPECT_EQ(choose_shape_by_fit(two_faces).shape, ObjectShape::cuboid);
  EXPECT_EQ(choose_shape_by_fit({}).shape, ObjectShape::unknown);
  std::string error;
  const auto t = ShapeTable::parse("classes:\n  cup: cuboid\n", "x", &error);
  ASSERT_TRUE(t);
  EXPECT_EQ(resolve_shape(*t, "cup", arc), ObjectShape::cuboid);      // the table wins
  EXPECT_EQ(resolve_shape(*t, "thing", arc), ObjectShape::cylinder);  // fallback
}

// A bottle class (a cylinder to the table) whose points outline a 9.6 x 6 cm rectangle with
// rounded corners is a cuboid by evidence; a round one stays a cylinder, and so does the
// oblong one with too few points.
TEST(ShapeTable, ClearEvidenceOverridesTheTablesCylinder) {
  std::string error;
  const auto parsed = ShapeTable::parse("classes:\n  bottle: cylinder\n", "test", &error);
  ASSERT_TRUE(parsed) << error;
  const ShapeTable& table = *parsed;
  std::vector<Eigen::Vector3d> oblong, round;
  for (int k = 0; k < 10; ++k) {
    const double z = 0.02 + 0.015 * k;
    for (int i = 0; i <= 40; ++i) {
      const double s = -1.0 + 2.0 * i / 40.0;
      oblong.emplace_back(0.048 * s, 0.030, z);
      oblong.emplace_back(0.048 * s, -0.030, z);
      oblong.emplace_back(0.048, 0.030 * s, z);
      oblong.emplace_back(-0.048, 0.030 * s, z);
      const double t = M_PI * s;
      round.emplace_back(0.04 * std::cos(t), 0.04 * std::sin(t), z);
    }
  }
  EXPECT_EQ(resolve_shape_with_evidence(table, "bottle", oblong), ObjectShape::cuboid);
  EXPECT_EQ(resolve_shape_with_evidence(table, "bottle", round), ObjectShape::cylinder);
  const std::vector<Eigen::Vector3d> few(oblong.begin(), oblong.begin() + 100);
  EXPECT_EQ(resolve_shape_with_evidence(table, "bottle", few), ObjectShape::cylinder);
}
