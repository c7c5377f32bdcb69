// What depth saw on the desk: a camera straight above a 10 cm cube on the table; the cube's
// top fills the cells under it at its height, the table fills none, and the occupied cells
// are one unexplained box until a map object explains them.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "activemap/slam/map/desk_occupancy.hpp"

namespace activemap::slam {
namespace {

// 640x480, f = 525 px, 0.6 m above the table (z = 0) looking straight down at (0.4, 0);
// the depth of the table, or of the top of a cube (cube_min..cube_max in x-y, 0.1 m high).
struct TopDownView {
  RgbdFrame frame;
  Isometry3 T_world_camera = Isometry3::Identity();
  TopDownView(const Eigen::Vector2d& cube_min, const Eigen::Vector2d& cube_max) {
    frame.K.fx = frame.K.fy = 525.0;
    frame.K.cx = 319.5;
    frame.K.cy = 239.5;
    frame.K.width = 640;
    frame.K.height = 480;
    // Camera x = world x, camera y = world -y, camera z (optical axis) = world -z.
    T_world_camera.linear() << 1, 0, 0, 0, -1, 0, 0, 0, -1;
    T_world_camera.translation() = Eigen::Vector3d(0.4, 0.0, 0.6);
    frame.depth = cv::Mat(480, 640, CV_32F, cv::Scalar(0.0f));
    for (int v = 0; v < 480; ++v)
      for (int u = 0; u < 640; ++u) {
        const Eigen::Vector3d ray = frame.K.backproject(u, v, 1.0);  // z = 1 in the camera
        for (double top : {0.1, 0.0}) {
          const double z = 0.6 - top;  // depth along the optical axis to the plane z = top
          const Eigen::Vector3d p = T_world_camera * (z * ray);
          const bool on_cube = p.x() >= cube_min.x() && p.x() <= cube_max.x() && p.y() >= cube_min.y() &&
                               p.y() <= cube_max.y();
          if (top > 0.0 && !on_cube) continue;
          frame.depth.at<float>(v, u) = static_cast<float>(z);
          break;
        }
      }
  }
};

DeskOccupancyOptions desk() {
  DeskOccupancyOptions o;
  o.min = {0.1, -0.3};
  o.max = {0.7, 0.3};
  return o;
}

TEST(DeskOccupancy, ACubeSeenFromAboveIsOneUnexplainedBoxOfItsFootprintAndHeight) {
  const Eigen::Vector2d lo(0.40, 0.00), hi(0.50, 0.10);
  TopDownView view(lo, hi);
  DeskOccupancy occ(desk());
  TablePlane table;  // z = 0, up
  occ.add(view.frame, view.T_world_camera, table);
  int occupied = 0;
  for (int r = 0; r < occ.rows(); ++r)
    for (int c = 0; c < occ.cols(); ++c)
      if (occ.occupied(c, r)) {
        ++occupied;
        EXPECT_NEAR(occ.top_height_m(c, r), 0.1, 1e-6);
        const Eigen::Vector2d q = occ.cell_centre(c, r);
        EXPECT_GT(q.x(), lo.x() - 0.02);
        EXPECT_LT(q.x(), hi.x() + 0.02);
      }
  EXPECT_GE(occupied, 16);  // the 10 x 10 cm top covers 25 cells of 2 cm, a few at its edges thinly
  EXPECT_LE(occupied, 36);
  const auto boxes = occ.unexplained_boxes(ObjectMap{}, 0.0);
  ASSERT_EQ(boxes.size(), 1u);
  const OrientedRect2& f = boxes[0].footprint;
  EXPECT_NEAR(f.centre.x(), 0.45, 0.011);
  EXPECT_NEAR(f.centre.y(), 0.05, 0.011);
  EXPECT_NEAR(std::max(f.half_extent.x(), f.half_extent.y()), 0.05, 0.011);
  EXPECT_NEAR(boxes[0].bottom_z, 0.0, 1e-9);
  EXPECT_NEAR(boxes[0].top_z, 0.1, 1e-6);

  // A map object on the cube explains its cells.
  ObjectMap map;
  MapObject cube;
  cube.class_name = "block";
  cube.centre = Eigen::Vector3d(0.45, 0.05, 0.05);
  cube.half_extents = Eigen::Vector3d::Constant(0.05);
  map.objects.push_back(cube);
  EXPECT_TRUE(occ.unexplained_boxes(map, 0.02).empty());
  // Moved away, it explains nothing.
  map.objects[0].centre.x() = 0.2;
  EXPECT_EQ(occ.unexplained_boxes(map, 0.02).size(), 1u);
}

// A box turned 35 deg: its unexplained box follows the turn instead of covering the axis-
// aligned bounds (which would be 40 % larger and block views the arm could take).
TEST(DeskOccupancy, ATurnedBoxGivesATurnedFootprint) {
  TopDownView view({0.0, 0.0}, {0.0, 0.0});
  const double yaw = 35.0 * 3.14159265358979 / 180.0;
  const Eigen::Vector2d c(0.45, 0.0);
  const Eigen::Matrix2d R = Eigen::Rotation2Dd(yaw).toRotationMatrix();
  for (int v = 0; v < 480; ++v)
    for (int u = 0; u < 640; ++u) {
      const Eigen::Vector3d ray = view.frame.K.backproject(u, v, 1.0);
      const Eigen::Vector3d p = view.T_world_camera * (0.5 * ray);  // on the plane z = 0.1
      const Eigen::Vector2d q = R.transpose() * (p.head<2>() - c);
      if (std::abs(q.x()) <= 0.125 && std::abs(q.y()) <= 0.09) view.frame.depth.at<float>(v, u) = 0.5f;
    }
  DeskOccupancy occ(desk());
  occ.add(view.frame, view.T_world_camera, TablePlane{});
  const auto boxes = occ.unexplained_boxes(ObjectMap{}, 0.0);
  ASSERT_EQ(boxes.size(), 1u);
  const OrientedRect2& f = boxes[0].footprint;
  const double area = 4.0 * f.half_extent.prod();
  // The cells the top touches, on a 2 cm grid: about a cell more each way than the top.
  EXPECT_LT(area, 1.35 * 0.25 * 0.18) << "close to the 25 x 18 cm top";
  EXPECT_GT(area, 0.25 * 0.18);
  const double aligned_area = (0.25 * std::cos(yaw) + 0.18 * std::sin(yaw)) * (0.25 * std::sin(yaw) + 0.18 * std::cos(yaw));
  EXPECT_LT(area, 0.7 * aligned_area) << "well inside the axis-aligned bounds";
  const double turn = std::remainder(f.yaw - yaw, 3.14159265358979 / 2);
  EXPECT_LT(std::abs(turn), 0.06) << f.yaw;
  EXPECT_LT((f.centre - c).norm(), 0.01);
}

TEST(DeskOccupancy, TheTableAFewStrayPixelsAndBadDepthOccupyNothing) {
  TopDownView view({0.0, 0.0}, {0.0, 0.0});  // no cube
  // Three stray pixels 5 cm above the table (fewer than min_samples in their cell).
  for (int u : {100, 104, 108}) view.frame.depth.at<float>(100, u) = 0.55f;
  view.frame.depth.at<float>(200, 200) = std::numeric_limits<float>::quiet_NaN();
  DeskOccupancy occ(desk());
  occ.add(view.frame, view.T_world_camera, TablePlane{});
  for (int r = 0; r < occ.rows(); ++r)
    for (int c = 0; c < occ.cols(); ++c) EXPECT_FALSE(occ.occupied(c, r));
  EXPECT_TRUE(occ.unexplained_boxes(ObjectMap{}, 0.0).empty());
  RgbdFrame empty;
  occ.add(empty, view.T_world_camera, TablePlane{});  // no depth: nothing, no crash
}

}  // namespace
}  // namespace activemap::slam
