#include <gtest/gtest.h>

#include "activemap/slam/objects/initial_pose.hpp"
#include "activemap/slam/objects/tight_box.hpp"
#include "activemap/slam/objects/yaw_line_score.hpp"
#include "synthetic.hpp"

using namespace activemap::slam;
using namespace activemap::slam::objects;
using test::kDeg;

TEST(TightBox, CandidatesAndTableFrame) {
  const auto c = yaw_candidates();
  ASSERT_EQ(c.size(), 30u);
  EXPECT_NEAR(c.front(), -45 * kDeg, 1e-12);
  EXPECT_NEAR(c[1] - c[0], 3 * kDeg, 1e-12);
  EXPECT_LT(c.back(), 45 * kDeg);
  EXPECT_TRUE(
      table_aligned_rotation(Eigen::Vector3d::UnitZ(), 0.3).isApprox(rotation_from_rpy(0, 0, 0.3)));
  const Eigen::Vector3d n = Eigen::Vector3d(0.05, -0.03, 1.0).normalized();
  const Eigen::Matrix3d R = table_aligned_rotation(n, 0.2);
  EXPECT_NEAR((R.col(2) - n).norm(), 0.0, 1e-12);
  EXPECT_NEAR((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-12);
  EXPECT_FALSE(tight_box({}, Eigen::Matrix3d::Identity()).has_value());
}

TEST(InitialPose, YawRecoveredFromFacePointsWithoutLines) {
  for (double yaw_deg : {20.0, -33.0, 7.5}) {
    const auto truth = test::upright_box({0.4, 0.1, 0.05}, yaw_deg * kDeg, {0.06, 0.035, 0.05});
    const auto pts = test::face_points(truth, 300, 0.001, 2);
    const auto init = initial_cuboid(pts, Eigen::Vector3d::UnitZ(), {});
    ASSERT_EQ(init.status, Status::ok);
    EXPECT_FALSE(init.from_lines);
    // The cuboid repeats every 90 deg: compare modulo 90.
    double d = std::fmod(std::abs(init.yaw - yaw_deg * kDeg), M_PI / 2);
    d = std::min(d, M_PI / 2 - d);
    EXPECT_LT(d, 1.0 * kDeg) << yaw_deg;
    EXPECT_NEAR((init.box.centre - truth.centre).norm(), 0.0, 0.004);
  }
}

// Issue 18: the candidate boxes come from the points that can bound them (the top view's
// hull corners, the lowest and highest point); each is the tight box over all the points.
TEST(InitialPose, CandidateBoxesAreTheTightBoxesOverAllPoints) {
  const Eigen::Vector3d n = Eigen::Vector3d(0.02, -0.01, 1.0).normalized();
  const auto truth = test::upright_box({0.4, 0.1, 0.05}, 25 * kDeg, {0.07, 0.04, 0.05});
  const auto pts = test::face_points(truth, 2000, 0.003, 5);
  const auto init = initial_cuboid(pts, n, {});
  ASSERT_EQ(init.status, Status::ok);
  ASSERT_GT(init.candidate_yaws.size(), 30u);
  const auto all = tight_box(pts, table_aligned_rotation(n, init.yaw));
  ASSERT_TRUE(all.has_value());
  EXPECT_NEAR((init.box.centre - all->centre).norm(), 0.0, 1e-12);
  EXPECT_NEAR((init.box.half_extents - all->half_extents).norm(), 0.0, 1e-12);
  EXPECT_NEAR((init.box.R_world_object - all->R_world_object).norm(), 0.0, 1e-15);
}

TEST(LineScore, ProjectedEdgesPickTheTrueYaw) {
  const PinholeCamera cam;
  const auto truth = test::upright_box({0.45, 0.05, 0.05}, 15 * kDeg, {0.07, 0.04, 0.05});
  const auto pts = test::face_points(truth, 300, 0.0, 3);
  std::vector<LineView> views;
  for (const Eigen::Vector3d& eye :
       {Eigen::Vector3d(0.1, -0.1, 0.35), Eigen::Vector3d(0.2, 0.35, 0.3)}) {
    LineView v;
    v.T_world_camera = test::look_at(eye, truth.centre);
    v.camera = cam;
    v.detection = *project_box_corners(truth, v.T_world_camera, cam);
    v.lines = test::projected_edges(truth, v.T_world_camera, cam);
    // Clutter outside the box is ignored; a split edge is merged.
    v.lines.push_back({{1, 1}, {80, 3}});
    views.push_back(v);
  }
  // The true yaw (15 deg = candidate 20) scores every line with zero error.
  const auto true_box = *tight_box(pts, rotation_from_rpy(0, 0, 15 * kDeg));
  const auto lines0 = select_object_lines(views[0].lines, views[0].detection);
  const auto s = line_yaw_score(true_box, views[0].T_world_camera, cam, lines0);
  EXPECT_EQ(s.n_supporting, s.n_lines);
  // ~1.5: the tight box of the sampled points is a hair smaller than the true box.
  EXPECT_NEAR(s.score, 1.5, 1e-3);
  InitialPoseOptions options;
  options.try_min_area_rect = false;
  const auto init = initial_cuboid(pts, Eigen::Vector3d::UnitZ(), views, options);
  ASSERT_EQ(init.status, Status::ok);
  EXPECT_TRUE(init.from_lines);
  EXPECT_NEAR(init.yaw, 15 * kDeg, 1e-9);
  // Wrong yaws score lower.
  for (size_t k = 0; k < init.candidate_yaws.size(); ++k)
    if (std::abs(init.candidate_yaws[k] - 15 * kDeg) > 1e-6) {
      EXPECT_LT(init.candidate_scores[k], init.score);
    }
  // The supporting lines back-projected give the yaw mod 90 deg.
  const auto yaws = supporting_line_yaws(true_box, views[0]);
  ASSERT_GE(yaws.size(), 4u);
  for (double y : yaws) {
    double d = std::fmod(std::abs(y - 15 * kDeg), M_PI / 2);
    EXPECT_LT(std::min(d, M_PI / 2 - d), 0.1 * kDeg);
  }
}

// Lines of something else (a neighbour's edges, a texture) inside the detection box can
// outscore the object's own edges: the yaw they favour gives the 12 x 6 cm box turned 30
// deg a footprint twice the tight one, so the footprint gate keeps it from winning.
TEST(InitialPose, FootprintGateRejectsLinesOfTheWrongYaw) {
  const PinholeCamera cam;
  const auto truth = test::upright_box({0.48, -0.12, 0.09}, -30 * kDeg, {0.06, 0.03, 0.09});
  const auto decoy = test::upright_box(truth.centre, 0.0, truth.half_extents);
  const auto pts = test::face_points(truth, 300, 0.0005, 5);
  std::vector<LineView> views;
  for (const Eigen::Vector3d& eye : {Eigen::Vector3d(0.2, -0.3, 0.45), Eigen::Vector3d(0.3, 0.15, 0.4)}) {
    LineView v;
    v.T_world_camera = test::look_at(eye, truth.centre);
    v.camera = cam;
    v.detection = *project_box_corners(truth, v.T_world_camera, cam);
    v.lines = test::projected_edges(decoy, v.T_world_camera, cam);
    views.push_back(v);
  }
  const auto yaw_error_deg = [](double yaw) {
    double d = std::fmod(std::abs(yaw + 30 * kDeg), M_PI / 2);
    return std::min(d, M_PI / 2 - d) / kDeg;
  };
  InitialPoseOptions no_gate;
  no_gate.max_footprint_excess = -1.0;  // SPEC 2.5 as written: the lines decide
  const auto fooled = initial_cuboid(pts, Eigen::Vector3d::UnitZ(), views, no_gate);
  ASSERT_EQ(fooled.status, Status::ok);
  EXPECT_TRUE(fooled.from_lines);
  EXPECT_GT(yaw_error_deg(fooled.yaw), 20.0);
  const auto gated = initial_cuboid(pts, Eigen::Vector3d::UnitZ(), views);
  ASSERT_EQ(gated.status, Status::ok);
  EXPECT_LT(yaw_error_deg(gated.yaw), 3.0);
  EXPECT_NEAR((gated.box.centre - truth.centre).norm(), 0.0, 0.005);
  EXPECT_NEAR(gated.box.half_extents.x() * gated.box.half_extents.y(), 0.06 * 0.03, 0.0003);
}

TEST(LineScore, MergeCollinearPieces) {
  const std::vector<LineSegment2> pieces = {
      {{0, 0}, {10, 0}}, {{14, 0.5}, {30, 0.5}}, {{0, 20}, {30, 20}}};
  const auto merged = merge_collinear_segments(pieces);
  ASSERT_EQ(merged.size(), 2u);
  EXPECT_NEAR(merged[1].length() + merged[0].length(), 60.0, 0.1);
  // The two short pieces alone are under 15 px each, merged they pass.
  const auto sel = select_object_lines({pieces[0], pieces[1]}, ImageBox{0, -5, 30, 5});
  ASSERT_EQ(sel.size(), 1u);
  EXPECT_NEAR(sel[0].length(), 30.0, 0.1);
  EXPECT_NEAR(undirected_angle_difference(0.01, M_PI - 0.01), 0.02, 1e-12);
  EXPECT_EQ(line_yaw_score({}, Isometry3::Identity(), PinholeCamera{}, {}).score, 0.0);
}

TEST(InitialPose, BadInput) {
  EXPECT_EQ(initial_cuboid({}, Eigen::Vector3d::UnitZ(), {}).status, Status::too_few_points);
  std::vector<Eigen::Vector3d> nan_pts(10, Eigen::Vector3d(std::nan(""), 0, 0));
  EXPECT_EQ(initial_cuboid(nan_pts, Eigen::Vector3d::UnitZ(), {}).status, Status::too_few_points);
}

// A box on the table z = 0 keeps its top and gets its bottom on the table, whether it
// floats above it or sinks through it; a box wholly below the table is left alone.
TEST(StandOnTable, LiftedAndSunkBoxesRestOnTheTable) {
  OrientedBox lifted;
  lifted.centre = {0.3, 0.1, 0.08};
  lifted.R_world_object = table_aligned_rotation(Eigen::Vector3d::UnitZ(), 0.3);
  lifted.half_extents = {0.05, 0.04, 0.02};  // bottom at 6 cm, top at 10 cm
  ASSERT_TRUE(stand_on_table(&lifted, Eigen::Vector3d::UnitZ(), 0.0));
  EXPECT_NEAR(lifted.centre.z(), 0.05, 1e-12);
  EXPECT_NEAR(lifted.half_extents.z(), 0.05, 1e-12);
  EXPECT_NEAR(lifted.centre.x(), 0.3, 1e-12);

  OrientedBox sunk = lifted;
  sunk.centre.z() = -0.01;
  sunk.half_extents.z() = 0.042;  // bottom at -5.2 cm, top at 3.2 cm: a flat book estimated too tall
  ASSERT_TRUE(stand_on_table(&sunk, Eigen::Vector3d::UnitZ(), 0.0));
  EXPECT_NEAR(sunk.centre.z() - sunk.half_extents.z(), 0.0, 1e-12);
  EXPECT_NEAR(sunk.centre.z() + sunk.half_extents.z(), 0.032, 1e-12);

  // A table at z = 0.7 m (d = -0.7) and a tilted normal: the bottom on the plane.
  const Eigen::Vector3d n = Eigen::Vector3d(0.05, 0.0, 1.0).normalized();
  OrientedBox tilted;
  tilted.R_world_object = table_aligned_rotation(n, 0.0);
  tilted.centre = 0.7 * n + 0.06 * n;  // 6 cm above the plane point 0.7 n
  tilted.half_extents = {0.03, 0.03, 0.03};
  ASSERT_TRUE(stand_on_table(&tilted, n, -0.7));
  EXPECT_NEAR(n.dot(tilted.centre) - 0.7 - tilted.half_extents.z(), 0.0, 1e-12);
  EXPECT_NEAR(tilted.half_extents.z(), 0.045, 1e-12);

  OrientedBox below = lifted;
  below.centre.z() = -0.2;
  const OrientedBox before = below;
  EXPECT_FALSE(stand_on_table(&below, Eigen::Vector3d::UnitZ(), 0.0));
  EXPECT_EQ(below.centre, before.centre);
}
