// Fitting labelled objects from organised clouds: fit_object_points on a ray-cast box and
// cylinder with known truth, its bad input, and `activemap fit-clouds` end to end on the
// synthetic cloud, on bad input and on the real mOSD clouds (skipped without ../shared/data).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>

#include "activemap/slam/eval/iou_solid.hpp"
#include "activemap/slam/objects/fit_object_points.hpp"
#include "common/labelled_pcd_writer.hpp"
#include "common/run_activemap.hpp"
#include "common/temp_dir.hpp"
#include "synthetic_cloud.hpp"

namespace {
using namespace activemap;
namespace am_test = activemap::testing;
using slam::objects::fit_object_points;
using slam::objects::OrientedBox;

using Result = activemap::testing::CommandResult;
Result run(const std::string& args) { return activemap::testing::run_activemap(args); }
nlohmann::json read_json(const std::filesystem::path& p) {
  std::ifstream f(p);
  return nlohmann::json::parse(f);
}

slam::eval::ObjectSolid solid(const OrientedBox& b, slam::ObjectShape shape) {
  slam::eval::ObjectSolid s;
  s.shape = shape;
  s.centre = b.centre;
  s.R_world_object = b.R_world_object;
  s.half_extents = b.half_extents;
  return s;
}

// The labelled points of the synthetic cloud in the world (table) frame.
std::vector<Eigen::Vector3d> world_points(const am_test::SyntheticCloud& c, uint32_t label) {
  std::vector<Eigen::Vector3d> out;
  for (size_t i = 0; i < c.points.size(); ++i)
    if (c.labels[i] == label && c.points[i].allFinite()) out.push_back(c.T_world_camera * c.points[i].cast<double>());
  return out;
}

TEST(FitObjectPoints, BoxAndCylinderOfARayCastCloud) {
  const am_test::SyntheticScene s;
  const am_test::SyntheticCloud c = am_test::ray_cast(s, 0.001);
  const slam::TablePlane table{Eigen::Vector3d::UnitZ(), 0.0};
  OrientedBox true_box;
  true_box.centre = s.box_centre;
  true_box.R_world_object = slam::rotation_from_rpy(0, 0, s.box_yaw);
  true_box.half_extents = s.box_half;
  OrientedBox true_cyl;
  true_cyl.centre = Eigen::Vector3d(s.cyl_centre.x(), s.cyl_centre.y(), 0.5 * s.cyl_height);
  true_cyl.half_extents = Eigen::Vector3d(s.cyl_radius, s.cyl_radius, 0.5 * s.cyl_height);

  const auto box_pts = world_points(c, 20);
  ASSERT_GT(box_pts.size(), 1000u);
  const auto fb = fit_object_points(box_pts, table);
  ASSERT_EQ(fb.status, slam::objects::Status::ok) << fb.why;
  EXPECT_EQ(fb.shape, slam::ObjectShape::cuboid);
  // Sizes up to a swap of x and y (yaw is wrapped to [-45, 45) deg).
  Eigen::Vector3d got = fb.box.half_extents, want = s.box_half;
  if (got.x() < got.y()) std::swap(got.x(), got.y());
  if (want.x() < want.y()) std::swap(want.x(), want.y());
  EXPECT_NEAR((got - want).cwiseAbs().maxCoeff(), 0.0, 0.008) << got.transpose();
  EXPECT_NEAR(fb.box.centre.z(), fb.box.half_extents.z(), 1e-9);  // stands on the table
  const double iou_box = slam::eval::iou_3d(solid(fb.box, slam::ObjectShape::cuboid),
                                            solid(true_box, slam::ObjectShape::cuboid));
  EXPECT_GT(iou_box, 0.8);
  // The reference of the labelled points: close to the truth (top face seen in full).
  const auto ref = slam::objects::tight_upright_box_to_table(box_pts, table);
  ASSERT_TRUE(ref);
  EXPECT_GT(slam::eval::iou_3d(solid(*ref, slam::ObjectShape::cuboid), solid(true_box, slam::ObjectShape::cuboid)),
            0.9);

  const auto cyl_pts = world_points(c, 30);
  ASSERT_GT(cyl_pts.size(), 1000u);
  const auto fc = fit_object_points(cyl_pts, table);
  ASSERT_EQ(fc.status, slam::objects::Status::ok) << fc.why;
  EXPECT_EQ(fc.shape, slam::ObjectShape::cylinder);
  EXPECT_NEAR(fc.box.half_extents.x(), s.cyl_radius, 0.004);
  EXPECT_NEAR(2.0 * fc.box.half_extents.z(), s.cyl_height, 0.006);
  EXPECT_NEAR((fc.box.centre.head<2>() - s.cyl_centre).norm(), 0.0, 0.005);
  EXPECT_GT(slam::eval::iou_3d(solid(fc.box, slam::ObjectShape::cylinder),
                               solid(true_cyl, slam::ObjectShape::cylinder)),
            0.8);
  // Forcing the other shape still gives a solid.
  slam::objects::FitObjectPointsOptions force;
  force.shape = slam::ObjectShape::cuboid;
  EXPECT_EQ(fit_object_points(cyl_pts, table, force).shape, slam::ObjectShape::cuboid);
}

TEST(FitObjectPoints, BadInputIsAStatus) {
  const slam::TablePlane table{Eigen::Vector3d::UnitZ(), 0.0};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(fit_object_points({}, table).status, slam::objects::Status::ok);
  EXPECT_NE(fit_object_points(std::vector<Eigen::Vector3d>(50, Eigen::Vector3d(nan, 0, 0)), table).status,
            slam::objects::Status::ok);
  std::vector<Eigen::Vector3d> below;
  for (int i = 0; i < 100; ++i) below.emplace_back(0.001 * i, 0.002 * (i % 7), -0.05);
  EXPECT_NE(fit_object_points(below, table).status, slam::objects::Status::ok);
  EXPECT_NE(fit_object_points(below, slam::TablePlane{Eigen::Vector3d(nan, 0, 1), 0.0}).status,
            slam::objects::Status::ok);
  EXPECT_FALSE(slam::objects::tight_upright_box_to_table(below, table));
}

TEST(FitCloudsCommand, FitsTheSyntheticCloud) {
  const am_test::SyntheticScene s;
  const am_test::SyntheticCloud c = am_test::ray_cast(s, 0.001);
  am_test::TempDir dir;
  const auto pcd = dir.path() / "synthetic.pcd";
  am_test::write_bytes(pcd, am_test::labelled_pcd_bytes(c.width, c.height, c.points, c.labels, "binary_compressed"));
  const auto out = dir.path() / "run";
  const Result r = run("fit-clouds --pcd " + pcd.string() + " --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* f : {"fit.json", "fit.md", "run.json"}) EXPECT_TRUE(std::filesystem::exists(out / f)) << f;
  const auto j = read_json(out / "fit.json");
  ASSERT_EQ(j["clouds"].size(), 1u);
  const auto& cl = j["clouds"][0];
  // The plane normal in the camera frame is the world up seen from the camera.
  const Eigen::Vector3d up_c = c.T_world_camera.linear().transpose() * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d n(cl["plane"]["normal"][0], cl["plane"]["normal"][1], cl["plane"]["normal"][2]);
  EXPECT_GT(n.dot(up_c), std::cos(1.0 * std::numbers::pi / 180.0));
  EXPECT_NEAR(cl["plane"]["d"].get<double>(), s.eye.z(), 0.005);
  ASSERT_EQ(cl["objects"].size(), 2u);
  const auto& box = cl["objects"][0];
  const auto& cyl = cl["objects"][1];
  EXPECT_EQ(box["object"], 2);
  EXPECT_EQ(box["shape"], "cuboid");
  EXPECT_GT(box["iou3d"].get<double>(), 0.8);
  EXPECT_NEAR(box["size_m"][2].get<double>(), 2 * s.box_half.z(), 0.01);
  EXPECT_EQ(cyl["object"], 3);
  EXPECT_EQ(cyl["shape"], "cylinder");
  EXPECT_NEAR(cyl["radius_m"].get<double>(), s.cyl_radius, 0.004);
  EXPECT_GT(cyl["iou3d"].get<double>(), 0.65);  // a cylinder in its tight box: at most pi/4
  EXPECT_EQ(j["summary"]["fitted"], 2);
  EXPECT_EQ(read_json(out / "run.json")["command"], "fit-clouds");
}

TEST(FitCloudsCommand, BadInputExitsWithStatusTwo) {
  am_test::TempDir dir;
  const auto out = dir.path() / "run";
  EXPECT_EQ(run("fit-clouds --pcd /no/such.pcd --out " + out.string()).status, 2);
  EXPECT_EQ(run("fit-clouds --out " + out.string()).status, 2);
  const auto nolabel = dir.write("nolabel.pcd",
                                 "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 1\nHEIGHT 1\n"
                                 "POINTS 1\nDATA ascii\n1 2 3\n");
  const Result r = run("fit-clouds --pcd " + nolabel.string() + " --out " + out.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("no label field"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(out / "fit.json"));
  const Result h = run("fit-clouds --help");
  EXPECT_EQ(h.status, 0);
  EXPECT_NE(h.output.find("--pcd"), std::string::npos);
}

TEST(FitCloudsCommand, FitsTheRealMosdClouds) {
  const std::filesystem::path mosd = std::filesystem::path(ACTIVEMAP_SHARED_DATA_DIR) / "pointclouds/mOSD";
  if (!std::filesystem::exists(mosd / "test0.pcd")) GTEST_SKIP() << "no " << mosd;
  std::string files;
  for (const auto& e : std::filesystem::directory_iterator(mosd))
    if (e.path().extension() == ".pcd") files += " " + e.path().string();
  am_test::TempDir dir;
  const Result r = run("fit-clouds --pcd" + files + " --out " + (dir.path() / "run").string());
  ASSERT_EQ(r.status, 0) << r.output;
  const auto j = read_json(dir.path() / "run" / "fit.json");
  EXPECT_EQ(j["summary"]["fitted"], j["summary"]["objects"]);
  EXPECT_GT(j["summary"]["mean_iou3d"].get<double>(), MOSD_MIN_MEAN_IOU);
  for (const auto& c : j["clouds"]) {
    EXPECT_GT(c["plane"]["inliers"].get<int>(), 50000) << c["file"];
    for (const auto& o : c["objects"]) EXPECT_EQ(o["status"], "ok") << c["file"] << " " << o["object"];
  }
}
}  // namespace
