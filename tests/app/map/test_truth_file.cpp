// tests/data/tum_fr1_xyz_truth.yaml against an independent measurement of the excerpt's
// depth (desk_depth_boxes.hpp: the ground-truth cloud, its table plane, the boxes of what
// stands on it): every object the file says was measured so is such a box, within 1.5 cm.
// The test prints every box it finds, which is how the file was written.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "activemap/pipeline/truth_objects.hpp"
#include "app/map/desk_depth_boxes.hpp"
#include "common/temp_dir.hpp"

namespace activemap::testing {
namespace {

const std::filesystem::path kTum = std::filesystem::path(ACTIVEMAP_SHARED_DATA_DIR) / "rgbd/tum_fr1_xyz_37f";

TEST(TumFr1XyzTruth, ItsObjectsAreTheBoxesOfTheDepthStandingOnTheTable) {
  if (!std::filesystem::exists(kTum)) GTEST_SKIP() << "no shared data";
  auto truth = pipeline::read_truth_objects(source_dir() / "tests/data/tum_fr1_xyz_truth.yaml");
  ASSERT_TRUE(truth) << truth.why();
  std::string why;
  DeskCloudOptions co;
  const auto cloud = groundtruth_cloud(kTum, co, &why);
  ASSERT_TRUE(cloud) << why;
  const TableFit table = fit_table(*cloud);
  const double tilt_deg = std::acos(table.normal.z()) * 180.0 / M_PI;
  std::printf("table: n = (%.4f %.4f %.4f), d = %.4f, tilt %.2f deg, %d inliers of %zu points\n", table.normal.x(),
              table.normal.y(), table.normal.z(), table.d, tilt_deg, table.inliers, cloud->size());
  EXPECT_LT(tilt_deg, 3.0);  // the ground-truth frame's z is up: the table is level in it
  const auto boxes = boxes_above_table(*cloud, table);
  for (const auto& b : boxes)
    std::printf("box: centre %.3f %.3f %.3f  yaw %6.1f deg  size %.3f %.3f %.3f  (%d cells, %d points)\n",
                b.centre.x(), b.centre.y(), b.centre.z(), b.yaw_rad * 180.0 / M_PI, b.size.x(), b.size.y(),
                b.size.z(), b.cells, b.points);
  ASSERT_FALSE(boxes.empty());
  for (const auto& s : truth->solids) {
    // The nearest box (footprint centre).
    const DepthBox* best = nullptr;
    for (const auto& b : boxes)
      if (!best || (b.centre - s.centre).head<2>().norm() < (best->centre - s.centre).head<2>().norm()) best = &b;
    SCOPED_TRACE(s.name);
    EXPECT_LT((best->centre - s.centre).norm(), 0.015);
    // Footprint extents in either order (a box's x and y may be swapped), and the height.
    const Eigen::Vector3d size = 2.0 * s.half_extents;
    const double a = std::max(size.x(), size.y()), b = std::min(size.x(), size.y());
    EXPECT_NEAR(std::max(best->size.x(), best->size.y()), a, 0.015);
    EXPECT_NEAR(std::min(best->size.x(), best->size.y()), b, 0.015);
    EXPECT_NEAR(best->size.z(), size.z(), 0.015);
  }
}

}  // namespace
}  // namespace activemap::testing
