// tests/data/tum_fr1_xyz_truth.yaml against an independent measurement of the excerpt's
// depth (desk_depth_boxes.hpp; not the mapper): the ground-truth cloud of all 37 frames,
// its table plane, and each object measured inside a window drawn around it on the
// cloud's height map: a cuboid as the minimum-area box of the cells of points 1.8 cm or
// more above the table (40 points a cell), a cup as the circle of its wall and rim. The
// file's objects are these measurements, within 1.5 cm; the test prints them (which is
// how the file was written).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "activemap/pipeline/truth_objects.hpp"
#include "app/map/desk_depth_boxes.hpp"
#include "common/temp_dir.hpp"

namespace activemap::testing {
namespace {

const std::filesystem::path kTum =
    std::filesystem::path(ACTIVEMAP_SHARED_DATA_DIR) / "rgbd/tum_fr1_xyz_37f";

// How each object of the file was measured: its window (x0 y0 x1 y1, m) and, for a
// cylinder, the height band of its wall (m above the table).
struct Recipe {
  const char* name;
  Eigen::AlignedBox2d window;
  double band_low = 0.0, band_high = 0.0;  // cylinders
};
Eigen::AlignedBox2d box(double x0, double y0, double x1, double y1) {
  return Eigen::AlignedBox2d(Eigen::Vector2d(x0, y0), Eigen::Vector2d(x1, y1));
}
const Recipe kRecipes[] = {
    {"keyboard", box(0.50, 0.65, 0.95, 1.30)},
    {"book_blue", box(-0.10, -0.06, 0.23, 0.26)},
    {"book_purple", box(-0.32, -0.24, 0.01, 0.10)},
    {"paper_cup", box(0.50, 0.64, 0.60, 0.74), 0.07, 0.115},
};

TEST(TumFr1XyzTruth, ItsObjectsAreTheDepthsMeasurementsInTheGroundTruthFrame) {
  if (!std::filesystem::exists(kTum)) GTEST_SKIP() << "no shared data";
  auto truth = pipeline::read_truth_objects(source_dir() / "tests/data/tum_fr1_xyz_truth.yaml");
  ASSERT_TRUE(truth) << truth.why();
  std::string why;
  const auto cloud = groundtruth_cloud(kTum, DeskCloudOptions{}, &why);
  ASSERT_TRUE(cloud) << why;
  const TableFit table = fit_table(*cloud);
  const double tilt_deg = std::acos(table.normal.z()) * 180.0 / M_PI;
  std::printf("table: n = (%.4f %.4f %.4f), d = %.4f, tilt %.2f deg, %d inliers of %zu points\n",
              table.normal.x(), table.normal.y(), table.normal.z(), table.d, tilt_deg,
              table.inliers, cloud->size());
  EXPECT_LT(tilt_deg, 3.0);  // the ground-truth frame's z is up: the table is about level in it
  ASSERT_EQ(truth->solids.size(), std::size(kRecipes));
  for (size_t i = 0; i < truth->solids.size(); ++i) {
    const auto& s = truth->solids[i];
    const Recipe& r = kRecipes[i];
    SCOPED_TRACE(s.name);
    ASSERT_EQ(s.name, r.name);
    Eigen::Vector3d centre, size;
    if (s.is_cylinder()) {
      const auto c = cylinder_in_window(*cloud, table, r.window, r.band_low, r.band_high);
      ASSERT_TRUE(c);
      std::printf("%-10s cylinder: centre %.3f %.3f %.3f  d %.3f  h %.3f  (%d points)\n",
                  s.name.c_str(), c->centre.x(), c->centre.y(), c->centre.z(), c->diameter_m,
                  c->height_m, c->points);
      centre = c->centre;
      size = Eigen::Vector3d(c->diameter_m, c->diameter_m, c->height_m);
    } else {
      DepthBoxOptions o;
      o.min_height_m = 0.018;
      o.min_points_per_cell = 40;
      const auto b = box_in_window(*cloud, table, r.window, o);
      ASSERT_TRUE(b);
      std::printf(
          "%-10s cuboid: centre %.3f %.3f %.3f  yaw %.1f deg  size %.3f %.3f %.3f  (%d cells)\n",
          s.name.c_str(), b->centre.x(), b->centre.y(), b->centre.z(), b->yaw_rad * 180.0 / M_PI,
          b->size.x(), b->size.y(), b->size.z(), b->cells);
      centre = b->centre;
      size = b->size;
      // The long axis' direction, modulo 180 deg.
      const double yaw_long = b->size.x() >= b->size.y() ? b->yaw_rad : b->yaw_rad + M_PI / 2;
      const double d =
          std::remainder(yaw_long - slam::eval::ObjectSolid(s).yaw() -
                             (s.half_extents.x() >= s.half_extents.y() ? 0.0 : M_PI / 2),
                         M_PI);
      EXPECT_LT(std::abs(d) * 180.0 / M_PI, 3.0);
    }
    EXPECT_LT((centre - s.centre).norm(), 0.015);
    const Eigen::Vector3d t = 2.0 * s.half_extents;
    EXPECT_NEAR(std::max(size.x(), size.y()), std::max(t.x(), t.y()), 0.015);
    EXPECT_NEAR(std::min(size.x(), size.y()), std::min(t.x(), t.y()), 0.015);
    EXPECT_NEAR(size.z(), t.z(), 0.015);
  }
}

}  // namespace
}  // namespace activemap::testing
